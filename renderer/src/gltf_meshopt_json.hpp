// EXT_meshopt_compression keeps a compressed buffer view's decoded bytes in a "fallback" buffer, which a file
// that requires the extension need not store (it has no uri): tinygltf 2.7 refuses such a buffer. Before
// tinygltf parses a file, each fallback buffer without data is given a placeholder byte, and the length it
// declares is handed to the decoder, which gives it its bytes (meshopt_decoding.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace facet::renderer::detail {

// Fallback buffer -> the byteLength it declared.
using FallbackBuffers = std::map<size_t, uint64_t>;

// The JSON with its fallback buffers given placeholders, or nothing when it has none (or does not parse:
// tinygltf will say why).
std::optional<std::string> emptyMeshoptFallbacks(std::string_view json, FallbackBuffers& fallbacks);

} // namespace facet::renderer::detail
