// The glTF 2.0 metallic-roughness BRDF (specification, Appendix B), with the guards docs/pbr.md explains.
#pragma once
// Shading variants that trade accuracy for speed, measured by facet-bench against the CPU reference.
#feature FAST_VISIBILITY
#feature FRESNEL_POW
// The BRDF's arithmetic in 16-bit floats (needs Capabilities::shaderFloat16); inputs and result stay fp32.
#feature HALF_PRECISION

#ifdef HALF_PRECISION
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#define real float16_t
#define real3 f16vec3
// The largest half float: D and V saturate there instead of overflowing to infinity.
#define saturateReal(x) min(x, real(65504.0))
// alpha^2 = roughness^4 stays above the smallest normal half (6.1e-5), as in Filament's mobile floor.
const real kMinRoughness = real(0.089);
// Below this |L + V| the half vector's normalisation loses its bits.
const real kMinHalfLength = real(1e-2);
#else
#define real float
#define real3 vec3
#define saturateReal(x) (x)
// Perceptual roughness floor: keeps alpha^2 = roughness^4 far from 0, where D becomes 0/0 at N.H = 1.
const real kMinRoughness = real(0.045);
const real kMinHalfLength = real(1e-6);
#endif

const real kPi = real(3.14159265358979);
// N.V floor: grazing view directions would otherwise divide by zero in the visibility term.
const real kMinNdotV = real(1e-4);

// GGX / Trowbridge-Reitz normal distribution, alpha = roughness^2. The denominator's (n.h)^2 (a^2 - 1) + 1 is
// computed as (n.h)^2 a^2 + |n x h|^2 (Lagrange's identity): 1 - (n.h)^2 cancels catastrophically near the
// highlight of smooth surfaces, |n x h|^2 does not. D = (alpha / d)^2 / pi never forms d^2, which underflows
// in fp16.
real distributionGgx(real3 N, real3 H, real alpha) {
    real NdotH = clamp(dot(N, H), real(0.0), real(1.0));
    real3 NxH = cross(N, H);
    real d = NdotH * NdotH * alpha * alpha + dot(NxH, NxH);
    real k = d > real(0.0) ? alpha / d : real(0.0);
    return saturateReal(k * k * (real(1.0) / kPi));
}

// Height-correlated Smith visibility V = G / (4 N.L N.V) (Heitz 2014), 0 when the denominator vanishes.
real visibilitySmithGgxCorrelated(real NdotL, real NdotV, real alpha) {
#ifdef FAST_VISIBILITY
    // Hammon's approximation of the height-correlated form: no square roots.
    return saturateReal(real(0.5) / mix(real(2.0) * NdotL * NdotV, NdotL + NdotV, alpha));
#endif
    real a2 = alpha * alpha;
    real ggxV = NdotL * sqrt(NdotV * NdotV * (real(1.0) - a2) + a2);
    real ggxL = NdotV * sqrt(NdotL * NdotL * (real(1.0) - a2) + a2);
    real denominator = ggxV + ggxL;
    return denominator > real(0.0) ? saturateReal(real(0.5) / denominator) : real(0.0);
}

// Schlick's Fresnel with f90 = 1.
real3 fresnelSchlick(real3 f0, real VdotH) {
    real m = clamp(real(1.0) - VdotH, real(0.0), real(1.0));
#ifdef FRESNEL_POW
    return f0 + (real3(1.0) - f0) * pow(m, real(5.0));
#else
    real m2 = m * m;
    return f0 + (real3(1.0) - f0) * (m2 * m2 * m);
#endif
}

// What the BRDF needs of a shaded point.
struct Surface {
    vec3 baseColor;
    float metallic;
    float roughness;    // perceptual
    vec3 dielectricF0;  // the dielectric lobe's F0: 0.04 (ior 1.5) unless KHR_materials_ior or _specular say
    float specularWeight; // KHR_materials_specular's strength of the dielectric lobe: 1 unless it says
    float transmission;   // KHR_materials_transmission's share of the dielectric's diffuse lobe: 0 unless it says
};

Surface coreSurface(vec3 baseColor, float metallic, float roughness) {
    return Surface(baseColor, metallic, roughness, vec3(0.04), 1.0, 0.0);
}

