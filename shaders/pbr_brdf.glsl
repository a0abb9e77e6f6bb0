// The glTF 2.0 metallic-roughness BRDF (specification, Appendix B), with the guards docs/pbr.md explains.
#pragma once
// Shading variants that trade accuracy for speed, measured by facet-bench against the CPU reference.
#feature FAST_VISIBILITY
#feature FRESNEL_POW

const float kPi = 3.14159265358979;
// Perceptual roughness floor: keeps alpha^2 = roughness^4 far from 0, where D becomes 0/0 at N.H = 1.
const float kMinRoughness = 0.045;
// N.V floor: grazing view directions would otherwise divide by zero in the visibility term.
const float kMinNdotV = 1e-4;

// GGX / Trowbridge-Reitz normal distribution, alpha = roughness^2. The denominator's (n.h)^2 (a^2 - 1) + 1 is
// computed as (n.h)^2 a^2 + |n x h|^2 (Lagrange's identity): 1 - (n.h)^2 cancels catastrophically in fp32 near
// the highlight of smooth surfaces, |n x h|^2 does not.
float distributionGgx(vec3 N, vec3 H, float alpha) {
    float a2 = alpha * alpha;
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    vec3 NxH = cross(N, H);
    float d = NdotH * NdotH * a2 + dot(NxH, NxH);
    return d > 0.0 ? a2 / (kPi * d * d) : 0.0;
}

// Height-correlated Smith visibility V = G / (4 N.L N.V) (Heitz 2014), 0 when the denominator vanishes.
float visibilitySmithGgxCorrelated(float NdotL, float NdotV, float alpha) {
#ifdef FAST_VISIBILITY
    // Hammon's approximation of the height-correlated form: no square roots.
    return 0.5 / mix(2.0 * NdotL * NdotV, NdotL + NdotV, alpha);
#endif
    float a2 = alpha * alpha;
    float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
    float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
    float denominator = ggxV + ggxL;
    return denominator > 0.0 ? 0.5 / denominator : 0.0;
}

// Schlick's Fresnel with f90 = 1.
vec3 fresnelSchlick(vec3 f0, float VdotH) {
    float m = clamp(1.0 - VdotH, 0.0, 1.0);
#ifdef FRESNEL_POW
    return f0 + (1.0 - f0) * pow(m, 5.0);
#else
    float m2 = m * m;
    return f0 + (1.0 - f0) * (m2 * m2 * m);
#endif
}

// Outgoing radiance per unit incoming radiance times N.L for one light direction. Fresnel weighs the specular
// lobe and, as (1 - F), the diffuse one: once each.
vec3 brdfTimesCosine(vec3 N, vec3 V, vec3 L, vec3 baseColor, float metallic, float perceptualRoughness) {
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return vec3(0.0);
    float NdotV = max(dot(N, V), kMinNdotV);
    vec3 halfway = L + V;
    float halfLength = length(halfway);
    // L = -V has no half vector; N stands in, and N.L <= 0 already returned for a front-facing V.
    vec3 H = halfLength > 1e-6 ? halfway / halfLength : N;
    float VdotH = clamp(dot(V, H), 0.0, 1.0);
    float roughness = clamp(perceptualRoughness, kMinRoughness, 1.0);
    float alpha = roughness * roughness;
    vec3 f0 = mix(vec3(0.04), baseColor, metallic);
    vec3 F = fresnelSchlick(f0, VdotH);
    vec3 diffuseColor = baseColor * (1.0 - metallic);
    vec3 diffuse = (1.0 - F) * diffuseColor / kPi;
    vec3 specular = F * distributionGgx(N, H, alpha) * visibilitySmithGgxCorrelated(NdotL, NdotV, alpha);
    return (diffuse + specular) * NdotL;
}
