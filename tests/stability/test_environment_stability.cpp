// Image-based lighting at its numerical limits on both backends: the white furnace, and environments built to
// break the prefiltering (a sun far brighter than the sky, all black, a single texel).
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

constexpr uint32_t kSpheres = 5, kWidth = 200, kHeight = 40;

constexpr float kRadius = 0.18f;

// What lies over or in the spheres' material: a clear coat, a white sheen of that strength (each with the
// sphere's roughness), a share of transmission.
struct Layers {
    float coat = 0.0f, sheen = 0.0f, transmission = 0.0f;
};

// A row of spheres of white base colour, `metallic`, roughness 0 to 1 from left to right, with `layers`.
Scene sphereRow(float metallic, const Layers& layers = {}) {
    Scene s;
    for (uint32_t i = 0; i < kSpheres; ++i) {
        Material m;
        m.baseColorFactor = glm::vec4(1.0f);
        m.metallicFactor = metallic;
        m.roughnessFactor = float(i) / float(kSpheres - 1);
        m.clearcoatFactor = layers.coat;
        m.clearcoatRoughnessFactor = m.roughnessFactor;
        m.sheenColorFactor = glm::vec3(layers.sheen);
        m.sheenRoughnessFactor = m.roughnessFactor;
        m.transmissionFactor = layers.transmission;
        s.materials.push_back(m);
        Primitive sphere = makeSphere(kRadius, 48, 24);
        sphere.material = int(i);
        s.meshes.push_back({"sphere " + std::to_string(i), {std::move(sphere)}});
        Node n;
        n.mesh = int(i);
        n.translation = {-0.8f + 0.4f * float(i), 0.0f, 0.0f};
        s.nodes.push_back(n);
        s.roots.push_back(int(i));
    }
    s.touch();
    return s;
}

View rowView() {
    View v;
    v.position = {0, 0, 3};
    v.view = glm::lookAt(v.position, glm::vec3(0), glm::vec3(0, 1, 0));
    v.projection = glm::orthoRH_ZO(-1.0f, 1.0f, -0.2f, 0.2f, 0.5f, 6.0f);
    return v;
}

struct Furnace {
    float worst = 0;                         // the largest |radiance - 1| over the spheres' pixels
    size_t covered = 0;                      // pixels the spheres cover
    double mean = 0;                         // of the spheres' pixels' red channel
    std::array<float, kSpheres> brightest{}; // per sphere (roughness), the largest radiance
};

// Whether pixel i's centre lies inside a sphere's outline (a little inside the true circle, which the
// tessellated sphere does not quite reach).
bool onSphere(size_t i) {
    const float x = -1.0f + 2.0f * (float(i % kWidth) + 0.5f) / kWidth;
    const float y = 0.2f - 0.4f * (float(i / kWidth) + 0.5f) / kHeight;
    const float centre = -0.8f + 0.4f * std::round((x + 0.8f) / 0.4f);
    return (x - centre) * (x - centre) + y * y < 0.97f * kRadius * 0.97f * kRadius;
}

Furnace furnace(Backend backend, float metallic, const IblSettings& ibl = {},
                const RenderSettings& settings = test::environmentOnlySettings(), const Layers& layers = {}) {
    const Panorama white = uniformPanorama(glm::vec3(1.0f));
    const test::RenderedScene r = test::renderScene(backend, sphereRow(metallic, layers), rowView(), settings,
                                                    kWidth, kHeight, &white, ibl);
    CHECK(r.stats.validationErrors + r.stats.validationWarnings == 0);
    CHECK(r.stats.totalLiveObjects() == 0);
    const ImageRGBA32F hdr = toRGBA32F(r.hdr);
    Furnace f;
    for (size_t i = 0; i < hdr.pixels.size(); ++i) {
        const auto& p = hdr.pixels[i];
        if (!onSphere(i)) continue;
        ++f.covered;
        float& brightest = f.brightest[(i % kWidth) / (kWidth / kSpheres)];
        for (int c = 0; c < 3; ++c) {
            f.worst = std::max(f.worst, std::abs(p[size_t(c)] - 1.0f));
            brightest = std::max(brightest, p[size_t(c)]);
        }
        f.mean += double(p[0]);
    }
    f.mean /= double(std::max<size_t>(f.covered, 1));
    // Each sphere's centre is covered.
    for (uint32_t i = 0; i < kSpheres; ++i) {
        const auto& centre = hdr.pixels[size_t(kHeight / 2) * kWidth + (kWidth / 10) * (2 * i + 1)];
        CHECK(centre[1] > 0.5f);
    }
    return f;
}

} // namespace

