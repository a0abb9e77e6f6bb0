// facet-bench: run time against error. For each scene, backend and anti-aliasing mode it measures CPU and GPU
// frame times and the error against the CPU reference, and writes DIR/results.csv, DIR/results.json, the
// images under DIR/images/ and DIR/chart.png.
//   facet-bench [--quick] [--out DIR] [--backend opengl|vulkan] [--assets DIR]
#include "chart.hpp"
#include "drawstress.hpp"
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "sample_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using namespace facet;
using namespace facet::renderer;

struct Options {
    bool quick = false;
    std::filesystem::path out = "bench";
    std::vector<Backend> backends{Backend::OpenGL, Backend::Vulkan};
    std::filesystem::path assets;
};

struct AaMode {
    std::string name;
    uint32_t msaa;
    uint32_t scale; // supersampling factor per axis: rendered at scale times the size, box-filtered down
};

struct Errors {
    double rmse = 0, psnr = 0, maxAbs = 0, edgeRmse = 0, interiorRmse = 0, hdrRmse = 0;
};

struct Row {
    std::string scene, backend, aa, variant = "exact";
    uint32_t width = 0, height = 0;
    double cpuMedian = 0, cpuP95 = 0, gpuMedian = 0;
    Errors errors;
};

ImageRGBA32F boxDown(const ImageRGBA32F& big, uint32_t scale) {
    ImageRGBA32F small{big.width / scale, big.height / scale, {}};
    small.pixels.resize(size_t(small.width) * small.height);
    for (uint32_t y = 0; y < small.height; ++y)
        for (uint32_t x = 0; x < small.width; ++x) {
            std::array<float, 4> sum{0, 0, 0, 0};
            for (uint32_t j = 0; j < scale; ++j)
                for (uint32_t i = 0; i < scale; ++i)
                    for (int c = 0; c < 4; ++c)
                        sum[size_t(c)] += big.at(x * scale + i, y * scale + j)[size_t(c)];
            for (float& s : sum) s /= float(scale * scale);
            small.pixels[size_t(y) * small.width + x] = sum;
        }
    return small;
}

// Pixels where the reference changes abruptly (any channel by more than 0.08 to a 4-neighbour) count as
// edges.
std::vector<bool> edgeMask(const ImageRGBA32F& truth) {
    std::vector<bool> edge(truth.pixels.size(), false);
    for (uint32_t y = 0; y < truth.height; ++y)
        for (uint32_t x = 0; x < truth.width; ++x) {
            const auto& p = truth.at(x, y);
            const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
            for (int k = 0; k < 4; ++k) {
                const int nx = int(x) + dx[k], ny = int(y) + dy[k];
                if (nx < 0 || ny < 0 || nx >= int(truth.width) || ny >= int(truth.height)) continue;
                const auto& q = truth.at(uint32_t(nx), uint32_t(ny));
                for (int c = 0; c < 3; ++c)
                    if (std::fabs(p[size_t(c)] - q[size_t(c)]) > 0.08f)
                        edge[size_t(y) * truth.width + x] = true;
            }
        }
    return edge;
}

Errors compare(const ImageRGBA32F& image, const ImageRGBA32F& truth, const std::vector<bool>& edge,
               const ImageRGBA32F& hdr, const ImageRGBA32F& hdrTruth) {
    Errors e;
    double all = 0, edges = 0, interior = 0, hdrSum = 0;
    size_t edgeCount = 0, interiorCount = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(image.pixels[i][size_t(c)]) - double(truth.pixels[i][size_t(c)]);
            all += d * d;
            e.maxAbs = std::max(e.maxAbs, std::fabs(d));
            (edge[i] ? edges : interior) += d * d;
            (edge[i] ? edgeCount : interiorCount) += 1;
            const double h = double(hdr.pixels[i][size_t(c)]) - double(hdrTruth.pixels[i][size_t(c)]);
            hdrSum += h * h;
        }
    e.rmse = std::sqrt(all / double(image.pixels.size() * 3));
    e.psnr = e.rmse > 0 ? 20 * std::log10(1.0 / e.rmse) : 99.0;
    e.edgeRmse = edgeCount ? std::sqrt(edges / double(edgeCount)) : 0;
    e.interiorRmse = interiorCount ? std::sqrt(interior / double(interiorCount)) : 0;
    e.hdrRmse = std::sqrt(hdrSum / double(image.pixels.size() * 3));
    return e;
}

