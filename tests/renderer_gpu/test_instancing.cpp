// Automatic instancing: the visible instances of one primitive and material drawn by one draw give the pixels
// of one draw per instance, on both backends, and the frame's counters say exactly what was drawn.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

constexpr uint32_t kColumns = 8, kRows = 5, kOffscreen = 6;

// Two meshes and three materials over kColumns x kRows nodes, kOffscreen more far outside the view: a sphere
// (opaque), a two-primitive mesh (masked and blended halves), turned and scaled per node, so that batches
// differ by primitive as well as by material.
Scene crowd() {
    Scene s;
    Material opaque, masked, blended;
    opaque.baseColorFactor = {0.8f, 0.3f, 0.2f, 1.0f};
    opaque.roughnessFactor = 0.4f;
    masked.baseColorFactor = {0.2f, 0.7f, 0.3f, 0.9f};
    masked.alphaMode = AlphaMode::Mask;
    blended.baseColorFactor = {0.2f, 0.3f, 0.9f, 0.5f};
    blended.alphaMode = AlphaMode::Blend;
    s.materials = {opaque, masked, blended};
    Primitive sphere = makeSphere(0.35f, 12, 6);
    sphere.material = 0;
    s.meshes.push_back({"sphere", {sphere}});
    Primitive lower = makeSphere(0.3f, 10, 5), upper = makeSphere(0.2f, 10, 5);
    for (glm::vec3& p : upper.positions) p.y += 0.25f;
    upper.bounds.min.y += 0.25f, upper.bounds.max.y += 0.25f;
    lower.material = 1, upper.material = 2;
    s.meshes.push_back({"pair", {lower, upper}});
    for (uint32_t i = 0; i < kColumns * kRows + kOffscreen; ++i) {
        Node n;
        n.mesh = int(i % 3 == 0);
        const bool offscreen = i >= kColumns * kRows;
        n.translation = offscreen ? glm::vec3(1000.0f + float(i), 0, 0)
                                  : glm::vec3(float(i % kColumns) - 3.5f, float(i / kColumns) - 2.0f,
                                              -0.3f * float(i % 4));
        n.rotation = glm::angleAxis(0.4f * float(i), glm::normalize(glm::vec3(1, 2, 3)));
        n.scale = glm::vec3(0.8f + 0.05f * float(i % 5));
        s.nodes.push_back(n);
        s.roots.push_back(int(i));
    }
    s.touch();
    return s;
}

View crowdView() {
    View v;
    v.position = {0, 0, 8};
    v.view = glm::lookAt(v.position, glm::vec3(0), glm::vec3(0, 1, 0));
    v.projection = glm::perspectiveRH_ZO(0.9f, 1.5f, 0.5f, 20.0f);
    return v;
}

// A validated device of the backend, a renderer holding `scene`, and a 96x64 sRGB output.
struct Harness {
    Device device;
    SceneRenderer renderer;
    Texture output;
    Harness(Backend backend, const Scene& scene)
        : device(Device::create([&] {
              DeviceDesc d = test::testDeviceDesc();
              d.backend = backend;
              return d;
          }())),
          renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders"),
          output(device.createTexture({.format = Format::RGBA8_SRGB,
                                       .width = 96,
                                       .height = 64,
                                       .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                       .name = "output"})) {
        renderer.setScene(scene);
    }
};

} // namespace

TEST_CASE("instanced draws give the pixels of one draw per instance, and the counters are exact",
          "[renderer-gpu][instancing]") {
    const Scene scene = crowd();
    const uint32_t pairs = (kColumns * kRows + kOffscreen + 2) / 3,
                   spheres = kColumns * kRows + kOffscreen - pairs;
    uint32_t visiblePairs = 0;
    for (uint32_t i = 0; i < kColumns * kRows; ++i) visiblePairs += i % 3 == 0;
    const uint32_t primitives = spheres + 2 * pairs;
    const uint32_t culled = primitives - (kColumns * kRows - visiblePairs) - 2 * visiblePairs;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Harness h(backend, scene);
        auto& [device, renderer, output] = h;
        RenderSettings settings;
        settings.msaa = 4;
        auto frame = [&](bool instancing) {
            settings.instancing = instancing;
            CommandList commands = device.createCommandList("frame");
            const FrameStats stats = renderer.render(commands, output, crowdView(), settings);
            device.submit(commands);
            return std::make_pair(stats, output.read());
        };
        const auto [plain, plainImage] = frame(false);
        const auto [instanced, instancedImage] = frame(true);
        const double db = test::psnr(plainImage, instancedImage);
        std::printf("%s: %u instances in %u draws instanced, %u plain; PSNR %.1f dB\n", toString(backend),
                    instanced.instances, instanced.draws, plain.draws, db);
        CHECK(db >= 50.0);
        for (const FrameStats& s : {plain, instanced}) {
            CHECK(s.submitted == primitives);
            CHECK(s.culled == culled);
            CHECK(s.instances == primitives - culled);
        }
        CHECK(plain.draws == plain.instances);
        // One draw per (primitive, material) in view: the sphere, and the pair's masked and blended halves
        // (the blended ones are ordered back to front, and no other blended draw comes between them).
        CHECK(instanced.draws == 3);
        // The same frame again writes nothing: the visible set is unchanged.
        CHECK(frame(true).first.bytesUploaded == 0);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}

