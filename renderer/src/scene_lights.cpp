#include "facet/renderer/scene_lights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facet::renderer {

FrameLights collectLights(const Scene& scene, const glm::mat4& viewMatrix, bool defaultLight,
                          size_t maxLights) {
    std::vector<std::pair<float, WorldLight>> candidates;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const int index = scene.nodes[n].light;
        if (index < 0) continue;
        const Light& l = scene.lights[size_t(index)];
        const glm::mat4& world = scene.world(int(n));
        WorldLight w;
        w.type = l.type;
        w.position = glm::vec3(world[3]);
        w.direction = glm::normalize(glm::vec3(world * glm::vec4(0, 0, -1, 0)));
        w.radiantColor = l.color * l.intensity;
        w.range = l.range;
        w.coneScale = 1.0f / std::max(0.001f, std::cos(l.innerConeAngle) - std::cos(l.outerConeAngle));
        w.coneOffset = -std::cos(l.outerConeAngle) * w.coneScale;
        const float rank =
            l.type == Light::Type::Directional ? std::numeric_limits<float>::max() : l.intensity;
        candidates.emplace_back(rank, w);
    }
    if (candidates.empty() && defaultLight) {
        const glm::mat4 camera = glm::inverse(viewMatrix);
        const glm::vec3 right = glm::vec3(camera[0]), up = glm::vec3(camera[1]), back = glm::vec3(camera[2]);
        WorldLight key;
        key.direction = glm::normalize(right * 0.4f - up * 0.7f - back * 0.6f);
        key.radiantColor = glm::vec3(3.0f);
        candidates.emplace_back(0.0f, key);
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    FrameLights out;
    out.dropped = candidates.size() > maxLights ? candidates.size() - maxLights : 0;
    for (size_t i = 0; i < std::min(candidates.size(), maxLights); ++i)
        out.lights.push_back(candidates[i].second);
    return out;
}

} // namespace facet::renderer
