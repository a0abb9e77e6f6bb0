// The shaders' numerics on both backends: the BRDF against the CPU reference, and a scene built to break
// them.
#include "facet/facet.hpp"
#include "facet/renderer/reference_brdf.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;

namespace {

DeviceDesc deviceFor(Backend backend) {
    DeviceDesc desc = test::testDeviceDesc();
    desc.backend = backend;
    desc.shaderCompiler.includeDirs.push_back(std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
    return desc;
}

struct GridError {
    double worst = 0, worstValue = 0;
    uint32_t compared = 0;
};

// Renders tests/stability/shaders/brdf_grid.glsl with the given variant and compares every value whose
// roughness is at least minRoughness with renderer::reference::brdfTimesCosine in double precision.
GridError brdfGridError(Device& device, const std::vector<ShaderDefine>& defines, double minRoughness) {
    constexpr uint32_t kWidth = 16 * 8, kHeight = 16 * 4 * 2;
    TextureData grid;
    {
        Shader shader = device.loadShader(
            std::string(FACET_SOURCE_DIR) + "/tests/stability/shaders/brdf_grid.glsl", defines);
        GraphicsPipelineDesc desc;
        desc.shader = &shader;
        desc.colorFormats = {Format::RGBA32_FLOAT};
        desc.name = "brdf grid";
        GraphicsPipeline pipeline = device.createGraphicsPipeline(desc);
        Texture target =
            device.createTexture({.format = Format::RGBA32_FLOAT,
                                  .width = kWidth,
                                  .height = kHeight,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "grid"});
        CommandList commands = device.createCommandList();
        RenderPassDesc pass;
        pass.colors.push_back({.texture = &target});
        commands.beginRenderPass(pass);
        commands.bindPipeline(pipeline);
        commands.draw(3);
        commands.endRenderPass();
        device.submit(commands);
        grid = target.read();
    }
    const ImageRGBA32F gpu = toRGBA32F(grid);
    GridError e;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const double NdotV = ((x / 8) + 0.5) / 16.0, roughness = double(x % 8) / 7.0;
            if (roughness < minRoughness) continue;
            const uint32_t row = y / 2;
            const double NdotL = ((row / 4) + 0.5) / 16.0, azimuth = double(row % 4) * 0.785398,
                         metallic = double(y % 2);
            const double s = std::sqrt(1 - NdotL * NdotL);
            const glm::dvec3 exact = renderer::reference::brdfTimesCosine(
                glm::dvec3(0, 0, 1), glm::dvec3(std::sqrt(1 - NdotV * NdotV), 0, NdotV),
                glm::dvec3(s * std::cos(azimuth), s * std::sin(azimuth), NdotL), glm::dvec3(0.9, 0.5, 0.1),
                metallic, roughness);
            for (int c = 0; c < 3; ++c) {
                // Relative error where the value is meaningful; below 1e-4 radiance per unit irradiance, the
                // absolute error is what counts, scaled the same way.
                const double error = std::abs(double(gpu.at(x, y)[c]) - exact[c]) / std::max(exact[c], 1e-4);
                if (error > e.worst) e.worst = error, e.worstValue = exact[c];
                ++e.compared;
            }
        }
    return e;
}

} // namespace

TEST_CASE("the shaders' BRDF matches the double-precision reference within 1e-3 on both backends",
          "[stability][gpu]") {
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Device device = Device::create(deviceFor(backend));
        const GridError e = brdfGridError(device, {}, 0.0);
        std::printf(
            "%s: BRDF over %u grid values, largest relative error against fp64 %.3g (at a value of %.3g)\n",
            toString(backend), e.compared, e.worst, e.worstValue);
        CHECK(e.worst <= 1e-3);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}

// fp16 carries 11 significant bits (relative steps of 4.9e-4): a few steps of error is the expected cost. The
// half variant floors perceptual roughness at 0.089 instead of 0.045, so roughness 0 is left out here.
TEST_CASE("the HALF_PRECISION BRDF stays within 1% of the reference where the device has fp16",
          "[stability][gpu]") {
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Device device = Device::create(deviceFor(backend));
        if (!device.capabilities().shaderFloat16) {
            std::printf("%s: no fp16 shader arithmetic on %s, nothing to measure\n", toString(backend),
                        device.capabilities().deviceName.c_str());
            continue;
        }
        const GridError e = brdfGridError(device, {{"HALF_PRECISION"}}, 0.089);
        std::printf("%s: fp16 BRDF over %u grid values, largest relative error against fp64 %.3g (at a value "
                    "of %.3g)\n",
                    toString(backend), e.compared, e.worst, e.worstValue);
        CHECK(e.worst <= 1e-2);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}

