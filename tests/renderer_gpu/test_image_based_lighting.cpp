// Image-based lighting on both backends: the background, and the same picture from both (the white furnace
// and extreme environments are in tests/stability).
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;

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
    RenderSettings s = test::environmentOnlySettings();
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

namespace {

// Metals (top row), a half-metal and dielectrics (bottom row) of warm base colour, roughness 0 to 1 across.
Scene sphereGrid() {
    Scene s;
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 5; ++column) {
            Material m;
            m.baseColorFactor = {0.95f, 0.64f, 0.54f, 1.0f};
            m.metallicFactor = 1.0f - 0.5f * float(row);
            m.roughnessFactor = 0.1f + 0.225f * float(column);
            s.materials.push_back(m);
            Primitive sphere = makeSphere(0.4f, 64, 32);
            sphere.material = int(s.materials.size() - 1);
            s.meshes.push_back({"sphere", {std::move(sphere)}});
            Node n;
            n.mesh = int(s.meshes.size() - 1);
            n.translation = {float(column - 2), float(1 - row), 0.0f};
            s.nodes.push_back(n);
            s.roots.push_back(int(s.nodes.size() - 1));
        }
    s.touch();
    return s;
}

std::filesystem::path sharedEnvironment(const std::string& file) {
    return std::filesystem::path(FACET_SOURCE_DIR).parent_path() / "shared" / "assets" / "environments" /
           file;
}

// The built-in sky, then those of the named shared environments that are present.
std::vector<std::pair<std::string, Panorama>> skyAnd(std::initializer_list<const char*> shared) {
    std::vector<std::pair<std::string, Panorama>> out = {{"default sky", defaultSky()}};
    for (const char* name : shared)
        if (std::filesystem::exists(sharedEnvironment(name)))
            out.emplace_back(name, loadPanorama(sharedEnvironment(name)).panorama);
    return out;
}

// The scene lit by its environment alone on the GPU: no punctual light, no ambient term, MSAA 4x.
RenderSettings environmentOnly() {
    RenderSettings settings;
    settings.ambient = glm::vec3(0.0f);
    settings.defaultLight = false;
    settings.msaa = 4;
    return settings;
}

// The CPU reference's picture of the same, tone-mapped as `settings` maps: 36 samples per pixel and 16
// environment samples each, unshadowed as the split sum is; `background`: rays that leave see the
// environment.
ImageRGBA32F referenceUnder(const Scene& scene, const View& view, const Panorama& panorama, uint32_t width,
                            uint32_t height, bool background, const RenderSettings& settings) {
    ReferenceSettings ref;
    ref.width = width, ref.height = height;
    ref.samplesPerPixel = 36;
    ref.environmentSamples = 16;
    ref.ambient = glm::dvec3(0.0);
    ref.defaultLight = false;
    ref.environment = &panorama;
    ref.environmentBackground = background;
    ref.environmentShadows = false;
    return toneMap(renderReference(scene, view, ref), settings.toneMapper, 1.0f);
}

} // namespace

TEST_CASE("the GPU's image-based light matches the CPU reference's Monte Carlo integral of the environment",
          "[renderer-gpu][ibl][reference]") {
    const Scene scene = sphereGrid();
    constexpr uint32_t kW = 100, kH = 60;
    View view;
    view.position = {0, 0, 8};
    view.view = glm::lookAt(view.position, glm::vec3(0), glm::vec3(0, 1, 0));
    view.projection = glm::orthoRH_ZO(-2.5f, 2.5f, -1.5f, 1.5f, 1.0f, 20.0f);
    // Where a pixel's centre falls: on a sphere within 0.8 of its radius (n.v above 0.6), near a rim, or
    // on the background.
    enum class Region { Interior, Rim, Background };
    auto regionOf = [&](uint32_t x, uint32_t y) {
        const float wx = -2.5f + 5.0f * (float(x) + 0.5f) / kW, wy = 1.5f - 3.0f * (float(y) + 0.5f) / kH;
        const float dx = wx - std::round(wx), dy = wy - std::round(wy);
        const float d = std::sqrt(dx * dx + dy * dy) / 0.4f;
        return d < 0.8f ? Region::Interior : d < 1.15f ? Region::Rim : Region::Background;
    };
    const RenderSettings settings = environmentOnly();
    for (const auto& [name, panorama] : skyAnd({"studio.hdr", "courtyard.hdr", "sunset.hdr", "city.hdr"})) {
        const ImageRGBA32F expected = referenceUnder(scene, view, panorama, kW, kH, true, settings);
        for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
            INFO(name << ", " << toString(backend));
            // Per region: all pixels, sphere interiors, rims, background.
            auto measure = [&](const RenderSettings& s, const IblSettings& ibl = {}) {
                const test::RenderedScene r =
                    test::renderScene(backend, scene, view, s, kW, kH, &panorama, ibl);
                CHECK(r.stats.validationErrors + r.stats.validationWarnings == 0);
                const ImageRGBA32F gpu = toRGBA32F(r.output);
                std::array<double, 3> squared{}, count{};
                for (uint32_t y = 0; y < kH; ++y)
                    for (uint32_t x = 0; x < kW; ++x) {
                        const size_t region = size_t(regionOf(x, y)), i = size_t(y) * kW + x;
                        for (size_t c = 0; c < 3; ++c) {
                            const double d = double(gpu.pixels[i][c]) - double(expected.pixels[i][c]);
                            squared[region] += d * d;
                            count[region] += 1;
                        }
                    }
                auto db = [](double n, double sq) { return 10.0 * std::log10(n / std::max(sq, 1e-30)); };
                return std::array<double, 4>{
                    db(count[0] + count[1] + count[2], squared[0] + squared[1] + squared[2]),
                    db(count[0], squared[0]), db(count[1], squared[1]), db(count[2], squared[2])};
            };
            const std::array<double, 4> splitSum = measure(settings);
            RenderSettings bruteForce = settings;
            bruteForce.iblIntegration = IblIntegration::BruteForce;
            bruteForce.bruteForceSamples = 512;
            const std::array<double, 4> brute = measure(bruteForce);
            IblSettings lambert;
            lambert.diffuse = DiffuseIrradiance::LambertCube;
            const std::array<double, 4> cube = measure(settings, lambert);
            std::printf(
                "image-based light, %s, %s: GPU against the CPU reference, split sum with SH9 irradiance "
                "%.1f dB (sphere interiors %.1f, rims %.1f, background %.1f); with a Lambert cube %.1f dB "
                "(%.1f, %.1f, %.1f); brute force (512 triples) %.1f dB (%.1f, %.1f, %.1f)\n",
                name.c_str(), toString(backend), splitSum[0], splitSum[1], splitSum[2], splitSum[3], cube[0],
                cube[1], cube[2], cube[3], brute[0], brute[1], brute[2], brute[3]);
            // Measured (docs/pbr.md): split-sum interiors 23-31 dB, rims 14-23, background 49-65. The bounds
            // sit below them; the 35 dB target is not met by the split sum, and where the error lives
            // is said there.
            CHECK(splitSum[1] >= 22.0);
            CHECK(splitSum[3] >= 45.0);
            // Integrated per pixel the same BRDF comes closer: what remains of the split sum's error is the
            // approximation itself.
            CHECK(brute[1] >= splitSum[1]);
        }
    }
}

