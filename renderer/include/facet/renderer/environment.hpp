// Environments for image-based lighting: equirectangular HDR panoramas read from Radiance .hdr or OpenEXR
// .exr files, or the built-in sky made in code. A panorama holds linear radiance; the GPU and the CPU
// reference both light a scene from the same one.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace facet::renderer {

// Linear RGBA radiance (alpha 1), rows from the top (+Y) down. A world direction d (+Y up) is seen at
// u = 0.5 + atan2(-d.x, d.z) / 2pi, v = acos(d.y) / pi (the Khronos sample renderer's mapping: the centre
// column faces +Z, u = 0.25 faces +X), u from the left column, v from the top row.
struct Panorama {
    std::string name; // the file, or "default sky"
    uint32_t width = 0, height = 0;
    std::vector<glm::vec4> texels;
    glm::vec3 at(uint32_t x, uint32_t y) const { return glm::vec3(texels[size_t(y) * width + x]); }
};

// The largest value a texel keeps: the largest half float, which the GPU's cube maps hold.
constexpr float kMaxRadiance = 65504.0f;
// Panoramas are at most this many texels wide (and half as high): 512 MiB of float texels. Larger files are
// refused from their header, before anything is allocated; downsample them first.
constexpr uint32_t kMaxPanoramaWidth = 8192;

struct PanoramaLoad {
    Panorama panorama;
    std::vector<std::string> warnings; // texels that were not finite, negative or above kMaxRadiance
};

// Reads `file` by its content: Radiance RGBE (.hdr) through stb_image, OpenEXR through the OpenEXR library
// (when Facet was built with it: see openExrSupported()). Throws Error(Io) when the file cannot be read and
// Error(InvalidArgument) naming the file when it is no HDR image, is truncated or corrupt, lacks R, G and B,
// or is not a panorama (twice as wide as it is high, or a single texel of uniform radiance). Texels that are
// NaN, infinite, negative or larger than kMaxRadiance are replaced (NaN and negatives by 0, the rest by
// kMaxRadiance) and reported in `warnings`, naming the file; negatives above -0.01, the ringing of lossy
// OpenEXR compression, are zeroed without a warning.
PanoramaLoad loadPanorama(const std::filesystem::path& file);
bool openExrSupported();

// The built-in environment: a sky brightening toward the horizon over a darker ground, with a soft sun glow.
// Made in code, so a viewer needs no file; `width` x width/2 texels.
Panorama defaultSky(uint32_t width = 256);
// A uniform environment of `radiance` (the white furnace): 2 x 1 texels.
Panorama uniformPanorama(const glm::vec3& radiance);

// The panorama direction mapping above and its inverse, for the CPU reference and tests.
glm::vec2 panoramaUv(const glm::vec3& direction);
glm::vec3 panoramaDirection(const glm::vec2& uv);

} // namespace facet::renderer