namespace {

using namespace facet::renderer;

// A primitive from positions, with the given normals (may be zero) and constant UVs.
Primitive triangles(std::vector<glm::vec3> positions, glm::vec3 normal, int material) {
    Primitive p;
    p.positions = std::move(positions);
    p.normals.assign(p.positions.size(), normal);
    p.uv0.assign(p.positions.size(), glm::vec2(0.5f)); // constant: zero UV derivatives under the normal map
    for (uint32_t i = 0; i < p.positions.size(); ++i) p.indices.push_back(i);
    p.material = material;
    for (const glm::vec3& v : p.positions) p.bounds.add(v);
    return p;
}

// Everything that has broken shading code before, in one scene, around `origin`.
Scene stressScene(glm::vec3 origin) {
    Scene s;
    Material mirror; // roughness 0 metal
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    Material glossy; // roughness 0 dielectric, normal-mapped without tangents
    glossy.metallicFactor = 0.0f;
    glossy.roughnessFactor = 0.0f;
    glossy.normal.texture = 0;
    glossy.doubleSided = true;
    s.materials = {mirror, glossy};
    Image bumps{"bumps", 2, 2, {255, 128, 128, 255, 128, 255, 128, 255, 0, 128, 128, 255, 128, 0, 128, 255}};
    s.images.push_back(bumps);
    s.textures.push_back({0, {}});
    const glm::vec3 o = origin;
    Mesh mesh;
    mesh.name = "stress";
    // A large floor seen at a grazing angle.
    mesh.primitives.push_back(
        triangles({o + glm::vec3(-50, 0, -50), o + glm::vec3(-50, 0, 50), o + glm::vec3(50, 0, 50),
                   o + glm::vec3(-50, 0, -50), o + glm::vec3(50, 0, 50), o + glm::vec3(50, 0, -50)},
                  {0, 1, 0}, 0));
    // A wall with zero-length normals, a zero-area triangle and slivers.
    mesh.primitives.push_back(triangles(
        {o + glm::vec3(-1, 0, -2), o + glm::vec3(1, 0, -2), o + glm::vec3(1, 2, -2)}, glm::vec3(0), 1));
    mesh.primitives.push_back(
        triangles({o + glm::vec3(0, 1, -1), o + glm::vec3(0, 1, -1), o + glm::vec3(0, 1, -1)}, {0, 0, 1}, 1));
    mesh.primitives.push_back(triangles(
        {o + glm::vec3(-2, 0.5f, -1), o + glm::vec3(2, 0.5f, -1), o + glm::vec3(2, 0.5f + 1e-6f, -1)},
        {0, 0, 1}, 1));
    mesh.primitives.push_back(triangles(
        {o + glm::vec3(-2, 1.5f, -1), o + glm::vec3(2, 1.5f, -1), o + glm::vec3(-2, 1.5f, -1.0f + 1e-7f)},
        {0, 1, 0}, 0));
    s.meshes.push_back(mesh);
    Node geometry;
    geometry.mesh = 0;
    s.nodes.push_back(geometry);
    // Extreme lights: a 1e30 lux sun, a point light of 1e30 cd standing on the floor, and a dim spot at the
    // wall.
    Light sun;
    sun.intensity = 1e30f;
    Light point;
    point.type = Light::Type::Point;
    point.intensity = 1e30f;
    Light spot;
    spot.type = Light::Type::Spot;
    spot.intensity = 1e-30f;
    spot.range = 5.0f;
    s.lights = {sun, point, spot};
    for (int i = 0; i < 3; ++i) {
        Node n;
        n.light = i;
        n.translation = i == 1 ? o : o + glm::vec3(0, 1, 0);
        n.rotation = glm::quat(glm::vec3(-0.3f, 0.2f, 0.0f));
        s.nodes.push_back(n);
    }
    s.roots = {0, 1, 2, 3};
    s.touch();
    return s;
}

} // namespace

