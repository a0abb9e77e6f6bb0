// glTF 2.0 import (.gltf with external files or data URIs, and .glb) through tinygltf, with Facet's own
// checks on everything the renderer uses, so that a malformed file is an error naming the file and the
// problem.
#pragma once

#include "facet/renderer/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace facet::renderer {

struct GltfLoadResult {
    Scene scene;
    std::vector<std::string> warnings; // unsupported optional extensions, repairs made
};

// Throws Error(Io) for unreadable files and Error(InvalidArgument) for malformed content.
GltfLoadResult loadGltf(const std::filesystem::path& file);

} // namespace facet::renderer
