// facet-particles: a compute shader moves N particles in a storage buffer and appends the living ones to a
// draw list; one indirect instanced draw, whose instance count the same dispatch wrote, renders them.
// `facet-particles --help` lists the options. Without --headless it opens a window when there is a display,
// and renders to a PNG otherwise. It prints the median GPU time of the compute and draw parts of a frame.
#include "command_line.hpp"
#include "facet/facet.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace {

struct Options {
    facet::Backend backend = facet::compiledBackends().front(); // OpenGL where it is built in
    uint32_t count = 100000;
    bool headless = false;
    std::string out = "facet-particles.png";
    int frames = 0; // windowed: stop after this many (0: no limit); headless: simulate this many (0: 120)
    double seconds = 0.0; // windowed: stop after this long (0: no limit)
    uint32_t width = 960, height = 540;
};

Options parse(int argc, char** argv) {
    Options o;
    facet::samples::CommandLine line(
        "facet-particles", "a compute shader moves particles in a storage buffer and one indirect draw "
                           "renders the living ones: a window when there is a display, else a PNG");
    line.backend(o.backend);
    line.count("--count", o.count, "particles");
    line.flag("--headless", o.headless, "render into a PNG even when there is a display");
    CLI::Option* out =
        line.text("--out", o.out, "FILE.png", "the PNG a headless run writes (implies --headless)");
    line.count("--frames", o.frames,
               "windowed: stop after N frames (0: no limit); headless: simulate N (0: 120)");
    line.real("--seconds", o.seconds, "windowed: stop after S seconds (0: no limit)");
    line.size(o.width, o.height, "window or image size");
    line.parse(argc, argv);
    if (o.count == 0) facet::fail(facet::ErrorCode::InvalidArgument, "--count must be at least 1");
    if (out->count() > 0) o.headless = true;
    if (!o.headless && !facet::Window::displayAvailable()) o.headless = true;
    return o;
}

constexpr uint32_t kWorkgroup = 256; // particles.glsl's local_size_x
constexpr uint32_t kParticleBytes = 32;
constexpr float kStep = 1.0f / 60.0f;

struct CameraConstants {
    glm::mat4 viewProjection;
    glm::vec2 pixelSize;
};

class Particles {
public:
    Particles(facet::Device& device, uint32_t count, facet::Format format) : count_(count) {
        const std::filesystem::path dir = facet::executableDir() / "shaders";
        const facet::Shader update = device.loadShader(dir / "particles.glsl");
        const facet::Shader initialize = device.loadShader(dir / "particles.glsl", {{"INITIALIZE"}});
        const facet::Shader draw = device.loadShader(dir / "particles_draw.glsl");
        update_ = device.createComputePipeline({&update, "particles: update"});
        initialize_ = device.createComputePipeline({&initialize, "particles: initialize"});
        facet::GraphicsPipelineDesc desc;
        desc.shader = &draw;
        desc.colorFormats = {format};
        desc.blend = {facet::BlendState::additive()};
        desc.name = "particles: draw";
        draw_ = device.createGraphicsPipeline(desc);
        particles_ =
            device.createBuffer({uint64_t(count) * kParticleBytes, facet::BufferUsage::Storage, "particles"});
        visible_ =
            device.createBuffer({uint64_t(count) * 4, facet::BufferUsage::Storage, "visible particles"});
        const facet::DrawIndirectCommand arguments{6, 0, 0, 0};
        arguments_ = device.createBuffer(
            {sizeof arguments,
             facet::BufferUsage::Storage | facet::BufferUsage::Indirect | facet::BufferUsage::TransferDst,
             "particle draw arguments"},
            &arguments);
        if (device.capabilities().timestamps) {
            computeTimer_ = device.createGpuTimer("particles: compute");
            drawTimer_ = device.createGpuTimer("particles: draw");
        }
        facet::CommandList commands = device.createCommandList("particles: initialize");
        commands.bindComputePipeline(initialize_);
        bindState(commands);
        commands.pushConstants(step(0.0f));
        commands.dispatch(groups());
        device.submit(commands);
    }

    void record(facet::CommandList& commands, facet::Texture& target, float time) {
        const bool timed = computeTimer_.valid();
        commands.pushDebugGroup("particles: simulate");
        if (timed) commands.beginTimer(computeTimer_);
        commands.fillBuffer(arguments_, offsetof(facet::DrawIndirectCommand, instanceCount), 4, 0);
        commands.bindComputePipeline(update_);
        bindState(commands);
        commands.pushConstants(step(time));
        commands.dispatch(groups());
        if (timed) commands.endTimer(computeTimer_);
        commands.popDebugGroup();

        facet::RenderPassDesc pass;
        pass.colors.push_back({.texture = &target, .clearColor = {0.01f, 0.01f, 0.02f, 1.0f}});
        pass.label = "particles: draw";
        commands.pushDebugGroup("particles: draw");
        if (timed) commands.beginTimer(drawTimer_);
        commands.beginRenderPass(pass);
        commands.bindPipeline(draw_);
        commands.bindStorageBuffer("state", particles_);
        commands.bindStorageBuffer("visible", visible_);
        commands.pushConstants(camera(target.width(), target.height()));
        commands.drawIndirect(arguments_);
        commands.endRenderPass();
        if (timed) commands.endTimer(drawTimer_);
        commands.popDebugGroup();
    }

