// The lights of the frame, for the shaders that are lit; mirrored by renderer/src/scene_renderer.cpp. The
// renderer compiles each lit variant for the number of lights the scene has (LIGHT_COUNT), so the loop over
// them has a fixed trip count and a scene without lights runs none.
#pragma once
#include "scene_interface.glsl"
#include "ibl_common.glsl"
#feature LIGHT_COUNT
#feature IMAGE_BASED_LIGHTING
#feature IBL_BRUTE_FORCE
#feature SHADOWS
#feature SHOW_SHADOW_CASCADES

const int kMaxLights = 8;

struct LightData {
    vec4 positionRange;   // xyz position, w range (0: infinite)
    vec4 directionType;   // xyz direction the light shines along, w: 0 directional, 1 point, 2 spot
    vec4 colorIntensity;  // rgb colour times intensity (lux or candela), a a further scale (the renderer writes 1)
    vec4 cone;            // x angle scale, y angle offset (spot lights), z first shadow layer (-1: none)
};

layout(set = 0, binding = 1) uniform Lighting {
    vec4 ambient;      // rgb: a uniform ambient radiance, added to the image-based light (if any)
    vec4 environment;  // x intensity, y the specular cube's last level, z and w cos and sin of its rotation
    vec4 bruteForce;   // IBL_BRUTE_FORCE: x direction triples per pixel, z and w the distribution's cells
    LightData lights[kMaxLights];
} lighting;

#if defined(IMAGE_BASED_LIGHTING) && defined(FACET_STAGE_FRAGMENT)
layout(set = 0, binding = 2) uniform samplerCube specularEnvironment;
layout(set = 0, binding = 3) uniform samplerCube diffuseEnvironment;
layout(set = 0, binding = 4) uniform sampler2D brdfLut;

