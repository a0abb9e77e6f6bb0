// The renderer section of facet-bench: what SceneRenderer costs per object, beside what the bare RHI costs
// per draw on the drawstress workload, measured in the same run.
#include "bench_options.hpp"
#include "drawstress.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "sample_support.hpp"
#include "timing.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/gtc/packing.hpp>
#include <nlohmann/json.hpp>

namespace facet::bench {
namespace {

using namespace facet::renderer;

constexpr uint32_t kUniqueMeshes = 8; // each with a material of its own

// Drawstress's cube (24 vertices, 36 indices) with every vertex at its centre: its triangles are degenerate
// and rasterise nothing, while its bounds, and so culling, stay those of a real object.
Primitive degenerateCube() {
    Primitive p;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (uint32_t f = 0; f < 6; ++f) {
        for (int c = 0; c < 4; ++c) {
            p.positions.emplace_back(0.0f);
            p.normals.push_back(normals[f]);
        }
        p.indices.insert(p.indices.end(), {f * 4, f * 4 + 2, f * 4 + 1, f * 4, f * 4 + 3, f * 4 + 2});
    }
    p.bounds = {glm::vec3(-0.3f), glm::vec3(0.3f)};
    return p;
}

// `objects` small spheres on a cubic lattice of unit spacing, cycling through kUniqueMeshes meshes; without
// fragments, degenerate cubes, so that the vertex work per object is drawstress's and the comparison with the
// RHI's draws is one of CPU cost alone.
Scene lattice(uint32_t objects, bool noFragments) {
    Scene s;
    for (uint32_t m = 0; m < kUniqueMeshes; ++m) {
        Primitive sphere = noFragments ? degenerateCube() : makeSphere(0.3f, 8, 4);
        sphere.material = int(m);
        Material mat;
        mat.baseColorFactor = glm::vec4(0.3f + 0.08f * float(m), 0.5f, 0.7f, 1.0f);
        mat.roughnessFactor = 0.2f + 0.1f * float(m);
        s.materials.push_back(mat);
        s.meshes.push_back({"sphere " + std::to_string(m), {sphere}});
    }
    const auto side = uint32_t(std::ceil(std::cbrt(double(objects))));
    for (uint32_t i = 0; i < objects; ++i) {
        Node n;
        n.mesh = int(i % kUniqueMeshes);
        n.translation = {float(i % side), float(i / side % side), float(i / (side * side))};
        s.nodes.push_back(n);
        s.roots.push_back(int(i));
    }
    s.touch();
    return s;
}

struct RendererTimes {
    FrameTimes cpu, gpu;
    FrameTimes record;     // SceneRenderer::render alone: on Vulkan the renderer's and the RHI's CPU cost
    FrameStats stats;      // of the last frame
    TextureData lastFrame; // RGBA16F
};

float pixelValue(const TextureData& image, size_t pixel, int channel) {
    uint16_t half;
    std::memcpy(&half, image.bytes.data() + (pixel * 4 + size_t(channel)) * 2, 2);
    return glm::unpackHalf1x16(half);
}

// The fraction of pixels whose channels differ by more than 1% between two frames of the lattice.
double frameMismatch(const TextureData& a, const TextureData& b) {
    if (a.bytes.size() != b.bytes.size() || a.bytes.empty()) return 1.0;
    const size_t pixels = size_t(a.width) * a.height;
    size_t differing = 0;
    for (size_t p = 0; p < pixels; ++p)
        for (int c = 0; c < 4; ++c) {
            const float x = pixelValue(a, p, c), y = pixelValue(b, p, c);
            if (std::abs(x - y) > 0.01f * std::max(1.0f, std::abs(x))) {
                ++differing;
                break;
            }
        }
    return double(differing) / double(pixels);
}

// Frames of the lattice, each recorded, submitted and waited for, as drawstress's frames are. The output is
// the HDR format itself, single-sampled and not tone mapped: one pass, as drawstress has.
// What the renderer is asked to do per configuration.
struct Configuration {
    bool instancing, gpuCulling;
};
constexpr std::array<Configuration, 3> kConfigurations{{{false, false}, {true, false}, {true, true}}};

RendererTimes measureLattice(Backend backend, const Scene& scene, Configuration c, uint32_t warmup,
                             uint32_t frames) {
    DeviceDesc desc;
    desc.backend = backend;
    desc.validation = false;
    Device device = Device::create(desc);
    RenderSettings settings;
    settings.msaa = 1;
    settings.toneMapper = ToneMapper::None;
    settings.instancing = c.instancing;
    settings.gpuCulling = c.gpuCulling;
    settings.shadows = false; // the RHI's workload it is compared with draws no shadow maps
    Texture output = device.createTexture({.format = settings.hdrFormat,
                                           .width = DrawstressWorkload::kWidth,
                                           .height = DrawstressWorkload::kHeight,
                                           .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                           .name = "lattice output"});
    SceneRenderer renderer(device);
    renderer.setScene(scene);
    const View view = frameBounds(scene.worldBounds(),
                                  float(DrawstressWorkload::kWidth) / float(DrawstressWorkload::kHeight));
    CommandList commands = device.createCommandList("lattice frame");
    GpuTimer timer = device.createGpuTimer("lattice frame");
    std::vector<double> cpu, gpu, record;
    RendererTimes result;
    for (uint32_t f = 0; f < warmup + frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        if (f) commands.reset();
        commands.beginTimer(timer);
        const auto recordStart = std::chrono::steady_clock::now();
        result.stats = renderer.render(commands, output, view, settings);
        const double recordMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - recordStart).count();
        commands.endTimer(timer);
        device.submit(commands);
        device.waitIdle();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (f < warmup) continue;
        cpu.push_back(ms);
        record.push_back(recordMs);
        gpu.push_back(timer.elapsedMilliseconds());
    }
    result.cpu = summarize(cpu);
    result.gpu = summarize(gpu);
    result.record = summarize(record);
    result.lastFrame = output.read();
    return result;
}

} // namespace

