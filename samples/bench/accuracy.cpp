// The run-time-against-error section of facet-bench: each scene, backend, anti-aliasing mode and shading
// variant is timed and compared with the CPU reference; then each scene lit by each environment, with and
// without shadows, and the default scene through the prefiltering and shadow configurations.
#include "bench_options.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "sample_support.hpp"
#include "timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace facet::bench {
namespace {

using namespace facet::renderer;

struct AaMode {
    std::string name;
    uint32_t msaa;
    uint32_t scale; // supersampling factor per axis: rendered at scale times the size, box-filtered down
};

struct Errors {
    double rmse = 0, psnr = 0, maxAbs = 0, edgeRmse = 0, interiorRmse = 0;
};

struct Row {
    std::string scene, backend, aa, variant = "exact";
    uint32_t width = 0, height = 0;
    double cpuMedian = 0, cpuP95 = 0, gpuMedian = 0;
    Errors mapped;          // after tone mapping and sRGB encoding, channels in [0, 1]
    Errors linear;          // in linear HDR radiance
    double prefilterMs = 0; // lit scenes: the environment's prefiltering for this configuration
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

// Per colour channel; PSNR against the given peak (1 for display values, the reference's brightest channel
// for radiance).
Errors compare(const ImageRGBA32F& image, const ImageRGBA32F& truth, const std::vector<bool>& edge,
               double peak) {
    Errors e;
    double all = 0, edges = 0, interior = 0;
    size_t edgeCount = 0, interiorCount = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(image.pixels[i][size_t(c)]) - double(truth.pixels[i][size_t(c)]);
            all += d * d;
            e.maxAbs = std::max(e.maxAbs, std::fabs(d));
            (edge[i] ? edges : interior) += d * d;
            (edge[i] ? edgeCount : interiorCount) += 1;
        }
    e.rmse = std::sqrt(all / double(image.pixels.size() * 3));
    e.psnr = e.rmse > 0 ? 20 * std::log10(peak / e.rmse) : 99.0;
    e.edgeRmse = edgeCount ? std::sqrt(edges / double(edgeCount)) : 0;
    e.interiorRmse = interiorCount ? std::sqrt(interior / double(interiorCount)) : 0;
    return e;
}

double brightestChannel(const ImageRGBA32F& image) {
    double peak = 0;
    for (const auto& p : image.pixels) peak = std::max({peak, double(p[0]), double(p[1]), double(p[2])});
    return peak;
}

// results.csv and results-linear.csv share the header; only the space of the error columns differs.
void writeCsv(const std::filesystem::path& path, const std::vector<Row>& rows, Errors Row::*space) {
    std::ofstream csv(path);
    csv << "scene,backend,aa,variant,width,height,cpu_ms_median,cpu_ms_p95,gpu_ms_median,rmse,psnr_db,"
           "max_abs_err,edge_rmse,interior_rmse\n";
    for (const Row& r : rows) {
        const Errors& e = r.*space;
        char line[512];
        std::snprintf(line, sizeof line, "%s,%s,%s,%s,%u,%u,%.4f,%.4f,%.4f,%.6f,%.3f,%.6f,%.6f,%.6f\n",
                      r.scene.c_str(), r.backend.c_str(), r.aa.c_str(), r.variant.c_str(), r.width, r.height,
                      r.cpuMedian, r.cpuP95, r.gpuMedian, e.rmse, e.psnr, e.maxAbs, e.edgeRmse,
                      e.interiorRmse);
        csv << line;
    }
}

nlohmann::json toJson(const Errors& e) {
    return {{"rmse", e.rmse},
            {"psnr_db", e.psnr},
            {"max_abs_err", e.maxAbs},
            {"edge_rmse", e.edgeRmse},
            {"interior_rmse", e.interiorRmse}};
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

struct FrameMeasurement {
    double cpuMedian = 0, cpuP95 = 0, gpuMedian = 0;
    ImageRGBA32F hdr; // the last frame's, box-filtered down by `scale`
};

// `frames` timed frames after two warm-up frames that compile and cache everything.
FrameMeasurement measureFrames(Device& device, SceneRenderer& renderer, Texture& output, const View& view,
                               const RenderSettings& settings, uint32_t frames, uint32_t scale) {
    GpuTimer timer = device.createGpuTimer("frame");
    CommandList commands = device.createCommandList("frame");
    std::vector<double> cpu, gpu;
    for (uint32_t f = 0; f < frames + 2; ++f) {
        const auto t = std::chrono::steady_clock::now();
        if (f) commands.reset();
        commands.beginTimer(timer);
        renderer.render(commands, output, view, settings);
        commands.endTimer(timer);
        device.submit(commands);
        device.waitIdle();
        if (f < 2) continue;
        cpu.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
        gpu.push_back(timer.elapsedMilliseconds());
    }
    return {percentile(cpu, 0.5), percentile(cpu, 0.95), percentile(gpu, 0.5),
            boxDown(toRGBA32F(renderer.hdrImage().read()), scale)};
}

// The reference image a scene is measured against, with what the comparisons need of it.
struct Truth {
    ImageRGBA32F hdr, mapped;
    std::vector<bool> edges;
    double radiancePeak = 0;
};

// Renders the reference of `scene` (timed, printed) and writes its PNG as DIR/images/NAME-reference.png.
Truth renderTruth(const Options& o, const std::string& name, const Scene& scene, const View& view,
                  const ReferenceSettings& rs) {
    const auto start = std::chrono::steady_clock::now();
    Truth t;
    t.hdr = renderReference(scene, view, rs);
    t.mapped = toneMap(t.hdr, ToneMapper::KhronosNeutral, 1.0f);
    std::printf("facet-bench: %s: reference at %u spp in %.1f s\n", name.c_str(), rs.samplesPerPixel,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    writePng(o.out / "images" / (name + "-reference.png"), t.mapped);
    t.edges = edgeMask(t.mapped);
    t.radiancePeak = brightestChannel(t.hdr);
    return t;
}

// The device a backend's rows were measured on, in results.json.
void describe(nlohmann::json& devices, const Device& device) {
    const Capabilities& c = device.capabilities();
    devices[toString(device.backend())] = {
        {"api", c.apiName + " " + c.apiVersion}, {"device", c.deviceName}, {"driver", c.driver}};
}

// A configuration of the lit scenes: how the environment is prefiltered and how shadows are drawn.
struct LitConfig {
    std::string variant;
    IblSettings ibl;
    bool shadows = true;
    ShadowSettings shadow;
    bool prefiltering = false; // varies the prefiltering: timed by its own cost, in a panel of its own
    IblIntegration integration = IblIntegration::SplitSum;
};

std::vector<LitConfig> litConfigs(bool quick) {
    std::vector<LitConfig> c;
    c.push_back({"default", {}, true, {}, false});
    auto ibl = [&](const char* name, auto change) {
        LitConfig l{name, {}, true, {}, true};
        change(l.ibl);
        c.push_back(l);
    };
    auto shadow = [&](const char* name, auto change) {
        LitConfig l{name, {}, true, {}, false};
        change(l.shadow);
        c.push_back(l);
    };
    ibl("prefilter-16", [](IblSettings& s) { s.specularSamples = 16; });
    c.push_back({"no-shadows", {}, false, {}, false});
    shadow("shadow-512", [](ShadowSettings& s) { s.mapSize = 512; });
    if (quick) return c;
    ibl("prefilter-256", [](IblSettings& s) { s.specularSamples = 256; });
    ibl("cube-128", [](IblSettings& s) { s.cubeSize = 128; });
    ibl("cube-512", [](IblSettings& s) { s.cubeSize = 512; });
    ibl("specular-256", [](IblSettings& s) { s.specularSize = 256; });
    ibl("irradiance-cube-64", [](IblSettings& s) {
        s.diffuse = DiffuseIrradiance::LambertCube;
        s.diffuseSamples = 64;
    });
    shadow("shadow-2048", [](ShadowSettings& s) { s.mapSize = 2048; });
    shadow("pcf-0", [](ShadowSettings& s) { s.filterRadius = 0; });
    shadow("pcf-2", [](ShadowSettings& s) { s.filterRadius = 2; });
    shadow("cascades-1", [](ShadowSettings& s) { s.cascades = 1; });
    shadow("cascades-4", [](ShadowSettings& s) { s.cascades = 4; });
    ibl("irradiance-cube", [](IblSettings& s) { s.diffuse = DiffuseIrradiance::LambertCube; });
    // The split sum's own cost in error: the same BRDF integrated per pixel, 256 direction triples.
    c.push_back({"brute-force-256", {}, true, {}, false, IblIntegration::BruteForce});
    return c;
}

} // namespace

void runAccuracy(const Options& o) {
    const uint32_t width = o.quick ? 128 : 320, height = o.quick ? 72 : 180;
    const uint32_t frames = o.quick ? 3 : 20, spp = o.quick ? 16 : 64;
    // The scenes by name: the built-in two, then the shared models (with --assets); --quick runs the first.
    const char* const models[] = {"MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf",
                                  "Cube/Cube.gltf",
                                  "NormalTangentMirrorTest/NormalTangentMirrorTest.gltf",
                                  "CesiumMilkTruck/CesiumMilkTruck.gltf",
                                  "SpecularTest/glTF/SpecularTest.gltf",
                                  "ClearCoatTest/glTF/ClearCoatTest.gltf",
                                  "SheenCloth/glTF/SheenCloth.gltf",
                                  "TransmissionTest/glTF/TransmissionTest.gltf"};
    std::vector<std::string> available{"default"};
    if (!o.quick) {
        available.push_back("spheres-400");
        if (!o.assets.empty())
            for (const char* model : models)
                available.push_back(std::filesystem::path(model).stem().string());
    }
    for (const std::string& name : o.scenes)
        if (std::find(available.begin(), available.end(), name) == available.end()) {
            std::string list;
            for (const std::string& a : available) list += (list.empty() ? "" : ", ") + a;
            fail(ErrorCode::InvalidArgument,
                 "--scene " + name + ": no such accuracy scene here (" + list +
                     (o.assets.empty() ? "; the shared models need --assets)" : ")"));
        }
    auto wanted = [&](const std::string& name) {
        return o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), name) != o.scenes.end();
    };
    std::vector<std::pair<std::string, Scene>> scenes;
    if (wanted("default")) scenes.emplace_back("default", makeDefaultScene());
    if (!o.quick) {
        if (wanted("spheres-400")) scenes.emplace_back("spheres-400", manySpheres());
        if (!o.assets.empty())
            for (const char* model : models)
                if (const std::string name = std::filesystem::path(model).stem().string(); wanted(name))
                    scenes.emplace_back(name, loadGltf(o.assets / "gltf" / model).scene);
    }
    struct Config {
        AaMode mode;
        std::string variant;
        std::vector<ShaderDefine> shading;
    };
    // Every anti-aliasing mode with the exact shading; the shading variants at MSAA 4x.
    std::vector<Config> configs;
    for (const AaMode& m :
         std::vector<AaMode>{{"msaa1", 1, 1}, {"msaa4", 4, 1}, {"ssaa2x2", 1, 2}, {"ssaa2x2+msaa4", 4, 2}})
        configs.push_back({m, "exact", {}});
    const AaMode msaa4{"msaa4", 4, 1};
    configs.push_back({msaa4, "fast-visibility", {{"FAST_VISIBILITY"}}});
    if (!o.quick) {
        configs.push_back({msaa4, "fresnel-pow", {{"FRESNEL_POW"}}});
        configs.push_back({msaa4, "specular-aa", {{"SPECULAR_AA"}}});
    }
    configs.push_back({msaa4, "fp16", {{"HALF_PRECISION"}}});
    std::filesystem::create_directories(o.out / "images");
    std::vector<Row> rows;
    nlohmann::json devices = nlohmann::json::object();

