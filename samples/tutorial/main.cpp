// facet-tutorial: a textured, lit, spinning cube, in a window or as a PNG, on either backend.
// docs/tutorial.md builds it step by step; every snippet there is cut from this file.
//   facet-tutorial [--backend opengl|vulkan] [--headless] [--out FILE.png] [--frames N]
#include "facet/facet.hpp"
#include "facet/window.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint16_t> indices;
};

// Six faces of four vertices each, so that every face has its own normal and texture coordinates. Each face
// spans `right` x `up` around its normal; right x up = normal keeps the triangles counter-clockwise seen
// from outside, Facet's front faces.
Mesh cube() {
    struct Face {
        glm::vec3 normal, right, up;
    };
    const Face faces[] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                          {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                          {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    const glm::vec2 corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    Mesh mesh;
    for (const Face& face : faces) {
        const auto first = static_cast<uint16_t>(mesh.vertices.size());
        for (const glm::vec2 corner : corners) {
            const glm::vec3 position =
                face.normal + (2 * corner.x - 1) * face.right + (2 * corner.y - 1) * face.up;
            // v = 0 is the texture's top row: the image stands upright on every side face.
            mesh.vertices.push_back({position, face.normal, {corner.x, 1 - corner.y}});
        }
        for (const int i : {0, 1, 2, 0, 2, 3}) mesh.indices.push_back(static_cast<uint16_t>(first + i));
    }
    return mesh;
}

// An 8 x 8 checkerboard of 16-pixel squares, orange and cream, in sRGB.
std::vector<uint8_t> checkerboard(uint32_t size) {
    std::vector<uint8_t> texels;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const bool dark = (x / 16 + y / 16) % 2 == 0;
            texels.insert(texels.end(), {uint8_t(dark ? 230 : 250), uint8_t(dark ? 110 : 240),
                                         uint8_t(dark ? 30 : 215), 255});
        }
    return texels;
}

// The Camera block of cube.glsl, laid out as std140 lays it out.
struct Camera {
    glm::mat4 viewProjection;
    glm::vec4 lightDirection;
};

// Facet's clip space has +y up and depth from 0 to 1 on both backends: glm's right-handed, zero-to-one
// projection.
Camera camera(uint32_t width, uint32_t height) {
    const glm::mat4 projection =
        glm::perspectiveRH_ZO(glm::radians(45.0f), float(width) / float(height), 0.1f, 100.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 2.5f, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    return {projection * view, glm::vec4(glm::normalize(glm::vec3(0.4f, 1.0f, 0.7f)), 0)};
}

// The model matrix at `seconds`: half a turn every 4 seconds about a tilted axis.
glm::mat4 spin(double seconds) {
    const float angle = float(seconds) * glm::radians(45.0f);
    return glm::rotate(glm::mat4(1), angle, glm::normalize(glm::vec3(0.3f, 1, 0.1f)));
}

// The background, linear like every colour the shader computes.
constexpr glm::vec3 kBackground{0.05f, 0.06f, 0.08f};

float encodeSrgb(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
}

// Everything that draws the cube: made once, used every frame.
class CubeRenderer {
public:
    CubeRenderer(facet::Device& device, facet::Format colorFormat, facet::Format depthFormat) {
        const Mesh mesh = cube();
        vertices_ = device.createBuffer(
            {mesh.vertices.size() * sizeof(Vertex), facet::BufferUsage::Vertex, "cube vertices"},
            mesh.vertices.data());
        indices_ = device.createBuffer(
            {mesh.indices.size() * sizeof(uint16_t), facet::BufferUsage::Index, "cube indices"},
            mesh.indices.data());
        indexCount_ = static_cast<uint32_t>(mesh.indices.size());
        camera_ = device.createBuffer({sizeof(Camera), facet::BufferUsage::Uniform, "camera"});

        // Level 0 from the CPU, the smaller levels filtered down on the GPU: sharp up close, no shimmer far
        // off.
        const uint32_t size = 128;
        albedo_ = device.createTexture({.format = facet::Format::RGBA8_SRGB,
                                        .width = size,
                                        .height = size,
                                        .mipLevels = facet::fullMipCount(size, size),
                                        .name = "checkerboard"});
        const std::vector<uint8_t> texels = checkerboard(size);
        albedo_.upload(texels.data(), texels.size());
        facet::CommandList mips = device.createCommandList("checkerboard mips");
        mips.generateMips(albedo_);
        device.submit(mips);
        sampler_ = device.createSampler({.name = "checkerboard sampler"});

        // A target that does not encode sRGB itself (the swapchain's) gets encoded colours: the shader's
        // ENCODE_SRGB variant, and the clear colour encoded here.
        std::vector<facet::ShaderDefine> variant;
        background_ = kBackground;
        if (!facet::formatInfo(colorFormat).isSrgb) {
            variant.push_back({"ENCODE_SRGB"});
            background_ = {encodeSrgb(kBackground.r), encodeSrgb(kBackground.g), encodeSrgb(kBackground.b)};
        }
        shader_ = device.loadShader(facet::executableDir() / "shaders" / "cube.glsl", variant);
        facet::GraphicsPipelineDesc pipeline;
        pipeline.shader = &shader_;
        pipeline.vertexLayout.buffers = {{sizeof(Vertex), false}};
        pipeline.vertexLayout.attributes = {{0, 0, facet::VertexFormat::Float3, offsetof(Vertex, position)},
                                            {1, 0, facet::VertexFormat::Float3, offsetof(Vertex, normal)},
                                            {2, 0, facet::VertexFormat::Float2, offsetof(Vertex, uv)}};
        pipeline.cullMode = facet::CullMode::Back;
        pipeline.depth = {.testEnable = true, .writeEnable = true};
        pipeline.colorFormats = {colorFormat};
        pipeline.depthFormat = depthFormat;
        pipeline.name = "cube";
        pipeline_ = device.createGraphicsPipeline(pipeline);
    }

    // Call when the target's size changes: the projection follows its aspect.
    void resize(uint32_t width, uint32_t height) {
        const Camera values = camera(width, height);
        camera_.upload(&values, sizeof values);
    }

    void record(facet::CommandList& commands, facet::Texture& target, facet::Texture& depth, double seconds) {
        facet::RenderPassDesc pass;
        pass.colors.push_back(
            {.texture = &target, .clearColor = {background_.r, background_.g, background_.b, 1}});
        pass.depth = {.texture = &depth, .clearDepth = 1};
        pass.label = "cube";
        commands.beginRenderPass(pass);
        commands.bindPipeline(pipeline_);
        commands.bindUniformBuffer("Camera", camera_);
        commands.bindTexture("albedo", albedo_, sampler_);
        commands.pushConstants(spin(seconds));
        commands.bindVertexBuffer(0, vertices_);
        commands.bindIndexBuffer(indices_, facet::IndexType::UInt16);
        commands.drawIndexed(indexCount_);
        commands.endRenderPass();
    }

private:
    facet::Buffer vertices_, indices_, camera_;
    uint32_t indexCount_ = 0;
    facet::Texture albedo_;
    facet::Sampler sampler_;
    facet::Shader shader_;
    facet::GraphicsPipeline pipeline_;
    glm::vec3 background_;
};

facet::Texture depthBuffer(facet::Device& device, uint32_t width, uint32_t height) {
    return device.createTexture({.format = facet::Format::D32_FLOAT,
                                 .width = width,
                                 .height = height,
                                 .usage = facet::TextureUsage::RenderTarget,
                                 .name = "depth"});
}

// Renders one frame at 1.5 seconds into a texture and writes it to `out`.
void renderPng(facet::Backend backend, const std::string& out) {
    facet::Device device = facet::Device::create({.backend = backend});
    const uint32_t width = 640, height = 480;
    facet::Texture image =
        device.createTexture({.format = facet::Format::RGBA8_SRGB,
                              .width = width,
                              .height = height,
                              .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
                              .name = "image"});
    facet::Texture depth = depthBuffer(device, width, height);
    CubeRenderer cube(device, image.format(), depth.format());
    cube.resize(width, height);

    facet::CommandList commands = device.createCommandList("frame");
    cube.record(commands, image, depth, 1.5);
    device.submit(commands);
    facet::writePng(out, image.read());
    std::printf("facet-tutorial: %s drew the cube into %s\n", facet::toString(backend), out.c_str());
}

// Spins the cube in a window until it is closed (or `frames` frames, when not 0).
void runWindow(facet::Backend backend, int frames) {
    facet::Window window({.backend = backend, .width = 800, .height = 600, .title = "facet-tutorial"});
    facet::Device device = facet::Device::create({.backend = backend, .window = window.handle()});
    facet::Texture* target = &device.acquireSwapchainTexture();
    facet::Texture depth = depthBuffer(device, target->width(), target->height());
    CubeRenderer cube(device, target->format(), depth.format());
    cube.resize(target->width(), target->height());

    facet::CommandList commands = device.createCommandList("frame");
    const auto start = std::chrono::steady_clock::now();
    int presented = 0;
    while (!window.shouldClose() && (frames == 0 || presented < frames)) {
        window.pollEvents();
        if (presented > 0) target = &device.acquireSwapchainTexture();
        if (target->width() != depth.width() || target->height() != depth.height()) {
            depth = depthBuffer(device, target->width(), target->height());
            cube.resize(target->width(), target->height());
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        commands.reset();
        cube.record(commands, *target, depth, seconds);
        device.submit(commands);
        device.present();
        ++presented;
    }
    std::printf("facet-tutorial: %s presented %d frames\n", facet::toString(backend), presented);
}

} // namespace

int main(int argc, char** argv) {
    facet::Backend backend = facet::compiledBackends().back(); // Vulkan where it is built in
    bool headless = !facet::Window::displayAvailable();
    std::string out = "facet-tutorial.png";
    int frames = 0;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            const bool hasValue = i + 1 < argc;
            if (arg == "--backend" && hasValue) {
                backend = facet::parseBackend(argv[++i]);
            } else if (arg == "--headless") {
                headless = true;
            } else if (arg == "--out" && hasValue) {
                out = argv[++i];
                headless = true;
            } else if (arg == "--frames" && hasValue && std::sscanf(argv[i + 1], "%d", &frames) == 1 &&
                       frames >= 0) {
                ++i;
            } else {
                const bool help = arg == "--help" || arg == "-h";
                std::fprintf(help ? stdout : stderr,
                             "usage: facet-tutorial [--backend opengl|vulkan] [--headless] [--out FILE.png] "
                             "[--frames N]\n");
                return help ? 0 : 2;
            }
        }
        if (headless)
            renderPng(backend, out);
        else
            runWindow(backend, frames);
        return 0;
    } catch (const facet::Error& error) {
        std::fprintf(stderr, "facet-tutorial: %s\n", error.what());
        return 1;
    }
}