Scene manySpheres() {
    Scene s;
    Primitive sphere = makeSphere(0.2f, 24, 12);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) {
            Material m;
            m.baseColorFactor = glm::vec4(0.3f + 0.035f * float(i), 0.5f, 0.9f - 0.035f * float(j), 1.0f);
            m.metallicFactor = float((i + j) % 2);
            m.roughnessFactor = 0.1f + 0.04f * float(j);
            s.materials.push_back(m);
            sphere.material = int(s.materials.size() - 1);
            s.meshes.push_back({"sphere", {sphere}});
            Node n;
            n.mesh = int(s.meshes.size() - 1);
            n.translation = {float(i) - 9.5f, float(j) - 9.5f, 0.0f};
            s.nodes.push_back(n);
            s.roots.push_back(int(s.nodes.size() - 1));
        }
    s.touch();
    return s;
}

} // namespace

int main(int argc, char** argv) {
    try {
        Options o;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) fail(ErrorCode::InvalidArgument, arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--quick")
                o.quick = true;
            else if (arg == "--out")
                o.out = value();
            else if (arg == "--backend")
                o.backends = {parseBackend(value())};
            else if (arg == "--assets")
                o.assets = value();
            else
                fail(ErrorCode::InvalidArgument,
                     "unknown option '" + arg +
                         "' (facet-bench [--quick] [--out DIR] [--backend NAME] [--assets DIR])");
        }
        const uint32_t width = o.quick ? 128 : 320, height = o.quick ? 72 : 180;
        const uint32_t frames = o.quick ? 3 : 20, spp = o.quick ? 16 : 64;
        std::vector<std::pair<std::string, Scene>> scenes;
        scenes.emplace_back("default", makeDefaultScene());
        if (!o.quick) {
            scenes.emplace_back("spheres-400", manySpheres());
            if (!o.assets.empty())
                for (const char* model :
                     {"MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf", "Cube/Cube.gltf",
                      "NormalTangentMirrorTest/NormalTangentMirrorTest.gltf",
                      "CesiumMilkTruck/CesiumMilkTruck.gltf"})
                    scenes.emplace_back(std::filesystem::path(model).stem().string(),
                                        loadGltf(o.assets / "gltf" / model).scene);
        }
        struct Config {
            AaMode mode;
            std::string variant;
            std::vector<ShaderDefine> shading;
        };
        // Every anti-aliasing mode with the exact shading; the shading variants at MSAA 4x.
        std::vector<Config> configs;
        for (const AaMode& m : std::vector<AaMode>{
                 {"msaa1", 1, 1}, {"msaa4", 4, 1}, {"ssaa2x2", 1, 2}, {"ssaa2x2+msaa4", 4, 2}})
            configs.push_back({m, "exact", {}});
        const AaMode msaa4{"msaa4", 4, 1};
        configs.push_back({msaa4, "fast-visibility", {{"FAST_VISIBILITY"}}});
        if (!o.quick) {
            configs.push_back({msaa4, "fresnel-pow", {{"FRESNEL_POW"}}});
            configs.push_back({msaa4, "specular-aa", {{"SPECULAR_AA"}}});
        }
        std::filesystem::create_directories(o.out / "images");
        std::vector<Row> rows;
        std::vector<bench::ChartPoint> points;
        nlohmann::json devices = nlohmann::json::object();

        for (const auto& [name, scene] : scenes) {
            const View view =
                frameBounds(scene.worldBounds(), float(width) / float(height), 0.3f, 0.3f, 0.75f);
            ReferenceSettings rs;
            rs.width = width;
            rs.height = height;
            rs.samplesPerPixel = spp;
            const auto refStart = std::chrono::steady_clock::now();
            const ImageRGBA32F hdrTruth = renderReference(scene, view, rs);
            const ImageRGBA32F truth = toneMap(hdrTruth, ToneMapper::KhronosNeutral, 1.0f);
            std::printf("facet-bench: %s: reference at %u spp in %.1f s\n", name.c_str(), spp,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - refStart).count());
            writePng(o.out / "images" / (name + "-reference.png"), truth);
            const std::vector<bool> edges = edgeMask(truth);
            for (Backend backend : o.backends) {
                DeviceDesc desc;
                desc.backend = backend;
                desc.validation = false; // timing the renderer, not the validation layer
                Device device = Device::create(desc);
                devices[toString(backend)] = {
                    {"api", device.capabilities().apiName + " " + device.capabilities().apiVersion},
                    {"device", device.capabilities().deviceName},
                    {"driver", device.capabilities().driver}};
                SceneRenderer renderer(device, samples::shaderDir());
                renderer.setScene(scene);
                for (const Config& config : configs) {
                    const AaMode& mode = config.mode;
                    if (!device.capabilities().supportsSampleCount(Format::RGBA32_FLOAT, mode.msaa)) continue;
                    Texture output =
                        device.createTexture({.format = Format::RGBA8_SRGB,
                                              .width = width * mode.scale,
                                              .height = height * mode.scale,
                                              .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                              .name = "bench output"});
                    RenderSettings settings;
                    settings.msaa = mode.msaa;
                    settings.hdrFormat = Format::RGBA32_FLOAT;
                    settings.shading = config.shading;
                    GpuTimer timer = device.createGpuTimer("frame");
                    CommandList commands = device.createCommandList("frame");
                    std::vector<double> cpu, gpu;
                    for (uint32_t f = 0; f < frames + 2;
                         ++f) { // two warm-up frames compile and cache everything
                        const auto t = std::chrono::steady_clock::now();
                        if (f) commands.reset();
                        commands.beginTimer(timer);
                        renderer.render(commands, output, view, settings);
                        commands.endTimer(timer);
                        device.submit(commands);
                        device.waitIdle();
                        if (f < 2) continue;
                        cpu.push_back(
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t)
                                .count());
                        gpu.push_back(timer.elapsedMilliseconds());
                    }
                    const ImageRGBA32F hdr = boxDown(toRGBA32F(renderer.hdrImage().read()), mode.scale);
                    const ImageRGBA32F mapped = toneMap(hdr, ToneMapper::KhronosNeutral, 1.0f);
                    Row row{name,
                            toString(backend),
                            mode.name,
                            config.variant,
                            width,
                            height,
                            bench::percentile(cpu, 0.5),
                            bench::percentile(cpu, 0.95),
                            bench::percentile(gpu, 0.5),
                            compare(mapped, truth, edges, hdr, hdrTruth)};
                    writePng(o.out / "images" /
                                 (name + "-" + row.backend + "-" + mode.name + "-" + row.variant + ".png"),
                             mapped);
                    std::printf(
                        "facet-bench: %-12s %-7s %-14s %-16s cpu %8.2f ms (p95 %8.2f)  gpu %8.2f ms  PSNR "
                        "%6.2f dB  rmse %.5f\n",
                        name.c_str(), row.backend.c_str(), mode.name.c_str(), row.variant.c_str(),
                        row.cpuMedian, row.cpuP95, row.gpuMedian, row.errors.psnr, row.errors.rmse);
                    const std::string label =
                        row.backend + " " + mode.name + (row.variant == "exact" ? "" : " " + row.variant);
                    points.push_back({name, label, row.gpuMedian, row.errors.rmse});
                    rows.push_back(row);
                }
            }
        }

        std::ofstream csv(o.out / "results.csv");
        csv << "scene,backend,aa,variant,width,height,cpu_ms_median,cpu_ms_p95,gpu_ms_median,rmse,psnr_db,"
               "max_abs_err,edge_rmse,"
               "interior_rmse\n";
        nlohmann::json results = nlohmann::json::array();
        for (const Row& r : rows) {
            char line[512];
            std::snprintf(line, sizeof line, "%s,%s,%s,%s,%u,%u,%.4f,%.4f,%.4f,%.6f,%.3f,%.6f,%.6f,%.6f\n",
                          r.scene.c_str(), r.backend.c_str(), r.aa.c_str(), r.variant.c_str(), r.width,
                          r.height, r.cpuMedian, r.cpuP95, r.gpuMedian, r.errors.rmse, r.errors.psnr,
                          r.errors.maxAbs, r.errors.edgeRmse, r.errors.interiorRmse);
            csv << line;
            results.push_back({{"scene", r.scene},
                               {"backend", r.backend},
                               {"aa", r.aa},
                               {"variant", r.variant},
                               {"width", r.width},
                               {"height", r.height},
                               {"cpu_ms_median", r.cpuMedian},
                               {"cpu_ms_p95", r.cpuP95},
                               {"gpu_ms_median", r.gpuMedian},
                               {"rmse", r.errors.rmse},
                               {"psnr_db", r.errors.psnr},
                               {"max_abs_err", r.errors.maxAbs},
                               {"edge_rmse", r.errors.edgeRmse},
                               {"interior_rmse", r.errors.interiorRmse},
                               {"hdr_rmse", r.errors.hdrRmse}});
        }
        const nlohmann::json document = {
            {"quick", o.quick},
            {"reference_samples_per_pixel", spp},
            {"frames", frames},
            {"errors",
             "after Khronos PBR Neutral tone mapping and sRGB encoding; hdr_rmse in linear radiance"},
            {"devices", devices},
            {"results", results}};
        std::ofstream(o.out / "results.json") << document.dump(2) << "\n";
        bench::writeChart(o.out / "chart.png", points);

        // RHI overhead: the drawstress workload through Facet and through raw OpenGL, in this same process.
        const std::vector<uint32_t> drawCounts =
            o.quick ? std::vector<uint32_t>{1000} : std::vector<uint32_t>{1000, 10000, 50000};
        const uint32_t warmup = o.quick ? 3 : 10, measured = o.quick ? 5 : 30;
        ShaderCompiler compiler;
        const CompiledShader rawShader =
            compiler.compile(samples::shaderDir() / "drawstress.glsl", {}, ShaderTarget::OpenGL);
        std::ofstream overhead(o.out / "overhead.csv");
        overhead << "backend,draws,facet_ms,raw_ms,ratio\n";
        nlohmann::json overheadJson = nlohmann::json::array();
        for (uint32_t draws : drawCounts) {
            const bench::DrawstressWorkload workload = bench::makeDrawstress(draws, false);
            for (Backend backend : o.backends) {
                const bench::FrameTimes facet =
                    bench::runDrawstressFacet(backend, workload, warmup, measured, samples::shaderDir());
                nlohmann::json entry = {{"backend", toString(backend)},
                                        {"draws", draws},
                                        {"facet_ms", facet.median},
                                        {"facet_p10", facet.p10},
                                        {"facet_p90", facet.p90}};
                if (backend == Backend::OpenGL) {
                    const bench::FrameTimes raw =
                        bench::runDrawstressRawGl(workload, warmup, measured, rawShader);
                    entry["raw_ms"] = raw.median;
                    char line[160];
                    std::snprintf(line, sizeof line, "opengl,%u,%.3f,%.3f,%.3f\n", draws, facet.median,
                                  raw.median, facet.median / raw.median);
                    overhead << line;
                    std::printf("facet-bench: drawstress %6u draws  opengl  facet %8.2f ms  raw %8.2f ms  "
                                "ratio %.3f\n",
                                draws, facet.median, raw.median, facet.median / raw.median);
                } else {
                    std::printf(
                        "facet-bench: drawstress %6u draws  %-6s  facet %8.2f ms  (no raw baseline yet)\n",
                        draws, toString(backend), facet.median);
                }
                overheadJson.push_back(entry);
            }
        }
        std::ofstream(o.out / "overhead.json") << overheadJson.dump(2) << "\n";
        std::printf("facet-bench: wrote %s/results.csv, results.json, chart.png, images/ and overhead.csv\n",
                    o.out.c_str());
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "facet-bench: %s\n", e.what());
        return 1;
    }
}