TEST_CASE("GPU culling draws the CPU's visible set and the same pixels", "[renderer-gpu][instancing]") {
    const Scene scene = crowd();
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Harness h(backend, scene);
        auto& [device, renderer, output] = h;
        REQUIRE(device.capabilities().indirectFirstInstance);
        // Turned so that the view's edges cut through the crowd: some records straddle them.
        View view = crowdView();
        view.view = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0)) * view.view;
        RenderSettings settings;
        auto frame = [&](bool gpuCulling) {
            settings.gpuCulling = gpuCulling;
            CommandList commands = device.createCommandList("frame");
            const FrameStats stats = renderer.render(commands, output, view, settings);
            device.submit(commands);
            return std::make_tuple(stats, output.read(), renderer.visiblePrimitives());
        };
        const auto [cpu, cpuImage, cpuVisible] = frame(false);
        const auto [gpu, gpuImage, gpuVisible] = frame(true);
        const double db = test::psnr(cpuImage, gpuImage);
        std::printf(
            "%s: %zu primitives visible of %u, %u culled on the CPU, %u handed to the GPU; PSNR %.1f dB\n",
            toString(backend), cpuVisible.size(), cpu.submitted, cpu.culled, gpu.gpuCulled, db);
        CHECK(cpu.culled > 8); // more than the far-off records: the edge cuts the crowd
        CHECK(cpuVisible.size() == cpu.instances);
        CHECK(gpuVisible == cpuVisible);
        CHECK(db >= 50.0);
        // Opaque and masked records go to the GPU; the blended halves of the pairs stay on the CPU.
        CHECK(gpu.gpuCulled + gpu.instances + gpu.culled == gpu.submitted);
        CHECK(gpu.gpuCulled == gpu.submitted - (kColumns * kRows + kOffscreen + 2) / 3);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}

TEST_CASE("a pose change redraws as a fresh renderer draws the new pose, CPU- and GPU-culled",
          "[renderer-gpu][instancing]") {
    // The draw list keeps its batches when only transforms change and writes the transforms and bounds
    // again: the frame after moving nodes in and out of the view must be the frame a renderer that never saw
    // the old pose makes.
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (const bool gpuCulling : {false, true}) {
            INFO(toString(backend) << (gpuCulling ? ", GPU-culled" : ", CPU-culled"));
            Scene posed = crowd();
            Harness moved(backend, posed);
            RenderSettings settings;
            settings.gpuCulling = gpuCulling;
            auto frame = [&](Harness& h) {
                CommandList commands = h.device.createCommandList("frame");
                const FrameStats stats = h.renderer.render(commands, h.output, crowdView(), settings);
                h.device.submit(commands);
                return std::make_tuple(stats, h.output.read(), h.renderer.visiblePrimitives());
            };
            frame(moved);
            // Swap an offscreen node into the view and a visible one out; turn and shift the rest.
            std::swap(posed.nodes[2].translation, posed.nodes[kColumns * kRows + 1].translation);
            for (size_t i = 0; i < kColumns * kRows; i += 3)
                posed.nodes[i].rotation *= glm::angleAxis(0.5f, glm::vec3(0, 0, 1));
            posed.nodes[5].translation.x += 0.4f;
            posed.touch();
            const auto [movedStats, movedImage, movedVisible] = frame(moved);
            Harness fresh(backend, posed);
            const auto [freshStats, freshImage, freshVisible] = frame(fresh);
            CHECK(movedVisible == freshVisible);
            CHECK(movedStats.culled == freshStats.culled);
            CHECK(movedStats.draws == freshStats.draws);
            CHECK(test::psnr(movedImage, freshImage) >= 60.0);
            CHECK(moved.device.stats().validationErrors + moved.device.stats().validationWarnings == 0);
        }
}
