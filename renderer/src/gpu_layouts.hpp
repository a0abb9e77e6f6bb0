// The CPU mirrors of the blocks the scene shaders read (shaders/scene_interface.glsl, scene_lighting.glsl,
// material_params.glsl, sky.glsl, tonemap.glsl): std140 for uniform blocks, std430 for storage blocks.
#pragma once

#include "facet/renderer/scene_renderer.hpp"
#include "material_slots.hpp"

#include <glm/glm.hpp>

namespace facet::renderer::detail {

constexpr int kMaxLights = 8;

struct LightData {
    glm::vec4 positionRange;
    glm::vec4 directionType;
    glm::vec4 colorIntensity;
    glm::vec4 cone;
};
struct CameraData {
    glm::mat4 viewProjection;
    glm::vec4 cameraPosition;
};
struct LightingData {
    glm::vec4 ambient;
    glm::vec4 environment;
    glm::vec4 bruteForce;
    LightData lights[kMaxLights];
};
struct ShadowData {
    glm::mat4 matrices[kMaxShadowLayers]; // world -> the layer's clip space
    // x: a shadow texel's size in world units (per unit of distance for perspective layers), y: 1 for
    // perspective layers
    glm::vec4 layerTexel[kMaxShadowLayers];
    glm::vec4 cascadeSplits; // the far view depth of each cascade
    glm::vec4 viewDepthRow;  // view depth = dot(viewDepthRow, (world position, 1))
    glm::vec4 params;        // x cascades, y 1 / map size, z normal offset in texels, w filter radius
};
struct SkyData {
    glm::mat4 inverseViewProjection;
    glm::vec4 params;
};
struct DisplayData {
    glm::vec4 exposure;
};
struct MaterialData {
    glm::vec4 baseColorFactor;
    glm::vec4 emissive;
    glm::vec4 factors;
    glm::vec4 alpha;
    glm::ivec4 texCoordSets;
    glm::ivec4 texCoordSets2;
    glm::ivec4 texCoordSets3;
    glm::ivec4 texCoordSets4;
    glm::vec4 dielectric; // rgb: F0 before the colour map (Material::dielectricF0Factor), a: specular factor
    glm::vec4 clearcoat;  // factor, roughness, normal scale
    glm::vec4 sheen;      // colour, roughness
    glm::vec4 transmission; // factor, thickness factor, ior
    glm::vec4 absorption;   // rgb: Material::absorption()
    glm::mat4 uvTransforms[TextureSlotCount];
};
// One per mesh instance, in the Objects storage block.
struct ObjectData {
    glm::mat4 model;
    glm::mat4 normalMatrix;
};

} // namespace facet::renderer::detail
