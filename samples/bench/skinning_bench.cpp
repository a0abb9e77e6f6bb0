// The skinning section of facet-bench: a crowd of skinned characters (the shared RiggedSimple with --assets,
// else a built-in bending tube of the same build), each playing its animation at its own phase. Per frame:
// the CPU's animation evaluation and transform update, SceneRenderer::render's recording, and the GPU frame,
// beside the same crowd paused (nothing to deform) and unskinned (no skins at all), measured in one run.
#include "bench_options.hpp"
#include "facet/renderer/animator.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "sample_support.hpp"
#include "timing.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace facet::bench {
namespace {

using namespace facet::renderer;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A tube of `rings` rings along +Y skinned to two joints (the lower half to the first, the upper to the
// second, blended in between), the second bending back and forth over two seconds.
Scene bendingTube() {
    constexpr uint32_t kRings = 24, kSegments = 16;
    constexpr float kHeight = 4.0f, kRadius = 0.5f;
    Primitive p;
    for (uint32_t r = 0; r <= kRings; ++r)
        for (uint32_t s = 0; s <= kSegments; ++s) {
            const float a = 6.2831853f * float(s) / kSegments, y = kHeight * float(r) / kRings;
            p.positions.emplace_back(kRadius * std::cos(a), y, kRadius * std::sin(a));
            p.normals.emplace_back(std::cos(a), 0.0f, std::sin(a));
            const float upper = glm::clamp((y - 1.5f) / 1.0f, 0.0f, 1.0f);
            p.joints0.emplace_back(0, 1, 0, 0);
            p.weights0.emplace_back(1.0f - upper, upper, 0.0f, 0.0f);
            p.bounds.add(p.positions.back());
        }
    for (uint32_t r = 0; r < kRings; ++r)
        for (uint32_t s = 0; s < kSegments; ++s) {
            const uint32_t i = r * (kSegments + 1) + s, up = i + kSegments + 1;
            p.indices.insert(p.indices.end(), {i, up, i + 1, i + 1, up, up + 1});
        }
    Scene scene;
    scene.meshes.push_back({"tube", {p}});
    scene.nodes.resize(3);
    scene.nodes[0].mesh = 0;
    scene.nodes[0].skin = 0;
    scene.nodes[1].children = {2};
    scene.nodes[2].parent = 1;
    scene.nodes[2].translation = {0, 2, 0};
    scene.skins.push_back({"tube", {1, 2}, {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), {0, -2, 0})}});
    scene.roots = {0, 1};
    Animation bend;
    AnimationSampler sampler;
    sampler.times = {0.0f, 1.0f, 2.0f};
    sampler.components = 4;
    for (const float angle : {-0.8f, 0.8f, -0.8f}) {
        const glm::quat q = glm::angleAxis(angle, glm::vec3(0, 0, 1));
        sampler.values.insert(sampler.values.end(), {q.x, q.y, q.z, q.w});
    }
    bend.samplers.push_back(sampler);
    bend.channels.push_back({0, 2, AnimatedProperty::Rotation});
    bend.duration = 2.0f;
    scene.animations.push_back(bend);
    scene.touch();
    return scene;
}

// `copies` of `model` on a square grid, each a skeleton (nodes, skins and animations) of its own over the
// model's meshes and materials; the model's lights and cameras are left out.
Scene crowd(const Scene& model, uint32_t copies) {
    Scene s;
    s.meshes = model.meshes;
    s.materials = model.materials;
    s.images = model.images;
    s.textures = model.textures;
    const Bounds bounds = model.worldBounds();
    const float spacing = 1.2f * std::max({bounds.extent().x, bounds.extent().z, 0.1f});
    const auto side = uint32_t(std::ceil(std::sqrt(double(copies))));
    for (uint32_t c = 0; c < copies; ++c) {
        const int offset = int(s.nodes.size()) + 1;
        Node root;
        root.name = "character " + std::to_string(c);
        root.translation = {spacing * float(c % side), 0.0f, spacing * float(c / side)};
        for (const int r : model.roots) root.children.push_back(r + offset);
        s.roots.push_back(int(s.nodes.size()));
        s.nodes.push_back(root);
        for (Node n : model.nodes) {
            n.parent = n.parent >= 0 ? n.parent + offset : offset - 1;
            for (int& child : n.children) child += offset;
            if (n.skin >= 0) n.skin += int(s.skins.size());
            n.camera = n.light = -1;
            s.nodes.push_back(n);
        }
        for (Skin skin : model.skins) {
            for (int& j : skin.joints) j += offset;
            s.skins.push_back(skin);
        }
        for (Animation a : model.animations) {
            for (AnimationChannel& channel : a.channels) channel.node += offset;
            s.animations.push_back(a);
        }
    }
    s.touch();
    return s;
}

struct CrowdTimes {
    FrameTimes animate, update, record, cpu, gpu;
    FrameStats stats;
};

enum class Motion { Animated, Paused, Unskinned };
const char* motionName(Motion m) {
    return m == Motion::Animated ? "animated" : m == Motion::Paused ? "paused" : "unskinned";
}