// Outgoing radiance per unit incoming radiance times N.L for one light direction, glTF's mix of a dielectric
// and a metal lobe by metallic. The dielectric's Fresnel (from its F0, scaled by its specular weight) weighs
// its specular lobe and, as (1 - F), its diffuse one: once each; the metal's Fresnel starts from the base
// colour. The terms are products of saturated factors, formed in fp32 so that a half-precision D * V cannot
// overflow.
vec3 brdfTimesCosine(vec3 n, vec3 v, vec3 l, Surface s) {
    real3 N = real3(n), V = real3(v), L = real3(l), baseColor = real3(s.baseColor);
    real NdotL = dot(N, L);
    if (NdotL <= real(0.0)) return vec3(0.0);
    real NdotV = max(dot(N, V), kMinNdotV);
    real3 halfway = L + V;
    real halfLength = length(halfway);
    // L = -V has no half vector; N stands in, and N.L <= 0 already returned for a front-facing V.
    real3 H = halfLength > kMinHalfLength ? halfway / halfLength : N;
    real VdotH = clamp(dot(V, H), real(0.0), real(1.0));
    real roughness = clamp(real(s.roughness), kMinRoughness, real(1.0));
    real alpha = roughness * roughness;
    vec3 dielectricFresnel = vec3(fresnelSchlick(real3(s.dielectricF0), VdotH)) * s.specularWeight;
    vec3 metalFresnel = vec3(fresnelSchlick(baseColor, VdotH));
    float lobe = float(distributionGgx(N, H, alpha)) * float(visibilitySmithGgxCorrelated(NdotL, NdotV, alpha));
    vec3 dielectric = (vec3(1.0) - dielectricFresnel) * s.baseColor * ((1.0 - s.transmission) / float(kPi)) +
                      dielectricFresnel * lobe;
    return mix(dielectric, metalFresnel * lobe, s.metallic) * float(NdotL);
}

// KHR_materials_transmission's thin-walled lobe times |n.l|, for a light behind the surface (n.l < 0): the
// specular BTDF of the dielectric's microfacets, mirrored through the surface (l reflected to the view's side,
// as the extension defines it), weighed by what the dielectric's Fresnel lets through and tinted by the base
// colour; `perceptualRoughness` is the transmission's own. Zero for a light in front.
vec3 transmissionTimesCosine(vec3 n, vec3 v, vec3 l, Surface s, float perceptualRoughness) {
    float NdotL = -dot(n, l);
    if (NdotL <= 0.0) return vec3(0.0);
    vec3 mirrored = l + 2.0 * NdotL * n;
    float NdotV = max(dot(n, v), float(kMinNdotV));
    vec3 halfway = mirrored + v;
    float halfLength = length(halfway);
    vec3 h = halfLength > 1e-6 ? halfway / halfLength : n;
    float VdotH = clamp(dot(v, h), 0.0, 1.0);
    float r = clamp(perceptualRoughness, float(kMinRoughness), 1.0);
    float alpha = r * r;
    float lobe = float(distributionGgx(real3(n), real3(h), real(alpha))) *
                 float(visibilitySmithGgxCorrelated(real(NdotL), real(NdotV), real(alpha)));
    vec3 passed = vec3(1.0) - vec3(fresnelSchlick(real3(s.dielectricF0), real(VdotH))) * s.specularWeight;
    return passed * s.baseColor * (lobe * NdotL);
}

// KHR_materials_sheen's lobe: the Charlie distribution (Estevez and Kulla 2017), D = (2 + 1/a) sin(h)^(1/a)
// / (2 pi) with a = roughness^2, and Neubelt and Pettineo's visibility 1 / (4 (n.l + n.v - n.l n.v)), which
// the extension allows in place of Charlie's own fit. Times n.l, for unit vectors; zero below the horizon.
vec3 sheenTimesCosine(vec3 n, vec3 v, vec3 l, vec3 sheenColor, float perceptualRoughness) {
    float NdotL = dot(n, l);
    if (NdotL <= 0.0) return vec3(0.0);
    float NdotV = max(dot(n, v), float(kMinNdotV));
    vec3 halfway = l + v;
    float halfLength = length(halfway);
    vec3 h = halfLength > 1e-6 ? halfway / halfLength : n;
    float r = clamp(perceptualRoughness, float(kMinRoughness), 1.0);
    float inverseAlpha = 1.0 / (r * r);
    float NdotH = clamp(dot(n, h), 0.0, 1.0);
    float sin2 = max(1.0 - NdotH * NdotH, 0.0);
    float D = (2.0 + inverseAlpha) * pow(sin2, 0.5 * inverseAlpha) / (2.0 * float(kPi));
    float visibility = 1.0 / (4.0 * (NdotL + NdotV - NdotL * NdotV));
    return sheenColor * (D * visibility * NdotL);
}