    for (const auto& [name, scene] : scenes) {
        if (o.litOnly) break;
        const View view = frameBounds(scene.worldBounds(), float(width) / float(height), 0.3f, 0.3f, 0.75f);
        ReferenceSettings rs;
        rs.width = width;
        rs.height = height;
        rs.samplesPerPixel = spp;
        const Truth truth = renderTruth(o, name, scene, view, rs);
        for (Backend backend : o.backends) {
            DeviceDesc desc;
            desc.backend = backend;
            desc.validation = false; // timing the renderer, not the validation layer
            Device device = Device::create(desc);
            describe(devices, device);
            SceneRenderer renderer(device);
            renderer.setScene(scene);
            for (const Config& config : configs) {
                const AaMode& mode = config.mode;
                if (!device.capabilities().supportsSampleCount(Format::RGBA32_FLOAT, mode.msaa)) continue;
                if (config.variant == "fp16" && !device.capabilities().shaderFloat16) {
                    std::printf(
                        "facet-bench: %s: no fp16 shader arithmetic on %s; the fp16 variant is skipped\n",
                        toString(backend), device.capabilities().deviceName.c_str());
                    continue;
                }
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
                const FrameMeasurement m =
                    measureFrames(device, renderer, output, view, settings, frames, mode.scale);
                const ImageRGBA32F mapped = toneMap(m.hdr, ToneMapper::KhronosNeutral, 1.0f);
                Row row{name,
                        toString(backend),
                        mode.name,
                        config.variant,
                        width,
                        height,
                        m.cpuMedian,
                        m.cpuP95,
                        m.gpuMedian,
                        compare(mapped, truth.mapped, truth.edges, 1.0),
                        compare(m.hdr, truth.hdr, truth.edges, truth.radiancePeak)};
                writePng(o.out / "images" /
                             (name + "-" + row.backend + "-" + mode.name + "-" + row.variant + ".png"),
                         mapped);
                std::printf(
                    "facet-bench: %-12s %-7s %-14s %-16s cpu %8.2f ms (p95 %8.2f)  gpu %8.2f ms  PSNR "
                    "%6.2f dB  rmse %.5f\n",
                    name.c_str(), row.backend.c_str(), mode.name.c_str(), row.variant.c_str(), row.cpuMedian,
                    row.cpuP95, row.gpuMedian, row.mapped.psnr, row.mapped.rmse);
                rows.push_back(row);
            }
        }
    }

