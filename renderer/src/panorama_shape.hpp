// The shape every environment file must declare, checked from its header before a texel is allocated: a
// corrupt 400-byte header must not make the reader ask for gigabytes.
#pragma once

#include "facet/renderer/environment.hpp"

#include <cstdint>
#include <string>

namespace facet::renderer {

// What is wrong with a panorama of width x height texels, or an empty string when it can be read.
inline std::string panoramaShapeProblem(int64_t width, int64_t height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width <= 0 || height <= 0 || width > int64_t(kMaxPanoramaWidth))
        return "declares " + size + " texels; Facet reads panoramas up to " +
               std::to_string(kMaxPanoramaWidth) + " texels wide";
    const bool uniform = width == 1 && height == 1;
    if (!uniform && width != 2 * height)
        return "is " + size + ", not an equirectangular panorama (twice as wide as it is high)";
    return {};
}

} // namespace facet::renderer
