// The skip section of facet-bench: what leaving out unneeded work saves, as frame times, binds and bytes.
#include "bench_options.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "sample_support.hpp"
#include "timing.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <nlohmann/json.hpp>

namespace facet::bench {
namespace {

using namespace facet::renderer;

constexpr uint32_t kGrid = 100; // 100 x 100 objects

// Small spheres on a kGrid x kGrid lattice in the z = 0 plane, columns [0, columns) of it, sharing one mesh
// and cycling through eight materials; `full` materials carry every texture map glTF defines.
Scene lattice(uint32_t columns, bool full) {
    Scene s;
    Primitive sphere = makeSphere(0.3f, 8, 4);
    if (full) {
        for (const glm::vec3& n : sphere.normals) sphere.tangents.push_back(glm::vec4(-n.z, 0, n.x, 1));
        Image image{"checker", 4, 4, {}};
        for (int i = 0; i < 16; ++i) image.rgba.insert(image.rgba.end(), {uint8_t(i * 16), 128, 200, 255});
        s.images.push_back(image);
        s.textures.push_back({0, {}});
    }
    for (int m = 0; m < 8; ++m) {
        Material mat;
        mat.baseColorFactor = glm::vec4(0.3f + 0.08f * float(m), 0.5f, 0.7f, 1.0f);
        mat.roughnessFactor = 0.2f + 0.1f * float(m);
        if (full)
            for (TextureRef* t :
                 {&mat.baseColor, &mat.metallicRoughness, &mat.normal, &mat.occlusion, &mat.emissive})
                t->texture = 0;
        s.materials.push_back(mat);
        sphere.material = m;
        s.meshes.push_back({"sphere", {sphere}});
    }
    for (uint32_t x = 0; x < columns; ++x)
        for (uint32_t y = 0; y < kGrid; ++y) {
            Node n;
            n.mesh = int((x + y) % 8);
            n.translation = {float(x), float(y), 0.0f};
            s.nodes.push_back(n);
            s.roots.push_back(int(s.nodes.size() - 1));
        }
    s.touch();
    return s;
}

// Looks at the first `columns` columns of the lattice, orthographically, from +z.
View latticeView(uint32_t columns) {
    View v;
    const float w = float(columns) * 0.5f, h = float(kGrid) * 0.5f;
    v.position = {w - 0.5f, h - 0.5f, 10.0f};
    v.view = glm::lookAt(v.position, v.position - glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
    v.projection = glm::orthoRH_ZO(-w, w, -h, h, 1.0f, 20.0f);
    return v;
}

struct Measurement {
    double frameMs = 0;
    FrameStats stats; // of the last frame
};

struct Config {
    const Scene* scene;
    View view;
    RenderSettings settings;
};

// Renders the configurations in turn, frame after frame, so that drift on a shared machine (other processes,
// clock changes) falls on all of them alike; the median of each.
std::vector<Measurement> measure(Device& device, const std::vector<Config>& configs, uint32_t frames) {
    struct Run {
        std::unique_ptr<SceneRenderer> renderer;
        CommandList commands;
        std::vector<double> times;
        Measurement m;
    };
    Texture output = device.createTexture({.format = Format::RGBA8_SRGB,
                                           .width = 320,
                                           .height = 180,
                                           .usage = TextureUsage::RenderTarget,
                                           .name = "skip output"});
    std::vector<Run> runs(configs.size());
    for (size_t i = 0; i < configs.size(); ++i) {
        runs[i].renderer = std::make_unique<SceneRenderer>(device);
        runs[i].renderer->setScene(*configs[i].scene);
        runs[i].commands = device.createCommandList("frame");
    }
    for (uint32_t f = 0; f < frames + 2; ++f) // two warm-up frames upload and compile
        for (size_t i = 0; i < configs.size(); ++i) {
            Run& r = runs[i];
            const auto start = std::chrono::steady_clock::now();
            if (f) r.commands.reset();
            r.m.stats = r.renderer->render(r.commands, output, configs[i].view, configs[i].settings);
            device.submit(r.commands);
            device.waitIdle();
            if (f >= 2)
                r.times.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                        .count());
        }
    std::vector<Measurement> out;
    for (Run& r : runs) {
        r.m.frameMs = percentile(r.times, 0.5);
        out.push_back(r.m);
    }
    return out;
}

} // namespace

void runSkip(const Options& o) {
    const uint32_t frames = o.quick ? 3 : 30;
    const std::vector<double> fractions =
        o.quick ? std::vector<double>{0.5} : std::vector<double>{0.1, 0.5, 1.0};
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "skip.csv");
    csv << "case,backend,p,frame_ms,limit_ms,ratio,binds_per_frame,bytes_uploaded_per_frame\n";
    nlohmann::json rows = nlohmann::json::array();
    auto row = [&](const char* name, Backend backend, double p, const Measurement& m, double limitMs) {
        char line[256];
        std::snprintf(line, sizeof line, "%s,%s,%.2f,%.3f,%.3f,%.3f,%u,%llu\n", name, toString(backend), p,
                      m.frameMs, limitMs, m.frameMs / limitMs, m.stats.bindsIssued,
                      static_cast<unsigned long long>(m.stats.bytesUploaded));
        csv << line;
        std::printf(
            "facet-bench: skip %-15s %-6s p %.2f  %8.2f ms  limit %8.2f ms  ratio %.3f  drawn %5u of %5u  "
            "binds %u of %u  uploaded %llu B\n",
            name, toString(backend), p, m.frameMs, limitMs, m.frameMs / limitMs, m.stats.draws,
            m.stats.submitted, m.stats.bindsIssued, m.stats.bindsRequested,
            static_cast<unsigned long long>(m.stats.bytesUploaded));
        rows.push_back({{"case", name},
                        {"backend", toString(backend)},
                        {"p", p},
                        {"frame_ms", m.frameMs},
                        {"limit_ms", limitMs},
                        {"ratio", m.frameMs / limitMs},
                        {"draws", m.stats.draws},
                        {"culled", m.stats.culled},
                        {"binds_requested", m.stats.bindsRequested},
                        {"binds_issued", m.stats.bindsIssued},
                        {"bytes_uploaded", m.stats.bytesUploaded}});
    };
    const Scene everything = lattice(kGrid, false);
    for (Backend backend : o.backends) {
        DeviceDesc desc;
        desc.backend = backend;
        desc.validation = false;
        Device device = Device::create(desc);
        RenderSettings culling, noCulling;
        noCulling.frustumCulling = false;
        for (double p : fractions) {
            const auto columns = uint32_t(p * kGrid + 0.5);
            const View view = latticeView(columns);
            const Scene visible = lattice(columns, false);
            const std::vector<Measurement> m = measure(
                device,
                {{&visible, view, culling}, {&everything, view, culling}, {&everything, view, noCulling}},
                frames);
            row("cull", backend, p, m[1], m[0].frameMs);
            row("nocull", backend, p, m[2], m[0].frameMs);
        }
        // The same geometry with the leanest and the fullest material variant; the static scene's uploads.
        const uint32_t columns = o.quick ? 10 : 20;
        const View view = latticeView(columns);
        const Scene minimal = lattice(columns, false), full = lattice(columns, true);
        const std::vector<Measurement> m =
            measure(device, {{&minimal, view, culling}, {&full, view, culling}}, frames);
        row("minimal_variant", backend, 1.0, m[0], m[0].frameMs);
        row("full_variant", backend, 1.0, m[1], m[0].frameMs);
        row("static_upload", backend, 1.0, m[0], m[0].frameMs);
        // Half the materials transmissive against none: what a frame pays for the second forward pass, the
        // copy and mip chain of its HDR image and the transmissive shading, which frames without transmissive
        // surfaces in view skip.
        Scene glass = minimal;
        for (size_t i = 0; i < glass.materials.size(); i += 2) glass.materials[i].transmissionFactor = 1.0f;
        glass.touch();
        const std::vector<Measurement> t =
            measure(device, {{&minimal, view, culling}, {&glass, view, culling}}, frames);
        row("transmission", backend, 0.5, t[1], t[0].frameMs);
    }
    std::ofstream(o.out / "skip.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/skip.csv and skip.json\n", o.out.c_str());
}

} // namespace facet::bench
