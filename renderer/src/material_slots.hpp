// The vertex streams and texture maps of the scene shaders, defined once: what each is called, where the
// shaders read it and how it is stored.
#pragma once

#include "facet/descriptions.hpp"
#include "facet/renderer/scene.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace facet::renderer::detail {

// One vertex buffer per stream; a stream's index is its buffer slot and its shader input location.
enum Stream : uint32_t { Position, Normal, Tangent, UV0, UV1, Color, StreamCount };

struct StreamInfo {
    const char* name;
    VertexFormat format;
    uint32_t stride;
};
inline constexpr std::array<StreamInfo, StreamCount> kStreams{{{"positions", VertexFormat::Float3, 12},
                                                               {"normals", VertexFormat::Float3, 12},
                                                               {"tangents", VertexFormat::Float4, 16},
                                                               {"uv0", VertexFormat::Float2, 8},
                                                               {"uv1", VertexFormat::Float2, 8},
                                                               {"colours", VertexFormat::Float4, 16}}};

// A primitive's data for a stream; empty where it has none.
std::span<const std::byte> streamData(const Primitive& primitive, Stream stream);

// The material's texture maps, in the order of MaterialData::uvTransforms.
enum TextureSlot : uint32_t {
    BaseColorMap,
    MetallicRoughnessMap,
    NormalMap,
    OcclusionMap,
    EmissiveMap,
    SpecularMap,           // KHR_materials_specular: strength in alpha
    SpecularColorMap,      // KHR_materials_specular: F0's colour
    ClearcoatMap,          // KHR_materials_clearcoat: strength in red
    ClearcoatRoughnessMap, // KHR_materials_clearcoat: roughness in green
    ClearcoatNormalMap,    // KHR_materials_clearcoat: the coat's tangent-space normal
    SheenColorMap,         // KHR_materials_sheen: colour
    SheenRoughnessMap,     // KHR_materials_sheen: roughness in alpha
    TransmissionMap,       // KHR_materials_transmission: its share in red
    ThicknessMap,          // KHR_materials_volume: thickness in green
    TextureSlotCount
};

struct TextureSlotInfo {
    const char* shaderName;    // the sampler's name in the material shaders
    bool srgb;                 // colour data, sampled through an sRGB format
    TextureRef Material::*ref; // where the material names its texture
};
inline constexpr std::array<TextureSlotInfo, TextureSlotCount> kTextureSlots{
    {{"baseColorMap", true, &Material::baseColor},
     {"metallicRoughnessMap", false, &Material::metallicRoughness},
     {"normalMap", false, &Material::normal},
     {"occlusionMap", false, &Material::occlusion},
     {"emissiveMap", true, &Material::emissive},
     {"specularMap", false, &Material::specular},
     {"specularColorMap", true, &Material::specularColor},
     {"clearcoatMap", false, &Material::clearcoat},
     {"clearcoatRoughnessMap", false, &Material::clearcoatRoughness},
     {"clearcoatNormalMap", false, &Material::clearcoatNormal},
     {"sheenColorMap", true, &Material::sheenColor},
     {"sheenRoughnessMap", false, &Material::sheenRoughness},
     {"transmissionMap", false, &Material::transmission},
     {"thicknessMap", false, &Material::thickness}}};

} // namespace facet::renderer::detail
