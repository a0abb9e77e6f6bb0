// A frame of an unchanged scene allocates no memory, neither in the renderer nor in the RHI below it: every
// operator new of this test program is counted while a frame records, submits and completes.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "test_context.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <execinfo.h>
#include <new>
#include <unistd.h>

namespace {

std::atomic<bool> counting{false};
std::atomic<uint64_t> allocations{0};

void* allocate(std::size_t size, std::size_t alignment) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
        if (std::getenv("TRACE")) {
            counting = false;
            void* b[12];
            int n = backtrace(b, 12);
            backtrace_symbols_fd(b, n, 2);
            write(2, "----\n", 5);
            counting = true;
        }
    }
    void* p = alignment > alignof(std::max_align_t)
                  ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                  : std::malloc(size ? size : 1);
    if (!p) throw std::bad_alloc();
    return p;
}

} // namespace

// The replaceable global allocation functions, for this test program only.
void* operator new(std::size_t size) {
    return allocate(size, 0);
}
void* operator new[](std::size_t size) {
    return allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
    return allocate(size, std::size_t(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
    return allocate(size, std::size_t(alignment));
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

using namespace facet;
using namespace facet::renderer;

TEST_CASE("a frame of an unchanged scene allocates nothing, in the renderer or the RHI",
          "[renderer-gpu][allocations]") {
    const Scene scene = makeDefaultScene();
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (const bool instancing : {false, true}) {
            INFO(toString(backend) << (instancing ? ", instanced" : ", one draw per instance"));
            DeviceDesc desc = test::testDeviceDesc();
            desc.backend = backend;
            // The Vulkan validation layer allocates on every call it checks; what is counted here is Facet's.
            desc.validation = false;
            Device device = Device::create(desc);
            SceneRenderer renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
            renderer.setScene(scene);
            Texture output = device.createTexture({.format = Format::RGBA8_SRGB,
                                                   .width = 64,
                                                   .height = 64,
                                                   .usage = TextureUsage::RenderTarget,
                                                   .name = "output"});
            RenderSettings settings;
            settings.instancing = instancing;
            const View view = frameBounds(scene.worldBounds(), 1.0f);
            CommandList commands = device.createCommandList("frame");
            uint64_t perFrame[4] = {};
            for (int f = 0; f < 6; ++f) {
                if (f) commands.reset();
                allocations = 0;
                counting = f >= 2; // the first frames make pipelines and fill caches
                renderer.render(commands, output, view, settings);
                device.submit(commands);
                device.waitIdle();
                counting = false;
                if (f >= 2) perFrame[f - 2] = allocations;
            }
            std::printf("%s%s: allocations per frame %llu %llu %llu %llu\n", toString(backend),
                        instancing ? " instanced" : "", (unsigned long long)perFrame[0],
                        (unsigned long long)perFrame[1], (unsigned long long)perFrame[2],
                        (unsigned long long)perFrame[3]);
            for (uint64_t n : perFrame) CHECK(n == 0);
        }
}
