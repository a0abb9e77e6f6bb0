// The lights of the frame, for the shaders that are lit; mirrored by renderer/src/scene_renderer.cpp. The
// renderer compiles each lit variant for the number of lights the scene has (LIGHT_COUNT), so the loop over
// them has a fixed trip count and a scene without lights runs none.
#pragma once
#include "scene_interface.glsl"
#feature LIGHT_COUNT
#feature IMAGE_BASED_LIGHTING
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
vec3 environmentFresnel(vec3 f0, float NdotV, float roughness, vec2 f_ab) {
    vec3 fr = max(vec3(1.0 - roughness), f0) - f0;
    vec3 kS = f0 + fr * pow(1.0 - NdotV, 5.0);
    vec3 singleScatter = kS * f_ab.x + f_ab.y;
    float ems = 1.0 - (f_ab.x + f_ab.y);
    vec3 fAverage = f0 + (1.0 - f0) / 21.0;
    vec3 multipleScatter = ems * singleScatter * fAverage / (1.0 - fAverage * ems);
    return singleScatter + multipleScatter;
}

// Light from the environment leaving toward V, for the glTF metallic-roughness BRDF as pbr_brdf.glsl writes it
// (f0 = mix(0.04, base colour, metallic), the diffuse colour base colour (1 - metallic) under 1 - F): the specular
// radiance weighed by the lobe's Fresnel albedo, the diffuse radiance by what the lobe leaves. Ambient occlusion
// darkens the diffuse part; the specular part gets Lagarde's specular occlusion derived from it.
vec3 environmentLight(vec3 N, vec3 V, vec3 baseColor, float metallic, float roughness, float occlusion) {
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    float r = clamp(roughness, float(kMinRoughness), 1.0);
    vec2 f_ab = textureLod(brdfLut, vec2(NdotV, r), 0.0).rg;
    vec3 R = reflect(-V, N);
    vec3 specular = textureLod(specularEnvironment, environmentDirection(R), r * lighting.environment.y).rgb;
    vec3 diffuse = textureLod(diffuseEnvironment, environmentDirection(N), 0.0).rgb;
    float specularOcclusion =
        clamp(pow(NdotV + occlusion, exp2(-16.0 * r - 1.0)) - 1.0 + occlusion, 0.0, 1.0);
    vec3 F = environmentFresnel(mix(vec3(0.04), baseColor, metallic), NdotV, r, f_ab);
    vec3 light = diffuse * baseColor * (1.0 - metallic) * occlusion * (1.0 - F) + specular * specularOcclusion * F;
    return light * lighting.environment.x;
}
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
