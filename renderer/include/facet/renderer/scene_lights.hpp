// The lights a frame uses, in world space: the scene's own, or a key light when it has none, with the rule
// for which ones are kept when there are more than a draw can take. The GPU renderer and the CPU reference
// share it.
#pragma once

#include "facet/renderer/scene.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace facet::renderer {

struct WorldLight {
    Light::Type type = Light::Type::Directional;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // the way the light shines
    glm::vec3 radiantColor{1.0f};           // colour times intensity (lux or candela)
    float range = 0.0f;                     // 0: infinite
    float coneScale = 1.0f, coneOffset = 0.0f;
    float rank = 0.0f; // which lights are kept first: +infinity for directional ones, else the intensity
};

struct FrameLights {
    std::vector<WorldLight> lights;
    size_t dropped = 0; // beyond `maxLights`
};

// Directional lights first, then the most intense of the rest, at most `maxLights`. A scene without lights
// gets, when `defaultLight` is set, one 3 lux directional key light from over the viewer's left shoulder.
FrameLights collectLights(const Scene& scene, const glm::mat4& viewMatrix, bool defaultLight,
                          size_t maxLights);
// The same into `out`, reusing its storage: a renderer calling it every frame allocates nothing.
void collectLights(const Scene& scene, const glm::mat4& viewMatrix, bool defaultLight, size_t maxLights,
                   FrameLights& out);

} // namespace facet::renderer
