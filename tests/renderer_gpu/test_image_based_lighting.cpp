// Image-based lighting on both backends: the background, and the same picture from both (the white furnace
// and extreme environments are in tests/stability).
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

// Lit by the environment alone, seen in linear HDR.
RenderSettings environmentOnly() {
    RenderSettings s;
    s.msaa = 1;
    s.ambient = glm::vec3(0.0f);
    s.defaultLight = false;
    s.background = Background::Color;
    s.clearColor = glm::vec3(0.0f);
    s.hdrFormat = Format::RGBA32_FLOAT;
    return s;
}

} // namespace

TEST_CASE("the environment behind the scene is the panorama seen through the view, turned by its rotation",
          "[renderer-gpu][ibl]") {
    // Red toward +X, green toward -X, blue everywhere else.
    Panorama p;
    p.name = "axes";
    p.width = 64;
    p.height = 32;
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x) {
            const glm::vec3 d = panoramaDirection({(float(x) + 0.5f) / 64.0f, (float(y) + 0.5f) / 32.0f});
            p.texels.push_back(d.x > 0.9f    ? glm::vec4(1, 0, 0, 1)
                               : d.x < -0.9f ? glm::vec4(0, 1, 0, 1)
                                             : glm::vec4(0, 0, 1, 1));
        }
    Scene empty;
    empty.touch();
    View v;
    v.position = glm::vec3(0.0f);
    v.view = glm::lookAt(v.position, glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)); // looking down +X
    v.projection = glm::perspectiveRH_ZO(0.3f, 1.0f, 0.1f, 10.0f);
    RenderSettings s = environmentOnly();
    s.background = Background::Environment;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        for (const auto& [rotation, expected] :
             {std::pair{0.0f, glm::vec3(1, 0, 0)}, std::pair{180.0f, glm::vec3(0, 1, 0)}}) {
            INFO("rotation " << rotation);
            s.environmentRotation = rotation;
            const test::RenderedScene r = test::renderScene(backend, empty, v, s, 8, 8, &p);
            const auto centre = toRGBA32F(r.hdr).pixels[4 * 8 + 4];
            for (int c = 0; c < 3; ++c) CHECK(centre[size_t(c)] == Approx(expected[c]).margin(0.02));
            CHECK(r.stats.validationErrors + r.stats.validationWarnings == 0);
        }
    }
}

TEST_CASE("OpenGL and Vulkan light the default scene by the built-in sky alike", "[renderer-gpu][ibl]") {
    const Scene scene = makeDefaultScene();
    const View view = frameBounds(scene.worldBounds(), 160.0f / 120.0f, 0.3f, 0.3f, 0.75f);
    RenderSettings settings;
    settings.ambient = glm::vec3(0.0f);
    const Panorama sky = defaultSky();
    const test::RenderedScene gl = test::renderScene(Backend::OpenGL, scene, view, settings, 160, 120, &sky);
    const test::RenderedScene vk = test::renderScene(Backend::Vulkan, scene, view, settings, 160, 120, &sky);
    const double db = test::psnr(gl.output, vk.output);
    std::printf("default scene under the built-in sky: OpenGL against Vulkan %.1f dB\n", db);
    CHECK(db >= 45.0);
    CHECK(test::nonFiniteCount(gl.hdr) + test::nonFiniteCount(vk.hdr) == 0);
}
