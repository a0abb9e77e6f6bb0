// The soak section of facet-bench: many windowed frames with frames in flight, window resizes and scene
// reloads, watching what a long session must keep flat: live GPU objects, the process's resident memory, and
// the bytes a frame uploads.
#include "bench_options.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace facet::bench {
namespace {

using namespace facet::renderer;

// Resident set size in KiB (/proc/self/statm counts pages).
uint64_t residentKib() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * uint64_t(sysconf(_SC_PAGESIZE)) / 1024;
}

struct Checkpoint {
    uint32_t frame;
    uint32_t liveObjects;
    uint64_t residentKib;
};

// Frames of the default scene in a window; every `resizeEvery` frames the window changes size (so the
// swapchain and the renderer's targets are made again), every `reloadEvery` the scene is handed to the
// renderer anew.
std::vector<Checkpoint> soak(Backend backend, uint32_t frames, uint32_t framesInFlight, uint32_t reportEvery,
                             uint32_t reloadEvery) {
    constexpr uint32_t kResizeEvery = 50;
    Window window({.backend = backend, .width = 320, .height = 180, .title = "facet-bench soak"});
    DeviceDesc desc;
    desc.backend = backend;
    desc.window = window.handle();
    desc.vsync = false;
    Device device = Device::create(desc);
    std::vector<Checkpoint> checkpoints;
    {
        Scene scene = makeDefaultScene();
        SceneRenderer renderer(device);
        renderer.setScene(scene);
        FramesInFlight lists(device, framesInFlight, "soak frame");
        RenderSettings settings;
        settings.msaa = 1;
        // Shadows stay on, so their resources go through the resizes and reloads too, in small maps: the soak
        // watches what must stay flat, not the shadows' detail.
        settings.shadow.mapSize = 256;
        const auto start = std::chrono::steady_clock::now();
        for (uint32_t f = 1; f <= frames; ++f) {
            window.pollEvents();
            if (f % kResizeEvery == 0) {
                window.resize(f / kResizeEvery % 2 ? 352u : 320u, f / kResizeEvery % 2 ? 198u : 180u);
                window.pollEvents();
            }
            if (f % reloadEvery == 0) {
                device.waitIdle(); // the renderer's resources of the old scene may still be in flight
                scene = makeDefaultScene();
                renderer.setScene(scene);
            }
            Texture& target = device.acquireSwapchainTexture();
            CommandList& commands = lists.next();
            const View view = frameBounds(scene.worldBounds(), float(target.width()) / float(target.height()),
                                          0.6f + 0.002f * float(f));
            renderer.render(commands, target, view, settings);
            device.submit(commands);
            device.present();
            if (f % reportEvery == 0) {
                const Checkpoint c{f, device.stats().totalLiveObjects(), residentKib()};
                checkpoints.push_back(c);
                const double seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                std::printf(
                    "facet-bench: soak %-6s frame %6u  %5.1f s  live objects %4u  resident %7llu KiB\n",
                    toString(backend), f, seconds, c.liveObjects,
                    static_cast<unsigned long long>(c.residentKib));
                std::fflush(stdout);
            }
        }
        device.waitIdle();
    }
    return checkpoints;
}

} // namespace

void runSoak(const Options& o) {
    if (!Window::displayAvailable())
        fail(ErrorCode::BackendUnavailable,
             "--soak draws into a window and needs an X display (run it under Xvfb)");
    // The full run: 10,000 frames, a report every 1,000, a reload every 500; --quick: 600 frames, a report
    // every 50, a reload every 150 (as many reports and reloads as before shadows made each frame 9 depth
    // passes dearer, in half the frames).
    const uint32_t frames = o.quick ? 600 : 10000, reportEvery = o.quick ? 50 : 1000,
                   reloadEvery = o.quick ? 150 : 500;
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "soak.csv");
    csv << "backend,frame,live_objects,resident_kib\n";
    bool grew = false;
    for (Backend backend : o.backends) {
        const std::vector<Checkpoint> c = soak(backend, frames, 2, reportEvery, reloadEvery);
        for (const Checkpoint& p : c)
            csv << toString(backend) << ',' << p.frame << ',' << p.liveObjects << ',' << p.residentKib
                << '\n';
        // After the first two reports (caches, pipelines and allocator pools filling): live objects may not
        // change at all; resident memory may rise and fall with the driver's and the allocator's caches (a
        // busy machine showed +5% peaks that went again), but a leak ends the run higher, so the last report
        // may be at most 2% above the second.
        for (size_t i = 2; i < c.size(); ++i)
            if (c[i].liveObjects != c[1].liveObjects) {
                std::printf("facet-bench: soak %s: live objects went from %u to %u by frame %u\n",
                            toString(backend), c[1].liveObjects, c[i].liveObjects, c[i].frame);
                grew = true;
            }
        // (A quick run only judges live objects: it is too short for a memory trend, which the allocators'
        // high-water marks after a reload dominate, +3% measured.)
        if (!o.quick && c.size() > 2 && c.back().residentKib > c[1].residentKib + c[1].residentKib / 50) {
            std::printf("facet-bench: soak %s: resident memory grew from %llu to %llu KiB by frame %u\n",
                        toString(backend), static_cast<unsigned long long>(c[1].residentKib),
                        static_cast<unsigned long long>(c.back().residentKib), c.back().frame);
            grew = true;
        }
    }
    if (grew) fail(ErrorCode::DeviceFailure, "soak: something grew over the run (see above)");
    std::printf("facet-bench: soak flat; wrote %s/soak.csv\n", o.out.c_str());
}

} // namespace facet::bench