    // Lit scenes: each under each environment, with and without shadows; the default scene also through every
    // configuration that trades time for error.
    std::vector<std::pair<std::string, Panorama>> environments;
    environments.emplace_back("sky", defaultSky());
    if (!o.quick && !o.assets.empty())
        for (const char* name : {"studio", "courtyard", "sunset", "city"}) {
            PanoramaLoad loaded = loadPanorama(o.assets / "environments" / (std::string(name) + ".hdr"));
            environments.emplace_back(name, std::move(loaded.panorama));
        }
    const uint32_t litWidth = o.quick ? 96 : 320, litHeight = o.quick ? 54 : 180;
    const std::vector<LitConfig> configsLit = litConfigs(o.quick);
    for (const auto& [sceneName, scene] : scenes)
        for (const auto& [environmentName, panorama] : environments) {
            // Two models under every environment keep the run short; the cube and the mirror test add nothing
            // lit.
            if (sceneName == "Cube" || sceneName == "NormalTangentMirrorTest") continue;
            const std::string name = sceneName + "+" + environmentName;
            const bool sweep = sceneName == "default";
            const View view =
                frameBounds(scene.worldBounds(), float(litWidth) / float(litHeight), 0.3f, 0.3f, 0.75f);
            ReferenceSettings rs;
            rs.width = litWidth;
            rs.height = litHeight;
            rs.samplesPerPixel = o.quick ? 4 : spp;
            rs.environmentSamples = o.quick ? 1 : 4;
            rs.ambient = glm::dvec3(0.0);
            rs.environment = &panorama;
            rs.environmentBackground = true;
            const Truth truth = renderTruth(o, name, scene, view, rs);
            for (Backend backend : o.backends) {
                DeviceDesc desc;
                desc.backend = backend;
                desc.validation = false;
                Device device = Device::create(desc);
                describe(devices, device);
                SceneRenderer renderer(device);
                renderer.setScene(scene);
                Texture output =
                    device.createTexture({.format = Format::RGBA8_SRGB,
                                          .width = litWidth,
                                          .height = litHeight,
                                          .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                          .name = "bench output"});
                double prefilterMs = 0;
                for (const LitConfig& config : configsLit) {
                    if (!sweep && config.variant != "default" && config.variant != "no-shadows") continue;
                    // Prefiltered again whenever the configuration's IblSettings differ from the last one's;
                    // each row reports what its prefiltering cost.
                    renderer.setEnvironment(panorama, config.ibl);
                    if (renderer.environmentPrefilterMs() > 0)
                        prefilterMs = renderer.environmentPrefilterMs();
                    RenderSettings settings;
                    settings.hdrFormat = Format::RGBA32_FLOAT;
                    settings.ambient = glm::vec3(0.0f);
                    settings.shadows = config.shadows;
                    settings.shadow = config.shadow;
                    // Every frame draws its shadow maps, as one whose camera or lights move would.
                    settings.shadow.keepUnchangedLayers = false;
                    settings.iblIntegration = config.integration;
                    // The brute force takes seconds a frame here: three frames time it well enough.
                    const uint32_t timed =
                        config.integration == IblIntegration::BruteForce ? std::min(frames, 3u) : frames;
                    const FrameMeasurement m =
                        measureFrames(device, renderer, output, view, settings, timed, 1);
                    const ImageRGBA32F mapped = toneMap(m.hdr, ToneMapper::KhronosNeutral, 1.0f);
                    Row row{name,
                            toString(backend),
                            "msaa4",
                            config.variant,
                            litWidth,
                            litHeight,
                            m.cpuMedian,
                            m.cpuP95,
                            m.gpuMedian,
                            compare(mapped, truth.mapped, truth.edges, 1.0),
                            compare(m.hdr, truth.hdr, truth.edges, truth.radiancePeak),
                            prefilterMs};
                    writePng(o.out / "images" / (name + "-" + row.backend + "-" + row.variant + ".png"),
                             mapped);
                    std::printf(
                        "facet-bench: %-22s %-7s %-18s gpu %8.2f ms  prefilter %7.1f ms  PSNR %6.2f dB  "
                        "rmse %.5f\n",
                        name.c_str(), row.backend.c_str(), row.variant.c_str(), row.gpuMedian,
                        row.prefilterMs, row.mapped.psnr, row.mapped.rmse);
                    rows.push_back(row);
                }
            }
        }

