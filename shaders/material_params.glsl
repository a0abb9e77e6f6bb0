// The material block every scene shader reads; mirrored by MaterialData in renderer/src/gpu_layouts.hpp.
#pragma once

layout(set = 1, binding = 0) uniform MaterialParams {
    vec4 baseColorFactor;
    vec4 emissive;           // rgb: emissive factor times KHR_materials_emissive_strength
    vec4 factors;            // metallic, roughness (SPECULAR_GLOSSINESS: glossiness), normal scale, occlusion strength
    vec4 alpha;              // x: cutoff
    ivec4 texCoordSets;      // per map: base colour, metallic-roughness, normal, occlusion
    ivec4 texCoordSets2;     // emissive, specular, specular colour, clear coat
    ivec4 texCoordSets3;     // clear-coat roughness, clear-coat normal, sheen colour, sheen roughness
    ivec4 texCoordSets4;     // transmission, thickness
    vec4 dielectric;         // rgb: F0 from the ior times the specular colour factor (unclamped), a: specular factor
    vec4 clearcoat;          // factor, roughness, normal scale
    vec4 sheen;              // rgb: colour, a: roughness
    vec4 transmission;       // x: transmission factor, y: thickness factor, z: ior
    vec4 absorption;         // rgb: the volume's absorption per unit length
    mat4 uvTransforms[14];   // KHR_texture_transform per map (upper 3x3), same order
} material;