TEST_CASE("a scene built to break the shading renders no NaN or infinity on either backend",
          "[stability][gpu]") {
    // RGBA32F as the numerics demand; RGBA16F too, the renderer's default, where 1e30 lights overflow a half
    // float unless the shader keeps radiance finite.
    for (const Format hdrFormat : {Format::RGBA32_FLOAT, Format::RGBA16_FLOAT})
        for (const glm::vec3 origin : {glm::vec3(0), glm::vec3(1e6f, 0, 1e6f)}) {
            const Scene scene = stressScene(origin);
            for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
                INFO(toString(backend) << ", " << toString(hdrFormat) << ", geometry around (" << origin.x
                                       << ", 0, " << origin.z << ")");
                // The camera beside the geometry, just above the floor (grazing), with a near/far ratio of
                // 1e6.
                View view;
                view.position = origin + glm::vec3(0, 0.05f, 3);
                view.view = glm::lookAt(view.position, origin + glm::vec3(0, 0.05f, -10), glm::vec3(0, 1, 0));
                view.projection = glm::perspectiveRH_ZO(1.2f, 1.5f, 1e-3f, 1e3f);
                RenderSettings settings;
                settings.hdrFormat = hdrFormat;
                const test::RenderedScene rendered =
                    test::renderScene(backend, scene, view, settings, 96, 64);
                const size_t bad = test::nonFiniteCount(rendered.hdr);
                float largest = 0;
                for (const auto& p : toRGBA32F(rendered.hdr).pixels)
                    for (float c : p)
                        if (std::isfinite(c)) largest = std::max(largest, c);
                std::printf("%s, %s, stress scene at %g: %zu of %u HDR pixels non-finite, largest value %g\n",
                            toString(backend), std::string(toString(hdrFormat)).c_str(), double(origin.x),
                            bad, 96u * 64u, double(largest));
                CHECK(bad == 0);
                CHECK(rendered.stats.validationErrors + rendered.stats.validationWarnings == 0);
            }
        }
}

TEST_CASE("the HALF_PRECISION variant keeps the stress scene finite, and is refused where fp16 is missing",
          "[stability][gpu]") {
    const Scene scene = stressScene(glm::vec3(0));
    View view;
    view.position = glm::vec3(0, 0.05f, 3);
    view.view = glm::lookAt(view.position, glm::vec3(0, 0.05f, -10), glm::vec3(0, 1, 0));
    view.projection = glm::perspectiveRH_ZO(1.2f, 1.5f, 1e-3f, 1e3f);
    RenderSettings settings;
    settings.hdrFormat = Format::RGBA32_FLOAT;
    settings.shading = {{"HALF_PRECISION"}};
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        const bool fp16 = Device::create(deviceFor(backend)).capabilities().shaderFloat16;
        if (!fp16) {
            REQUIRE_THROWS_WITH(test::renderScene(backend, scene, view, settings, 96, 64),
                                Catch::Contains("HALF_PRECISION") && Catch::Contains("shaderFloat16"));
            continue;
        }
        const test::RenderedScene rendered = test::renderScene(backend, scene, view, settings, 96, 64);
        const size_t bad = test::nonFiniteCount(rendered.hdr);
        std::printf("%s, fp16 shading, stress scene: %zu of %u HDR pixels non-finite\n", toString(backend),
                    bad, 96u * 64u);
        CHECK(bad == 0);
        CHECK(rendered.stats.validationErrors + rendered.stats.validationWarnings == 0);
    }
}

TEST_CASE("shadow maps of parallel, enclosed and axis-aligned lights render finitely on both backends",
          "[stability][gpu]") {
    using namespace facet::renderer;
    struct Case {
        const char* name;
        Light::Type type;
        glm::vec3 position, direction;
    };
    // A sun grazing the floor exactly, one straight down (its light view's up vector must change), a point
    // light inside the resting sphere, one on the floor itself and a spot light inside the floating sphere.
    const Case cases[] = {
        {"parallel sun", Light::Type::Directional, glm::vec3(0), glm::vec3(1, 0, 0)},
        {"vertical sun", Light::Type::Directional, glm::vec3(0), glm::vec3(0, -1, 0)},
        {"point inside a sphere", Light::Type::Point, glm::vec3(0, 0.5f, 0), glm::vec3(0, -1, 0)},
        {"point on the floor", Light::Type::Point, glm::vec3(1, 0, 1), glm::vec3(0, -1, 0)},
        {"spot inside a sphere", Light::Type::Spot, glm::vec3(1.2f, 1.1f, -0.8f), glm::vec3(0, -1, 0)}};
    View view;
    view.position = {0.5f, 2.0f, 3.5f};
    view.view = glm::lookAt(view.position, glm::vec3(0, 0.3f, 0), glm::vec3(0, 1, 0));
    view.projection = glm::perspectiveRH_ZO(0.9f, 1.5f, 0.1f, 20.0f);
    for (const Case& c : cases) {
        Scene scene = test::floorAndSpheres();
        Light light;
        light.type = c.type;
        light.intensity = c.type == Light::Type::Directional ? 3.0f : 30.0f;
        test::addLight(scene, light, c.position, c.direction);
        RenderSettings settings;
        settings.hdrFormat = Format::RGBA32_FLOAT;
        for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
            INFO(c.name << ", " << toString(backend));
            const test::RenderedScene rendered = test::renderScene(backend, scene, view, settings, 96, 64);
            CHECK(test::nonFiniteCount(rendered.hdr) == 0);
            CHECK(rendered.stats.validationErrors + rendered.stats.validationWarnings == 0);
        }
    }
}