    writeCsv(o.out / "results.csv", rows, &Row::mapped);
    writeCsv(o.out / "results-linear.csv", rows, &Row::linear);
    nlohmann::json results = nlohmann::json::array();
    for (const Row& r : rows)
        results.push_back({{"scene", r.scene},
                           {"backend", r.backend},
                           {"aa", r.aa},
                           {"variant", r.variant},
                           {"width", r.width},
                           {"height", r.height},
                           {"cpu_ms_median", r.cpuMedian},
                           {"cpu_ms_p95", r.cpuP95},
                           {"gpu_ms_median", r.gpuMedian},
                           {"prefilter_ms", r.prefilterMs},
                           {"tone_mapped", toJson(r.mapped)},
                           {"linear", toJson(r.linear)}});
    const nlohmann::json document = {
        {"quick", o.quick},
        {"reference_samples_per_pixel", spp},
        {"frames", frames},
        {"errors", "tone_mapped: after Khronos PBR Neutral tone mapping and sRGB encoding (PSNR peak 1); "
                   "linear: in linear HDR radiance (PSNR peak: the reference's brightest channel)"},
        {"devices", devices},
        {"results", results}};
    std::ofstream(o.out / "results.json") << document.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/results.csv, results-linear.csv, results.json and images/ (the chart: "
                "scripts/plot-bench %s/results.csv)\n",
                o.out.c_str(), o.out.c_str());
}

} // namespace facet::bench
