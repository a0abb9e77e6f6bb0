// facet-triangle: the smallest program against Facet's RHI. `facet-triangle --help` lists the options.
// Without --headless it opens a window when there is a display, and renders to a PNG otherwise.
#include "command_line.hpp"
#include "facet/facet.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace {

struct Options {
    facet::Backend backend = facet::compiledBackends().front(); // OpenGL where it is built in
    bool headless = false;
    std::string out = "facet-triangle.png";
    int frames = 0;       // windowed: stop after this many frames (0: no limit)
    double seconds = 0.0; // windowed: stop after this long (0: no limit)
    int resizeAt = -1;
    uint32_t width = 640, height = 480;
};

Options parse(int argc, char** argv) {
    Options o;
    facet::samples::CommandLine line("facet-triangle",
                                     "the smallest program against Facet's RHI: a window when "
                                     "there is a display, else a PNG");
    line.backend(o.backend);
    line.flag("--headless", o.headless, "render into a PNG even when there is a display");
    CLI::Option* out =
        line.text("--out", o.out, "FILE.png", "the PNG a headless run writes (implies --headless)");
    line.count("--frames", o.frames, "windowed: stop after N frames (0: when the window closes)");
    line.real("--seconds", o.seconds, "windowed: stop after S seconds (0: when the window closes)");
    line.value<int>(
        "--resize-at", o.resizeAt, "N", "windowed: grow the window at frame N",
        [](const std::string& v) { return static_cast<int>(facet::samples::parseCount("--resize-at", v)); },
        "never");
    line.parse(argc, argv);
    if (out->count() > 0) o.headless = true;
    if (!o.headless && !facet::Window::displayAvailable()) o.headless = true;
    return o;
}

struct Vertex {
    float position[2];
    float color[3];
};

// NDC +y is up; the triangle points up, red at the top.
constexpr Vertex kTriangle[] = {
    {{0.0f, 0.6f}, {1.0f, 0.0f, 0.0f}},
    {{-0.6f, -0.6f}, {0.0f, 1.0f, 0.0f}},
    {{0.6f, -0.6f}, {0.0f, 0.0f, 1.0f}},
};

struct TriangleRenderer {
    facet::Buffer vertices;
    facet::Shader shader;
    facet::GraphicsPipeline pipeline;

    TriangleRenderer(facet::Device& device, facet::Format format) {
        vertices = device.createBuffer({sizeof kTriangle, facet::BufferUsage::Vertex, "triangle vertices"},
                                       kTriangle);
        shader = device.loadShader(facet::executableDir() / "shaders" / "triangle.glsl");
        facet::GraphicsPipelineDesc desc;
        desc.shader = &shader;
        desc.vertexLayout.buffers = {{sizeof(Vertex), false}};
        desc.vertexLayout.attributes = {{0, 0, facet::VertexFormat::Float2, 0},
                                        {1, 0, facet::VertexFormat::Float3, offsetof(Vertex, color)}};
        desc.colorFormats = {format};
        desc.name = "triangle";
        pipeline = device.createGraphicsPipeline(desc);
    }

    void record(facet::CommandList& commands, facet::Texture& target) {
        facet::RenderPassDesc pass;
        pass.colors.push_back({.texture = &target, .clearColor = {0.08f, 0.08f, 0.1f, 1.0f}});
        pass.label = "triangle";
        commands.beginRenderPass(pass);
        commands.bindPipeline(pipeline);
        commands.bindVertexBuffer(0, vertices);
        commands.draw(3);
        commands.endRenderPass();
    }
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
                              .name = "triangle target"});
    TriangleRenderer renderer(device, target.format());
    facet::CommandList commands = device.createCommandList("frame");
    renderer.record(commands, target);
    device.submit(commands);
    facet::writePng(o.out, target.read());
    std::printf("facet-triangle: %s rendered %ux%u to %s\n", facet::toString(o.backend), o.width, o.height,
                o.out.c_str());
    return 0;
}

int runWindowed(const Options& o) {
    facet::Window window(
        {.backend = o.backend, .width = o.width, .height = o.height, .title = "facet-triangle"});
    facet::DeviceDesc desc;
    desc.backend = o.backend;
    desc.window = window.handle();
    facet::Device device = facet::Device::create(desc);
    facet::Texture& first = device.acquireSwapchainTexture();
    TriangleRenderer renderer(device, first.format());
    facet::CommandList commands = device.createCommandList("frame");
    int presented = 0;
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    while (!window.shouldClose() && (o.frames == 0 || presented < o.frames) &&
           (o.seconds == 0 || elapsed() < o.seconds)) {
        window.pollEvents();
        if (presented == o.resizeAt) window.resize(o.width + 160, o.height + 120);
        facet::Texture& target = device.acquireSwapchainTexture();
        commands.reset();
        renderer.record(commands, target);
        device.submit(commands);
        device.present();
        ++presented;
    }
    std::printf("facet-triangle: %s presented %d frames\n", facet::toString(o.backend), presented);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options options = parse(argc, argv);
        return options.headless ? runHeadless(options) : runWindowed(options);
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-triangle: %s\n", e.what());
        return 1;
    }
}
