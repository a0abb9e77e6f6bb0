// OpenEXR decoding for loadPanorama, apart so that only this file needs the OpenEXR headers (and a build
// without the library still loads Radiance files, and says why an .exr cannot be read).
#pragma once

#include "facet/renderer/environment.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace facet::renderer {

extern const bool kOpenExrBuiltIn;
// The R, G and B channels of the file's data window, in float; throws Error(InvalidArgument) naming the file.
PanoramaLoad readOpenExr(const std::filesystem::path& file, const std::vector<uint8_t>& bytes);

} // namespace facet::renderer