TEST_CASE(
    "white furnace: under a uniform environment of radiance 1 white spheres return 1 at every roughness",
    "[renderer-gpu][ibl][stability]") {
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        const Furnace metal = furnace(backend, 1.0f);
        const Furnace dielectric = furnace(backend, 0.0f);
        std::printf("%s white furnace over %zu pixels: worst |L - 1| metal %.4f, dielectric %.4f\n",
                    toString(backend), metal.covered, metal.worst, dielectric.worst);
        // Five spheres of radius 0.18 in a 2 x 0.4 view of 200 x 40 pixels: about 5 pi 18^2 pixels.
        CHECK(metal.covered > 4500);
        CHECK(metal.worst <= 0.02f);
        CHECK(dielectric.worst <= 0.02f);
        // The diffuse cube made by sampling (a Lambert cube), and the environment integrated per pixel.
        IblSettings lambert;
        lambert.diffuse = DiffuseIrradiance::LambertCube;
        RenderSettings bruteForce = test::environmentOnlySettings();
        bruteForce.iblIntegration = IblIntegration::BruteForce;
        bruteForce.bruteForceSamples = 1024;
        const Furnace cube = furnace(backend, 0.0f, lambert);
        const Furnace bruteMetal = furnace(backend, 1.0f, {}, bruteForce);
        const Furnace bruteDielectric = furnace(backend, 0.0f, {}, bruteForce);
        std::printf("%s white furnace: dielectric with a Lambert irradiance cube %.4f; brute force (1024 "
                    "triples) metal %.4f (mean %.4f), dielectric %.4f (mean %.4f)\n",
                    toString(backend), cube.worst, bruteMetal.worst, bruteMetal.mean, bruteDielectric.worst,
                    bruteDielectric.mean);
        CHECK(cube.worst <= 0.02f);
        // Integrated per pixel, a white metal's worst pixel is sampling noise (measured 0.068 at 64 triples,
        // 0.033 at 256, 0.019 at 1024: as 1 / sqrt(n)), around a mean of 1. The glTF BRDF's dielectric is not
        // energy-conserving at grazing angles (its diffuse lobe is weighed by 1 - F(v.h), not by what the
        // specular lobe leaves): its rims exceed 1 there, as they do in the CPU reference, so its figure is
        // printed, not bounded.
        CHECK(bruteMetal.worst <= 0.03f);
        CHECK(std::abs(bruteMetal.mean - 1.0) <= 0.005);
    }
}

TEST_CASE(
    "white furnace: a clear coat or a white sheen over a white metal returns at most the light it receives",
    "[renderer-gpu][ibl][stability]") {
    // Layered energy: what the layer reflects (the coat's split-sum albedo of F0 0.04, or the sheen's albedo
    // E(n.v)) plus what it lets through to a metal that returns all of it. Printed per roughness (layer and
    // base alike), bounded with the furnace's tolerance; a layer that took nothing from below, or reflected
    // nothing, would move the mean away from 1.
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (const bool sheen : {false, true}) {
            INFO(toString(backend) << (sheen ? ", white sheen" : ", clear coat"));
            const Furnace layered = furnace(backend, 1.0f, {}, test::environmentOnlySettings(),
                                            sheen ? Layers{.sheen = 1.0f} : Layers{.coat = 1.0f});
            std::printf("%s white furnace, %s over white metal: brightest pixel per roughness",
                        toString(backend), sheen ? "white sheen" : "clear coat");
            for (uint32_t i = 0; i < kSpheres; ++i)
                std::printf("  %.2f: %.4f", float(i) / float(kSpheres - 1), layered.brightest[i]);
            std::printf("; mean %.4f\n", layered.mean);
            for (const float b : layered.brightest) CHECK(b <= 1.02f);
            CHECK(layered.mean >= 0.98);
        }
}

TEST_CASE("white furnace: a white transmissive dielectric reflects and lets through the light it receives",
          "[renderer-gpu][ibl][stability][materials]") {
    // Fully transmissive white spheres in front of the uniform environment itself (the transmission image is
    // 1 everywhere): what the dielectric's specular lobe reflects (its split-sum albedo) and what it lets
    // through (1 - F(n.v) of the image) together, printed per roughness.
    RenderSettings settings = test::environmentOnlySettings();
    settings.background = Background::Environment;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        const Furnace glass = furnace(backend, 0.0f, {}, settings, Layers{.transmission = 1.0f});
        std::printf("%s white furnace, transmissive white dielectric: brightest pixel per roughness",
                    toString(backend));
        for (uint32_t i = 0; i < kSpheres; ++i)
            std::printf("  %.2f: %.4f", float(i) / float(kSpheres - 1), glass.brightest[i]);
        std::printf("; worst |L - 1| %.4f, mean %.4f\n", glass.worst, glass.mean);
        for (const float b : glass.brightest) CHECK(b <= 1.02f);
        CHECK(glass.mean >= 0.98);
    }
}

TEST_CASE("environments with a 1e5 sun, no light at all or a single texel light the default scene finitely",
          "[renderer-gpu][ibl][stability]") {
    Panorama sun = uniformPanorama(glm::vec3(0.5f));
    sun.name = "sun";
    sun.width = 64, sun.height = 32;
    sun.texels.assign(64 * 32, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    sun.texels[5 * 64 + 20] = glm::vec4(1e5f, 1e5f, 1e5f, 1.0f);
    Panorama black = uniformPanorama(glm::vec3(0.0f));
    Panorama single;
    single.name = "single texel";
    single.width = single.height = 1;
    single.texels = {glm::vec4(0.7f, 0.6f, 0.5f, 1.0f)};
    const Scene scene = makeDefaultScene();
    const View view = frameBounds(scene.worldBounds(), 1.0f);
    RenderSettings settings;
    settings.msaa = 1;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (const Panorama* p : {&sun, &black, &single})
            for (Background background : {Background::Environment, Background::Blurred}) {
                INFO(toString(backend) << ", " << p->name << ", background " << int(background));
                settings.background = background;
                const test::RenderedScene r = test::renderScene(backend, scene, view, settings, 48, 48, p);
                CHECK(test::nonFiniteCount(r.hdr) == 0);
                CHECK(r.stats.validationErrors + r.stats.validationWarnings == 0);
            }
}
