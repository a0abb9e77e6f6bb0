// What every scene the glTF importer returns must satisfy for the renderer to upload it safely. Shared by
// the corruption test and the importer's fuzz target.
#pragma once

#include "facet/renderer/scene.hpp"

#include <cmath>
#include <string>

namespace facet::test {

// The first rule the scene breaks, or an empty string.
inline std::string sceneInvariantViolation(const renderer::Scene& scene) {
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        for (const renderer::Primitive& p : scene.meshes[m].primitives) {
            const std::string where = "mesh " + std::to_string(m) + ": ";
            if (p.indices.size() % 3) return where + "an index count that is not a multiple of 3";
            for (uint32_t i : p.indices)
                if (i >= p.positions.size()) return where + "index " + std::to_string(i) + " out of range";
            for (const glm::vec3& v : p.positions)
                if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                    return where + "a position that is not finite";
        }
    for (size_t i = 0; i < scene.images.size(); ++i)
        if (scene.images[i].rgba.size() != size_t(scene.images[i].width) * scene.images[i].height * 4)
            return "image " + std::to_string(i) + ": pixels do not match its size";
    for (size_t t = 0; t < scene.textures.size(); ++t)
        if (scene.textures[t].image >= int(scene.images.size()))
            return "texture " + std::to_string(t) + ": no such image";
    for (size_t n = 0; n < scene.nodes.size(); ++n)
        for (int c : scene.nodes[n].children)
            if (c < 0 || size_t(c) >= scene.nodes.size()) return "node " + std::to_string(n) + ": no such child";
    return {};
}

} // namespace facet::test
