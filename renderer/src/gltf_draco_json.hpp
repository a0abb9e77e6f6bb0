// tinygltf 2.7 refuses an index accessor without a buffer view, which every KHR_draco_mesh_compression
// primitive has (its indices are in the compressed data). Before tinygltf parses a file that uses the
// extension, those primitives' "indices" are taken out of its JSON and handed to the loader, which reads them
// from the decoded data.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace facet::renderer::detail {

// (mesh, primitive) -> the index accessor taken out of it.
using DetachedIndices = std::map<std::pair<size_t, size_t>, int>;

// The JSON without the indices of its Draco-compressed primitives, or nothing when there are none (or the
// JSON does not parse: tinygltf will say why).
std::optional<std::string> detachDracoIndices(std::string_view json, DetachedIndices& detached);

// A GLB (its container already checked) with its JSON chunk replaced by `json`, padded with spaces.
std::vector<uint8_t> withGlbJson(std::span<const uint8_t> glb, std::string_view json);

} // namespace facet::renderer::detail
