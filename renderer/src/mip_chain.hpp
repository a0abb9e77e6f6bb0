// Mip levels of 8-bit RGBA images made on the CPU: on llvmpipe and lavapipe the GPU's blit-based mip
// generation costs 100-200 ms of shader compilation on first use in every process, more than a CPU box filter
// takes for a scene's textures, and the CPU makes the same levels on every backend.
#pragma once

#include <cstdint>
#include <vector>

namespace facet::renderer::detail {

// Level `n + 1` from level `n` (width x height, tightly packed RGBA8): each texel the average of the 2x2
// block it covers (the last row or column repeated where a side is odd), computed in linear light when `srgb`
// (alpha stays linear), rounded to nearest. The result is max(width / 2, 1) x max(height / 2, 1).
std::vector<uint8_t> halveRgba8(const std::vector<uint8_t>& level, uint32_t width, uint32_t height,
                                bool srgb);

} // namespace facet::renderer::detail
