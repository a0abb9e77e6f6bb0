// The directional albedo of KHR_materials_sheen's lobe for a white sheen, E(n.v, roughness): what the sheen
// takes from the light reaching the material below it (the extension's albedo scaling).
#pragma once

#include "facet/device.hpp"

#include <cstdint>
#include <vector>

namespace facet::renderer::detail {

constexpr uint32_t kSheenAlbedoSize = 32;

// E at texel centres: n.v = (x + 0.5) / size across, perceptual roughness = (y + 0.5) / size down; integrated
// on the CPU over the hemisphere of light directions.
std::vector<float> sheenAlbedoTable();

// The table as the texture pbr.glsl's `sheenAlbedoLut` samples (RGBA16F, E in red).
Texture makeSheenAlbedoTexture(Device& device);

} // namespace facet::renderer::detail