CrowdTimes measureCrowd(Backend backend, Scene scene, Motion motion, uint32_t warmup, uint32_t frames) {
    DeviceDesc desc;
    desc.backend = backend;
    desc.validation = false;
    Device device = Device::create(desc);
    if (motion == Motion::Unskinned) {
        for (Node& n : scene.nodes) n.skin = -1;
        scene.touch();
    }
    RenderSettings settings;
    settings.msaa = 1;
    // A paused crowd keeps its shadow maps from frame to frame and an animated one redraws them: without
    // shadows, what differs between the cases is the deformation.
    settings.shadows = false;
    Texture output = device.createTexture({.format = Format::RGBA8_SRGB,
                                           .width = 640,
                                           .height = 360,
                                           .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                           .name = "crowd output"});
    SceneRenderer renderer(device);
    renderer.setScene(scene);
    const View view = frameBounds(scene.worldBounds(), 640.0f / 360.0f);
    Animator animator(scene);
    CommandList commands = device.createCommandList("crowd frame");
    GpuTimer timer = device.createGpuTimer("crowd frame");
    std::vector<double> animate, update, record, cpu, gpu;
    CrowdTimes result;
    for (uint32_t f = 0; f < warmup + frames; ++f) {
        const auto start = Clock::now();
        if (motion == Motion::Animated) {
            const float seconds = float(f) / 60.0f;
            for (size_t a = 0; a < animator.animationCount(); ++a) {
                const float duration = std::max(scene.animations[a].duration, 1e-3f);
                animator.apply(scene, a, std::fmod(seconds + 0.37f * float(a), duration));
            }
        }
        const double animateMs = msSince(start);
        const auto updateStart = Clock::now();
        (void)scene.worldBounds(); // the world transforms and skinned bounds, which render would compute
        const double updateMs = msSince(updateStart);
        if (f) commands.reset();
        commands.beginTimer(timer);
        const auto recordStart = Clock::now();
        result.stats = renderer.render(commands, output, view, settings);
        const double recordMs = msSince(recordStart);
        commands.endTimer(timer);
        device.submit(commands);
        device.waitIdle();
        if (f < warmup) continue;
        animate.push_back(animateMs);
        update.push_back(updateMs);
        record.push_back(recordMs);
        cpu.push_back(msSince(start));
        gpu.push_back(timer.elapsedMilliseconds());
    }
    result.animate = summarize(animate);
    result.update = summarize(update);
    result.record = summarize(record);
    result.cpu = summarize(cpu);
    result.gpu = summarize(gpu);
    return result;
}

} // namespace

void runSkinning(const Options& o) {
    const std::filesystem::path shared = o.assets / "gltf" / "RiggedSimple" / "glTF" / "RiggedSimple.gltf";
    const bool useShared = !o.assets.empty() && std::filesystem::exists(shared);
    const Scene model = useShared ? loadGltf(shared).scene : bendingTube();
    const char* modelName = useShared ? "RiggedSimple" : "bending-tube";
    uint32_t modelVertices = 0;
    for (const Node& n : model.nodes)
        if (n.mesh >= 0)
            for (const Primitive& p : model.meshes[size_t(n.mesh)].primitives)
                modelVertices += uint32_t(p.positions.size());
    const std::vector<uint32_t> counts = !o.objects.empty() ? o.objects
                                         : o.quick          ? std::vector<uint32_t>{10}
                                                            : std::vector<uint32_t>{1, 100};
    const uint32_t warmup = o.quick ? 2 : 10, frames = o.quick ? 5 : 60;
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "skinning.csv");
    csv << "model,backend,characters,vertices,case,animate_ms,update_ms,record_ms,cpu_ms,gpu_ms,deformed,"
           "draws,shadow_draws\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const uint32_t characters : counts) {
        const Scene scene = crowd(model, characters);
        for (Backend backend : o.backends) {
            // Each case twice, the second time in reverse order, so that drift over the runs falls on every
            // case alike.
            constexpr Motion kCases[] = {Motion::Animated, Motion::Paused, Motion::Unskinned};
            CrowdTimes first[3], second[3];
            for (int c = 0; c < 3; ++c) first[c] = measureCrowd(backend, scene, kCases[c], warmup, frames);
            for (int c = 3; c-- > 0;) second[c] = measureCrowd(backend, scene, kCases[c], warmup, frames);
            for (int c = 0; c < 3; ++c) {
                auto mean = [&](FrameTimes CrowdTimes::*t) {
                    return (first[c].*t).median / 2 + (second[c].*t).median / 2;
                };
                const FrameStats& s = second[c].stats;
                const double animate = mean(&CrowdTimes::animate), update = mean(&CrowdTimes::update),
                             record = mean(&CrowdTimes::record), cpu = mean(&CrowdTimes::cpu),
                             gpu = mean(&CrowdTimes::gpu);
                char line[256];
                std::snprintf(line, sizeof line, "%s,%s,%u,%u,%s,%.4f,%.4f,%.4f,%.3f,%.3f,%u,%u,%u\n",
                              modelName, toString(backend), characters, characters * modelVertices,
                              motionName(kCases[c]), animate, update, record, cpu, gpu, s.deformed, s.draws,
                              s.shadowDraws);
                csv << line;
                std::printf("facet-bench: skinning %s x%-4u %-6s %-9s  animate %7.3f ms  update %7.3f ms  "
                            "record %7.3f ms  cpu %7.2f ms  gpu %7.2f ms  %4u deformed  %4u draws\n",
                            modelName, characters, toString(backend), motionName(kCases[c]), animate, update,
                            record, cpu, gpu, s.deformed, s.draws);
                rows.push_back({{"model", modelName},
                                {"backend", toString(backend)},
                                {"characters", characters},
                                {"vertices", characters * modelVertices},
                                {"case", motionName(kCases[c])},
                                {"warmup_frames", warmup},
                                {"frames", frames},
                                {"animate_ms", animate},
                                {"update_ms", update},
                                {"record_ms", record},
                                {"cpu_ms", cpu},
                                {"gpu_ms", gpu},
                                {"deformed", s.deformed},
                                {"draws", s.draws},
                                {"shadow_draws", s.shadowDraws}});
            }
        }
    }
    std::ofstream(o.out / "skinning.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/skinning.csv and skinning.json\n", o.out.c_str());
}

} // namespace facet::bench