// The environment turned by its rotation about +Y: the world direction d sees the panorama at R^-1 d.
vec3 environmentDirection(vec3 d) {
    float c = lighting.environment.z, s = lighting.environment.w;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// The directional albedo of the specular lobe of reflectance f0, single scattering from the split-sum table
// (f_ab) plus the multiple-scattering energy Fdez-Aguera (2019) derives from it, with the Khronos sample
// renderer's roughness-dependent Fresnel: a white metal returns all the light it receives at any roughness.
vec3 singleScatteringAlbedo(vec3 f0, float NdotV, float roughness, vec2 f_ab) {
    vec3 fr = max(vec3(1.0 - roughness), f0) - f0;
    return (f0 + fr * pow(1.0 - NdotV, 5.0)) * f_ab.x + f_ab.y;
}
vec3 multipleScatteringAlbedo(vec3 singleScatter, vec3 f0, vec2 f_ab) {
    float ems = 1.0 - (f_ab.x + f_ab.y);
    vec3 fAverage = f0 + (1.0 - f0) / 21.0;
    return ems * singleScatter * fAverage / (1.0 - fAverage * ems);
}
vec3 environmentFresnel(vec3 f0, float NdotV, float roughness, vec2 f_ab) {
    vec3 singleScatter = singleScatteringAlbedo(f0, NdotV, roughness, f_ab);
    return singleScatter + multipleScatteringAlbedo(singleScatter, f0, f_ab);
}

// Lagarde's specular occlusion: how much of the specular lobe the ambient occlusion `ao` leaves, at perceptual
// roughness r.
float lagardeSpecularOcclusion(float NdotV, float r, float ao) {
    return clamp(pow(NdotV + ao, exp2(-16.0 * r - 1.0)) - 1.0 + ao, 0.0, 1.0);
}

// The directional albedo under the environment of a specular lobe of reflectance f0 and perceptual roughness r
// about N: the Fresnel albedo environmentLight weighs its specular radiance by.
vec3 environmentAlbedo(vec3 f0, vec3 N, vec3 V, float roughness) {
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    float r = clamp(roughness, float(kMinRoughness), 1.0);
    return environmentFresnel(f0, NdotV, r, textureLod(brdfLut, vec2(NdotV, r), 0.0).rg);
}

// Light from the environment leaving toward V, for the BRDF as pbr_brdf.glsl writes it (glTF's mix of a
// dielectric and a metal lobe): each lobe's specular radiance weighed by its Fresnel albedo, the dielectric's
// diffuse radiance by what its specular lobe leaves. Ambient occlusion darkens the diffuse part; the specular
// part gets Lagarde's specular occlusion derived from it.
vec3 environmentLight(vec3 N, vec3 V, Surface s, float occlusion) {
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    float r = clamp(s.roughness, float(kMinRoughness), 1.0);
    vec2 f_ab = textureLod(brdfLut, vec2(NdotV, r), 0.0).rg;
    vec3 R = reflect(-V, N);
    vec3 specular = textureLod(specularEnvironment, environmentDirection(R), r * lighting.environment.y).rgb;
    vec3 diffuse = textureLod(diffuseEnvironment, environmentDirection(N), 0.0).rgb;
    float specularOcclusion = lagardeSpecularOcclusion(NdotV, r, occlusion);
    vec3 dielectricFresnel = s.specularWeight * environmentFresnel(s.dielectricF0, NdotV, r, f_ab);
    vec3 metalFresnel = environmentFresnel(s.baseColor, NdotV, r, f_ab);
    vec3 dielectric = diffuse * s.baseColor * occlusion * (1.0 - s.transmission) * (1.0 - dielectricFresnel) +
                      specular * specularOcclusion * dielectricFresnel;
    return mix(dielectric, specular * specularOcclusion * metalFresnel, s.metallic) * lighting.environment.x;
}

#ifdef IBL_BRUTE_FORCE
layout(set = 0, binding = 7) uniform samplerCube environmentCube;
// The panorama as a distribution over lighting.bruteForce.z x .w cells: the rows' cumulative sums, then each
// row's (renderer/src/image_based_lighting.cpp).
layout(std430, set = 0, binding = 8) readonly buffer EnvironmentDistribution {
    float cdf[];
} environmentDistribution;

// A per-pixel offset in [0, 1)^2 (the PCG hash): each pixel's sample set is the same low-discrepancy set shifted
// (Cranley-Patterson rotation), so that the error left is noise between pixels, not a pattern shared by all.
vec2 pixelJitter() {
    uvec2 p = uvec2(gl_FragCoord.xy);
    uint v = p.x * 1973u + p.y * 9277u;
    v = v * 747796405u + 2891336453u;
    uint w = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
    w = (w >> 22u) ^ w;
    return vec2(float(w & 0xffffu), float(w >> 16u)) / 65536.0;
}

// The last i in [0, count) with cdf[first + i] <= xi: the cell xi falls in, never one of zero width.
uint findCell(uint first, uint count, float xi) {
    uint lo = 0u, hi = count;
    while (hi - lo > 1u) {
        uint mid = (lo + hi) / 2u;
        if (environmentDistribution.cdf[first + mid] <= xi) lo = mid;
        else hi = mid;
    }
    return lo;
}

// The density per steradian of a direction in cell (x, y) at sin(theta): uniform in (u, v) within the cell.
float environmentCellPdf(uint x, uint y, float sinTheta) {
    uint columns = uint(lighting.bruteForce.z), rows = uint(lighting.bruteForce.w);
    uint row = rows + 1u + y * (columns + 1u);
    float p = (environmentDistribution.cdf[y + 1u] - environmentDistribution.cdf[y]) *
              (environmentDistribution.cdf[row + x + 1u] - environmentDistribution.cdf[row + x]);
    return p * float(columns * rows) / (2.0 * kPi * kPi * max(sinTheta, 1e-6));
}

float environmentPdf(vec3 L) {
    vec3 d = environmentDirection(L);
    vec2 uv = panoramaUv(d);
    uint columns = uint(lighting.bruteForce.z), rows = uint(lighting.bruteForce.w);
    uint x = min(uint(uv.x * float(columns)), columns - 1u), y = min(uint(uv.y * float(rows)), rows - 1u);
    return environmentCellPdf(x, y, sqrt(max(1.0 - d.y * d.y, 0.0)));
}

// A world direction drawn from the environment's distribution: a row by the marginal sums, a cell within it
// by the row's, then uniformly in (u, v) within the cell.
vec3 sampleEnvironment(vec2 xi) {
    uint columns = uint(lighting.bruteForce.z), rows = uint(lighting.bruteForce.w);
    uint y = findCell(0u, rows, xi.y);
    float m0 = environmentDistribution.cdf[y], m1 = environmentDistribution.cdf[y + 1u];
    uint row = rows + 1u + y * (columns + 1u);
    uint x = findCell(row, columns, xi.x);
    float c0 = environmentDistribution.cdf[row + x], c1 = environmentDistribution.cdf[row + x + 1u];
    float u = (float(x) + clamp((xi.x - c0) / max(c1 - c0, 1e-30), 0.0, 1.0)) / float(columns);
    float v = (float(y) + clamp((xi.y - m0) / max(m1 - m0, 1e-30), 0.0, 1.0)) / float(rows);
    float phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
    vec3 p = vec3(-sin(phi) * sin(theta), cos(theta), cos(phi) * sin(theta));
    // The inverse of environmentDirection's rotation.
    float c = lighting.environment.z, s = lighting.environment.w;
    return vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

struct BruteForceSums {
    vec3 specular, diffuse, cosineRadiance;
};

// Adds the environment's light from direction L, drawn by one of the three strategies, weighed by the balance
// heuristic: the BRDF times the radiance over the sum of the three densities of L.
void addEnvironmentSample(inout BruteForceSums sums, vec3 L, vec3 N, vec3 V, float NdotV, float alpha, Surface s) {
    float NdotL = dot(N, L);
    // At a rim, a GGX sample can leave L = -V, which has no half vector (and no BRDF).
    vec3 halfway = L + V;
    float halfLength2 = dot(halfway, halfway);
    if (NdotL <= 0.0 || halfLength2 < 1e-12) return;
    vec3 H = halfway * inversesqrt(halfLength2);
    float NdotH = clamp(dot(N, H), 0.0, 1.0), VdotH = clamp(dot(V, H), 1e-4, 1.0);
    float D = float(distributionGgx(real3(N), real3(H), real(alpha)));
    float pdfSum = D * NdotH / (4.0 * VdotH) + NdotL / kPi + environmentPdf(L);
    vec3 radiance = textureLod(environmentCube, environmentDirection(L), 0.0).rgb * (NdotL / pdfSum);
    vec3 dielectricFresnel = vec3(fresnelSchlick(real3(s.dielectricF0), real(VdotH))) * s.specularWeight;
    vec3 F = mix(dielectricFresnel, vec3(fresnelSchlick(real3(s.baseColor), real(VdotH))), s.metallic);
    float visibility = float(visibilitySmithGgxCorrelated(real(NdotL), real(NdotV), real(alpha)));
    sums.specular += radiance * F * (D * visibility);
    sums.diffuse += radiance * (1.0 - dielectricFresnel) * s.baseColor * ((1.0 - s.metallic) * (1.0 - s.transmission) / kPi);
    sums.cosineRadiance += radiance / kPi;
}

// environmentLight without the split sum: the BRDF integrated against the full-resolution environment cube per
// pixel, from triples of directions drawn from the GGX lobe, the cosine lobe and the environment's radiance,
// combined by the balance heuristic (Veach 1997), as the CPU reference does. The multiple-scattering energy is
// the split sum's share of it times the cosine-weighted radiance the same samples estimate. What is left
// between this and the CPU reference is sampling noise and the cube's resolution; between this and
// environmentLight, the split sum itself.
vec3 environmentLightBruteForce(vec3 N, vec3 V, Surface s, float occlusion) {
    // An interpolated normal can face away from V at a silhouette, where no direction the BRDF is defined for
    // exists: V is moved just above the horizon, as the split sum's clamped n.v does.
    const float kMinNdotVBrute = 1e-2;
    if (dot(N, V) < kMinNdotVBrute) V = normalize(V + (kMinNdotVBrute - dot(N, V)) * N);
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    float r = clamp(s.roughness, float(kMinRoughness), 1.0);
    float alpha = r * r;
    mat3 frame = frameAround(N);
    uint count = uint(lighting.bruteForce.x);
    vec2 jitter = pixelJitter();
    BruteForceSums sums = BruteForceSums(vec3(0.0), vec3(0.0), vec3(0.0));
    for (uint i = 0u; i < count; ++i) {
        vec2 xi = fract(hammersley(i, count) + jitter);
        addEnvironmentSample(sums, reflect(-V, frame * sampleGgxHalfVector(xi, alpha)), N, V, NdotV, alpha, s);
        addEnvironmentSample(sums, frame * sampleCosineDirection(xi.yx), N, V, NdotV, alpha, s);
        addEnvironmentSample(sums, sampleEnvironment(fract(xi + vec2(0.7548777, 0.5698403))), N, V, NdotV, alpha, s);
    }
    float scale = 1.0 / float(max(count, 1u));
    vec2 f_ab = textureLod(brdfLut, vec2(NdotV, r), 0.0).rg;
    vec3 dielectricScatter =
        s.specularWeight *
        multipleScatteringAlbedo(singleScatteringAlbedo(s.dielectricF0, NdotV, r, f_ab), s.dielectricF0, f_ab);
    vec3 metalScatter = multipleScatteringAlbedo(singleScatteringAlbedo(s.baseColor, NdotV, r, f_ab), s.baseColor, f_ab);
    vec3 multipleScatter = mix(dielectricScatter, metalScatter, s.metallic);
    float specularOcclusion = lagardeSpecularOcclusion(NdotV, r, occlusion);
    vec3 light = sums.diffuse * scale * occlusion +
                 (sums.specular * scale + multipleScatter * sums.cosineRadiance * scale) * specularOcclusion;
    return light * lighting.environment.x;
}
#endif
#endif

#if defined(SHADOWS) && defined(FACET_STAGE_FRAGMENT)
const int kMaxShadowLayers = 16;

// Mirrored by ShadowData in renderer/src/gpu_layouts.hpp.
layout(set = 0, binding = 5) uniform Shadows {
    mat4 matrices[kMaxShadowLayers];    // world -> the layer's clip space
    vec4 layerTexel[kMaxShadowLayers];  // x texel size in world units (per unit distance if y = 1)
    vec4 cascadeSplits;                 // far view depth of each cascade
    vec4 viewDepthRow;
    vec4 params;                        // x cascades, y 1 / map size, z normal offset in texels, w PCF radius
} shadows;
layout(set = 0, binding = 6) uniform sampler2DArrayShadow shadowMap;

// The share of the light reaching P past the casters in `layer`: looked up from a point moved along the
// normal by a few shadow texels (so that a surface never shadows itself at the texel's own depth), through
// (2r+1)^2 bilinear comparisons a texel apart.
float shadowLayerVisibility(int layer, vec3 P, vec3 N) {
    vec4 texel = shadows.layerTexel[layer];
    float w = (shadows.matrices[layer] * vec4(P, 1.0)).w;
    float texelWorld = texel.x * (texel.y > 0.0 ? max(w, 0.0) : 1.0);
    vec4 clip = shadows.matrices[layer] * vec4(P + N * (shadows.params.z * texelWorld), 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    if (ndc.z >= 1.0) return 1.0;  // beyond the layer's far plane: nothing there casts
    vec2 uv = vec2(0.5 + 0.5 * ndc.x, 0.5 - 0.5 * ndc.y);  // NDC +y is row 0
    int radius = int(shadows.params.w);
    float step = shadows.params.y;
    float sum = 0.0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x)
            sum += texture(shadowMap, vec4(uv + vec2(x, y) * step, float(layer), ndc.z));
    float taps = float((2 * radius + 1) * (2 * radius + 1));
    return sum / taps;
}

// Which of the directional light's cascades covers P (cascades: -1 past the last).
int shadowCascade(vec3 P) {
    float depth = dot(shadows.viewDepthRow, vec4(P, 1.0));
    int count = int(shadows.params.x);
    for (int c = 0; c < count; ++c)
        if (depth <= shadows.cascadeSplits[c]) return c;
    return -1;
}

// The light of lighting.lights[i] that reaches P, for lights given shadow layers.
float shadowVisibility(LightData light, vec3 P, vec3 N) {
    int first = int(light.cone.z);
    int type = int(light.directionType.w);
    if (type == 0) {
        int cascade = shadowCascade(P);
        return cascade < 0 ? 1.0 : shadowLayerVisibility(first + cascade, P, N);
    }
    if (type == 2) return shadowLayerVisibility(first, P, N);
    // A point light's six faces, +X -X +Y -Y +Z -Z, picked by the major axis as cube sampling does.
    vec3 d = P - light.positionRange.xyz;
    vec3 a = abs(d);
    int face = a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0 : 1) : a.y >= a.z ? (d.y >= 0.0 ? 2 : 3) : (d.z >= 0.0 ? 4 : 5);
    return shadowLayerVisibility(first + face, P, N);
}
#endif

#ifndef LIGHT_COUNT
#define LIGHT_COUNT 0
#endif