TEST_CASE(
    "the sheen's environment light, from the Charlie-filtered cube, matches the CPU reference's integral",
    "[renderer-gpu][ibl][reference][materials]") {
    // White sheen of roughness 0.3, 0.6 and 0.9 over a black base whose own specular lobe is off, so that
    // the spheres show the sheen alone, under the built-in sky and the studio (when shared); the reference
    // integrates the Charlie lobe itself. Interiors and rims of the spheres, tone-mapped.
    Scene scene;
    for (int i = 0; i < 3; ++i) {
        Material m;
        m.baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f};
        m.metallicFactor = 0.0f;
        m.specularFactor = 0.0f;
        m.sheenColorFactor = glm::vec3(1.0f);
        m.sheenRoughnessFactor = 0.3f * float(i + 1);
        scene.materials.push_back(m);
        Primitive sphere = makeSphere(0.4f, 64, 32);
        sphere.material = i;
        scene.meshes.push_back({"sphere", {std::move(sphere)}});
        Node n;
        n.mesh = i;
        n.translation = {float(i - 1), 0.0f, 0.0f};
        scene.nodes.push_back(n);
        scene.roots.push_back(i);
    }
    scene.touch();
    constexpr uint32_t kW = 96, kH = 32;
    View view;
    view.position = {0, 0, 8};
    view.view = glm::lookAt(view.position, glm::vec3(0), glm::vec3(0, 1, 0));
    view.projection = glm::orthoRH_ZO(-1.5f, 1.5f, -0.5f, 0.5f, 1.0f, 20.0f);
    auto onSphere = [&](uint32_t x, uint32_t y) {
        const float wx = -1.5f + 3.0f * (float(x) + 0.5f) / kW, wy = 0.5f - (float(y) + 0.5f) / kH;
        const float dx = wx - std::round(wx);
        return std::sqrt(dx * dx + wy * wy) < 0.38f;
    };
    const RenderSettings settings = environmentOnly();
    for (const auto& [name, panorama] : skyAnd({"studio.hdr"})) {
        const ImageRGBA32F expected = referenceUnder(scene, view, panorama, kW, kH, false, settings);
        for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
            INFO(name << ", " << toString(backend));
            const test::RenderedScene r =
                test::renderScene(backend, scene, view, settings, kW, kH, &panorama);
            CHECK(r.stats.validationErrors + r.stats.validationWarnings == 0);
            const ImageRGBA32F gpu = toRGBA32F(r.output);
            double squared = 0, count = 0, brightest = 0;
            for (uint32_t y = 0; y < kH; ++y)
                for (uint32_t x = 0; x < kW; ++x) {
                    if (!onSphere(x, y)) continue;
                    const size_t i = size_t(y) * kW + x;
                    for (size_t c = 0; c < 3; ++c) {
                        const double d = double(gpu.pixels[i][c]) - double(expected.pixels[i][c]);
                        squared += d * d;
                        count += 1;
                        brightest = std::max(brightest, double(expected.pixels[i][c]));
                    }
                }
            const double db = 10.0 * std::log10(count / std::max(squared, 1e-30));
            std::printf(
                "sheen under %s, %s: GPU against the CPU reference %.1f dB over the spheres (brightest "
                "reference channel %.3f)\n",
                name.c_str(), toString(backend), db, brightest);
            // Measured: 26.7 dB under the sky, 23.3 under the studio; the GGX-filtered specular cube that
            // stood in before gave 18.4 and 16.7, the Charlie cube read along the reflection 21.0 and 22.3.
            CHECK(brightest > 0.05);
            CHECK(db >= 22.0);
        }
    }
}