    // After the frame's list was submitted: its GPU times, and how many particles it drew.
    void measure() {
        if (computeTimer_.valid()) {
            computeMs_.push_back(computeTimer_.elapsedMilliseconds());
            drawMs_.push_back(drawTimer_.elapsedMilliseconds());
        }
    }
    uint32_t visibleCount() const {
        const std::vector<std::byte> bytes =
            arguments_.read(offsetof(facet::DrawIndirectCommand, instanceCount), 4);
        uint32_t n = 0;
        std::memcpy(&n, bytes.data(), 4);
        return n;
    }
    void report(const char* backend, int frames) {
        auto median = [](std::vector<double> v) {
            if (v.empty()) return 0.0;
            std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
            return v[v.size() / 2];
        };
        std::printf("facet-particles: %s, %u particles, %d frames, %u drawn in the last\n", backend, count_,
                    frames, visibleCount());
        if (computeMs_.empty())
            std::printf("facet-particles: this device has no GPU timestamps; no compute/draw split\n");
        else
            std::printf("facet-particles: GPU time per frame (median): compute %.3f ms, draw %.3f ms\n",
                        median(computeMs_), median(drawMs_));
    }

private:
    uint32_t groups() const { return (count_ + kWorkgroup - 1) / kWorkgroup; }
    void bindState(facet::CommandList& commands) {
        commands.bindStorageBuffer("state", particles_);
        commands.bindStorageBuffer("draw", arguments_);
        commands.bindStorageBuffer("visible", visible_);
    }
    struct Step {
        uint32_t count;
        float dt;
        float time;
    };
    Step step(float time) const { return {count_, kStep, time}; }
    static CameraConstants camera(uint32_t width, uint32_t height) {
        const glm::mat4 view =
            glm::lookAt(glm::vec3(0, 2.0f, 6.5f), glm::vec3(0, 1.6f, 0), glm::vec3(0, 1, 0));
        const glm::mat4 projection =
            glm::perspective(glm::radians(55.0f), float(width) / float(height), 0.05f, 100.0f);
        return {projection * view, {2.0f / float(width), 2.0f / float(height)}};
    }

    uint32_t count_;
    facet::ComputePipeline update_, initialize_;
    facet::GraphicsPipeline draw_;
    facet::Buffer particles_, visible_, arguments_;
    facet::GpuTimer computeTimer_, drawTimer_;
    std::vector<double> computeMs_, drawMs_;
};

int runHeadless(const Options& o) {
    facet::DeviceDesc desc;
    desc.backend = o.backend;
    facet::Device device = facet::Device::create(desc);
    facet::Texture target =
        device.createTexture({.format = facet::Format::RGBA8_UNORM,
                              .width = o.width,
                              .height = o.height,
                              .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
                              .name = "particles target"});
    Particles particles(device, o.count, target.format());
    facet::CommandList commands = device.createCommandList("frame");
    const int frames = o.frames > 0 ? o.frames : 120;
    for (int frame = 0; frame < frames; ++frame) {
        if (frame) commands.reset();
        particles.record(commands, target, float(frame) * kStep);
        device.submit(commands);
        particles.measure();
    }
    facet::writePng(o.out, target.read());
    particles.report(facet::toString(o.backend), frames);
    std::printf("facet-particles: wrote %s\n", std::filesystem::absolute(o.out).string().c_str());
    return 0;
}

int runWindowed(const Options& o) {
    facet::Window window(
        {.backend = o.backend, .width = o.width, .height = o.height, .title = "facet-particles"});
    facet::DeviceDesc desc;
    desc.backend = o.backend;
    desc.window = window.handle();
    facet::Device device = facet::Device::create(desc);
    Particles particles(device, o.count, device.acquireSwapchainTexture().format());
    facet::CommandList commands = device.createCommandList("frame");
    int presented = 0;
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    while (!window.shouldClose() && (o.frames == 0 || presented < o.frames) &&
           (o.seconds == 0 || elapsed() < o.seconds)) {
        window.pollEvents();
        facet::Texture& target = device.acquireSwapchainTexture();
        if (presented) commands.reset();
        particles.record(commands, target, float(presented) * kStep);
        device.submit(commands);
        device.present();
        particles.measure();
        ++presented;
    }
    particles.report(facet::toString(o.backend), presented);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options options = parse(argc, argv);
        return options.headless ? runHeadless(options) : runWindowed(options);
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-particles: %s\n", e.what());
        return 1;
    }
}
