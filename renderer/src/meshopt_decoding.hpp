// EXT_meshopt_compression: buffer views decoded by Debian's libmeshoptimizer into the bytes they name, before
// any accessor reads them. Built only when CMake found it (FACET_HAS_MESHOPT).
#pragma once

#include "gltf_meshopt_json.hpp"
#include "tinygltf_config.hpp"

#include <string>

namespace facet::renderer::detail {

// Decodes every compressed buffer view of `model` in place: into its fallback buffer (which gets as many
// bytes as its views reach, and no more than their compressed bytes can decode to) or over the uncompressed
// copy a file may carry as well. Returns what is wrong, naming the buffer view, or an empty string.
std::string decodeMeshoptViews(tinygltf::Model& model, const FallbackBuffers& fallbacks);

} // namespace facet::renderer::detail
