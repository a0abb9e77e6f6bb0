// One frame of a scene through SceneRenderer on a fresh device of the given backend, for the renderer tests.
#pragma once

#include "facet/facet.hpp"
#include "facet/renderer/scene_renderer.hpp"

namespace facet::test {

struct RenderedScene {
    TextureData output; // RGBA8_SRGB
    TextureData hdr;    // the resolved HDR target
    DeviceStats stats;  // after every object of the frame is gone
};

// With `environment`, the scene is lit by it (SceneRenderer::setEnvironment with `ibl`).
RenderedScene renderScene(Backend backend, const renderer::Scene& scene, const renderer::View& view,
                          const renderer::RenderSettings& settings, uint32_t width, uint32_t height,
                          const renderer::Panorama* environment = nullptr,
                          const renderer::IblSettings& ibl = {});

// Settings that light a scene by its environment alone (no punctual lights, no ambient term, MSAA 1x) and
// show it in linear RGBA32F HDR, against a black clear colour.
renderer::RenderSettings environmentOnlySettings();

// A 6 x 6 floor at y = 0 (white, rough) with a sphere of radius 0.5 resting on it at the origin and a
// smaller one floating at (1.2, 1.1, -0.8): shadows that touch their caster and shadows that do not. No
// lights: addLight puts them in.
renderer::Scene floorAndSpheres();
// A light at `position` shining along `direction`, as a node of its own; touches the scene.
void addLight(renderer::Scene& scene, const renderer::Light& light, glm::vec3 position, glm::vec3 direction);

// Channels that are NaN or infinite.
size_t nonFiniteCount(const TextureData& data);

} // namespace facet::test
