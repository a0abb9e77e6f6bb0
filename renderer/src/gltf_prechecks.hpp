// Checks on a glTF file's bytes before tinygltf parses them: container damage tinygltf accepts or misreads,
// and JSON nested deep enough to exhaust the stack of its recursive value conversion.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace facet::renderer::detail {

// The JSON nesting (arrays and objects) that glTF content could use: real files nest about ten deep.
constexpr size_t kMaxJsonNesting = 256;

// Each returns the problem, or an empty string when there is none.
std::string glbContainerProblem(std::span<const uint8_t> file);
std::string jsonNestingProblem(std::string_view json);

// Of a GLB whose container passed glbContainerProblem: the length its header declares (bytes after it
// are not part of the GLB), and its JSON chunk.
size_t glbLength(std::span<const uint8_t> file);
std::string_view glbJson(std::span<const uint8_t> file);

} // namespace facet::renderer::detail