void runRenderer(const Options& o) {
    const std::vector<uint32_t> counts = !o.objects.empty() ? o.objects
                                         : o.quick          ? std::vector<uint32_t>{1000}
                                                            : std::vector<uint32_t>{1000, 10000, 100000};
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "renderer.csv");
    csv << "case,backend,objects,unique_meshes,instanced,gpu_culling,cpu_ms_median,gpu_ms_median,draw_calls,"
           "renderer_us_per_object,rhi_us_per_draw,ratio\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const bool noFragments : {false, true}) {
        if (o.noFragmentsOnly && !noFragments) continue;
        for (const uint32_t objects : counts) {
            // Fewer frames where each takes long; the workload's own 30 + 300 would take minutes at 100,000.
            const uint32_t warmup = o.quick ? 2 : objects >= 100000 ? 3 : 10;
            const uint32_t frames = o.quick ? 5 : objects >= 100000 ? 10 : 50;
            const Scene scene = lattice(objects, noFragments);
            const DrawstressWorkload drawstress = makeDrawstress(objects, true);
            for (Backend backend : o.backends) {
                // The RHI's floor: drawstress without fragments, the same number of draws. The renderer in
                // each configuration, the RHI twice, the configurations in reverse, so that drift over the
                // runs falls on every side alike.
                auto rhi = [&] {
                    return runDrawstressFacet(backend, drawstress, warmup, frames,
                                              executableDir() / "shaders")
                        .times;
                };
                std::array<RendererTimes, kConfigurations.size()> first, second;
                for (size_t c = 0; c < kConfigurations.size(); ++c)
                    first[c] = measureLattice(backend, scene, kConfigurations[c], warmup, frames);
                const FrameTimes rhiFirst = rhi(), rhiSecond = rhi();
                for (size_t c = kConfigurations.size(); c-- > 0;)
                    second[c] = measureLattice(backend, scene, kConfigurations[c], warmup, frames);
                const double rhiMs = (rhiFirst.median + rhiSecond.median) / 2,
                             rhiUs = rhiMs * 1000.0 / objects;
                // A configuration that drew something else would make its time meaningless.
                for (size_t c = 1; c < kConfigurations.size(); ++c) {
                    const double mismatch = frameMismatch(second[0].lastFrame, second[c].lastFrame);
                    if (mismatch > 1e-3)
                        fail(ErrorCode::DeviceFailure,
                             std::string("renderer: the lattice drawn ") +
                                 (kConfigurations[c].gpuCulling ? "with GPU culling" : "instanced") +
                                 " differs from one draw per instance at " + std::to_string(mismatch * 100) +
                                 "% of the pixels on " + toString(backend));
                }
                for (size_t c = 0; c < kConfigurations.size(); ++c) {
                    const bool instancing = kConfigurations[c].instancing,
                               gpuCulling = kConfigurations[c].gpuCulling;
                    const RendererTimes &a = first[c], &b = second[c];
                    const double cpuMs = (a.cpu.median + b.cpu.median) / 2,
                                 gpuMs = (a.gpu.median + b.gpu.median) / 2;
                    const double rendererUs = cpuMs * 1000.0 / objects;
                    const char* name = noFragments ? "lattice-nofrag" : "lattice";
                    const FrameStats& s = b.stats;
                    char line[256];
                    std::snprintf(line, sizeof line, "%s,%s,%u,%u,%d,%d,%.3f,%.3f,%u,%.3f,%.3f,%.3f\n", name,
                                  toString(backend), objects, kUniqueMeshes, int(instancing), int(gpuCulling),
                                  cpuMs, gpuMs, s.draws, rendererUs, rhiUs, rendererUs / rhiUs);
                    csv << line;
                    std::printf(
                        "facet-bench: renderer %-14s %-6s %6u objects %s  cpu %8.2f ms  gpu %8.2f ms  "
                        "record %7.2f ms  %6u draws  %.2f us/object  rhi %.2f us/draw  ratio %.2f\n",
                        name, toString(backend), objects,
                        gpuCulling   ? "gpu-culled"
                        : instancing ? "instanced "
                                     : "plain     ",
                        cpuMs, gpuMs, (a.record.median + b.record.median) / 2, s.draws, rendererUs, rhiUs,
                        rendererUs / rhiUs);
                    rows.push_back({{"case", name},
                                    {"backend", toString(backend)},
                                    {"objects", objects},
                                    {"instanced", instancing},
                                    {"gpu_culling", gpuCulling},
                                    {"warmup_frames", warmup},
                                    {"frames", frames},
                                    {"cpu_ms", cpuMs},
                                    {"cpu_p10", (a.cpu.p10 + b.cpu.p10) / 2},
                                    {"cpu_p90", (a.cpu.p90 + b.cpu.p90) / 2},
                                    {"gpu_ms", gpuMs},
                                    {"record_ms", (a.record.median + b.record.median) / 2},
                                    {"rhi_ms", rhiMs},
                                    {"draws", s.draws},
                                    {"instances", s.instances},
                                    {"culled", s.culled},
                                    {"binds_requested", s.bindsRequested},
                                    {"binds_issued", s.bindsIssued},
                                    {"bytes_uploaded", s.bytesUploaded}});
                }
            }
        }
    }
    std::ofstream(o.out / "renderer.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/renderer.csv and renderer.json\n", o.out.c_str());
}

} // namespace facet::bench
