#include "facet/renderer/scene_lights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facet::renderer {

void collectLights(const Scene& scene, const glm::mat4& viewMatrix, bool defaultLight, size_t maxLights,
                   FrameLights& out) {
    std::vector<WorldLight>& lights = out.lights;
    lights.clear();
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
        w.rank = l.type == Light::Type::Directional ? std::numeric_limits<float>::infinity() : l.intensity;
        lights.push_back(w);
    }
    if (lights.empty() && defaultLight) {
        const glm::mat4 camera = glm::inverse(viewMatrix);
        const glm::vec3 right = glm::vec3(camera[0]), up = glm::vec3(camera[1]), back = glm::vec3(camera[2]);
        WorldLight key;
        key.direction = glm::normalize(right * 0.4f - up * 0.7f - back * 0.6f);
        key.radiantColor = glm::vec3(3.0f);
        lights.push_back(key);
    }
    // A stable insertion sort, highest rank first: std::stable_sort would allocate, and lights are few.
    for (auto it = lights.begin(); it != lights.end(); ++it) {
        const auto place =
            std::upper_bound(lights.begin(), it, *it,
                             [](const WorldLight& a, const WorldLight& b) { return a.rank > b.rank; });
        std::rotate(place, it, it + 1);
    }
    out.dropped = lights.size() > maxLights ? lights.size() - maxLights : 0;
    if (lights.size() > maxLights) lights.resize(maxLights);
}

FrameLights collectLights(const Scene& scene, const glm::mat4& viewMatrix, bool defaultLight,
                          size_t maxLights) {
    FrameLights out;
    collectLights(scene, viewMatrix, defaultLight, maxLights, out);
    return out;
}

} // namespace facet::renderer
