// KHR_draco_mesh_compression: a primitive's triangles and attributes decoded from its Draco-compressed buffer
// view by Debian's libdraco. Built only when CMake found it (FACET_HAS_DRACO).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace facet::renderer::detail {

struct DracoPrimitive {
    uint32_t vertexCount = 0;
    std::vector<uint32_t> indices;                // a triangle list
    std::map<int, std::vector<float>> attributes; // by Draco attribute id: `components` floats per vertex
};

// `attributes`: the (Draco id, components per vertex) the file's extension names. Returns an empty string and
// fills `out`, or returns what is wrong: the bytes do not decode, do not hold a triangle mesh, or lack an id.
std::string decodeDraco(std::span<const unsigned char> bytes,
                        const std::vector<std::pair<int, int>>& attributes, DracoPrimitive& out);

} // namespace facet::renderer::detail
