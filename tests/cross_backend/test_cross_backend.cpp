// The same small scenes rendered on OpenGL and on Vulkan in one process. Scenes whose every pixel the APIs
// define exactly must come out identical; for the others the maximum and mean absolute differences are
// printed and must stay within 1/255 on pixels that no primitive edge touches.
#include "facet/facet.hpp"
#include "image_compare.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>

using namespace facet;
using namespace facet::test;

namespace {

constexpr uint32_t kSize = 48;

struct Vec2 {
    float x, y;
};

struct Edge {
    Vec2 a, b; // in pixels, row 0 at the top
};

Vec2 toNdc(Vec2 p) {
    return {ndcX(p.x, kSize), ndcY(p.y, kSize)};
}

// True when the segment comes within a pixel's half-diagonal of its centre: the pixel touches that edge.
bool touches(const Edge& e, uint32_t x, uint32_t y) {
    const double px = x + 0.5, py = y + 0.5, dx = e.b.x - e.a.x, dy = e.b.y - e.a.y;
    const double t = std::clamp(((px - e.a.x) * dx + (py - e.a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double ex = e.a.x + t * dx - px, ey = e.a.y + t * dy - py;
    return std::sqrt(ex * ex + ey * ey) <= 0.75;
}

struct Scene {
    std::string name;
    bool exact;              // every pixel is defined by the APIs
    std::vector<Edge> edges; // pixels touching these are left out of the tolerance check
    std::function<TextureData(Device&)> render;
};

struct ColoredVertex {
    Vec2 position;
    float color[4];
};

VertexLayout coloredLayout() {
    return {{{sizeof(ColoredVertex), false}},
            {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float4, 8}}};
}

Texture target(Device& device, Format format, uint32_t samples = 1, const std::string& name = "scene") {
    return device.createTexture({.format = format,
                                 .width = kSize,
                                 .height = kSize,
                                 .samples = samples,
                                 .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                 .name = name});
}

Shader load(Device& device, const std::string& file, const std::vector<ShaderDefine>& defines = {}) {
    return device.loadShader(std::string(FACET_TEST_SHADER_DIR) + "/" + file, defines);
}

// Triangles given in pixels, each with its own colour, drawn with `blend` (and 4x MSAA when asked).
TextureData drawTriangles(Device& device, const std::vector<std::pair<std::array<Vec2, 3>, Pixel>>& triangles,
                          BlendState blend, uint32_t samples, bool gradient) {
    Shader shader = load(device, "vertex_color.glsl");
    GraphicsPipelineDesc desc;
    desc.shader = &shader;
    desc.vertexLayout = coloredLayout();
    desc.colorFormats = {Format::RGBA8_UNORM};
    desc.blend = {blend};
    desc.samples = samples;
    desc.name = "triangles";
    GraphicsPipeline pipeline = device.createGraphicsPipeline(desc);
    std::vector<ColoredVertex> vertices;
    for (const auto& [corners, color] : triangles)
        for (int i = 0; i < 3; ++i) {
            ColoredVertex v{toNdc(corners[i]), {color[0], color[1], color[2], color[3]}};
            if (gradient) v.color[i % 3] = 1.0f; // interpolated colours: not exact by spec
            vertices.push_back(v);
        }
    Buffer vbo = device.createBuffer(
        {vertices.size() * sizeof(ColoredVertex), BufferUsage::Vertex, "vertices"}, vertices.data());
    Texture color = target(device, Format::RGBA8_UNORM, samples, "colour");
    Texture resolved = samples > 1 ? target(device, Format::RGBA8_UNORM, 1, "resolved") : Texture();
    CommandList cmd = device.createCommandList();
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &color,
                           .clearColor = {0.1f, 0.1f, 0.1f, 1},
                           .resolveTarget = samples > 1 ? &resolved : nullptr});
    cmd.beginRenderPass(pass);
    cmd.bindPipeline(pipeline);
    cmd.bindVertexBuffer(0, vbo);
    cmd.draw(static_cast<uint32_t>(vertices.size()));
    cmd.endRenderPass();
    device.submit(cmd);
    return samples > 1 ? resolved.read() : color.read();
}

std::vector<Edge> edgesOf(const std::vector<std::pair<std::array<Vec2, 3>, Pixel>>& triangles) {
    std::vector<Edge> edges;
    for (const auto& [c, color] : triangles)
        for (int i = 0; i < 3; ++i) edges.push_back({c[i], c[(i + 1) % 3]});
    return edges;
}

const std::vector<std::pair<std::array<Vec2, 3>, Pixel>> kFlat = {
    {{{{3.3f, 4.1f}, {40.6f, 9.2f}, {12.1f, 44.7f}}}, {0.9f, 0.2f, 0.1f, 1}},
    {{{{30.2f, 20.3f}, {46.7f, 45.6f}, {20.9f, 40.1f}}}, {0.1f, 0.6f, 0.9f, 1}},
};
const std::vector<std::pair<std::array<Vec2, 3>, Pixel>> kBlended = {
    {{{{2.2f, 2.3f}, {44.1f, 6.4f}, {10.3f, 40.2f}}}, {1, 0, 0, 0.6f}},
    {{{{8.4f, 12.1f}, {46.2f, 20.6f}, {20.3f, 46.1f}}}, {0, 0, 1, 0.5f}},
    {{{{40.1f, 3.2f}, {44.3f, 44.8f}, {3.1f, 30.6f}}}, {0, 1, 0, 0.3f}},
};

TextureData texturedQuad(Device& device) {
    // A 64x64 checker with generated mips, minified onto 48x48 with trilinear filtering.
    std::vector<uint8_t> texels(64 * 64 * 4);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            for (uint32_t c = 0; c < 4; ++c)
                texels[(y * 64 + x) * 4 + c] = c == 3 ? 255 : uint8_t(((x / 4 + y / 4) % 2) * 200 + c * 20);
    Texture texture =
        device.createTexture({.width = 64, .height = 64, .mipLevels = kAllMips, .name = "checker"});
    texture.upload(texels.data(), texels.size());
    Sampler sampler = device.createSampler({.wrapU = WrapMode::ClampToEdge, .wrapV = WrapMode::ClampToEdge});
    Shader shader = load(device, "textured.glsl");
    GraphicsPipelineDesc desc;
    desc.shader = &shader;
    desc.vertexLayout = {{{16, false}}, {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float2, 8}}};
    desc.colorFormats = {Format::RGBA8_UNORM};
    desc.name = "textured";
    GraphicsPipeline pipeline = device.createGraphicsPipeline(desc);
    const float quad[] = {-1, -1, 0, 1, 1, -1, 1, 1, 1, 1, 1, 0, -1, -1, 0, 1, 1, 1, 1, 0, -1, 1, 0, 0};
    Buffer vbo = device.createBuffer({sizeof quad, BufferUsage::Vertex, "quad"}, quad);
    Texture color = target(device, Format::RGBA8_UNORM);
    CommandList cmd = device.createCommandList();
    cmd.generateMips(texture);
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &color});
    cmd.beginRenderPass(pass);
    cmd.bindPipeline(pipeline);
    cmd.bindVertexBuffer(0, vbo);
    cmd.bindTexture("image", texture, sampler);
    cmd.draw(6);
    cmd.endRenderPass();
    device.submit(cmd);
    return color.read();
}

TextureData depthOverlap(Device& device) {
    // Two full-target quads whose depths cross at x = 24: the nearer one wins on each side.
    Shader shader = load(device, "solid.glsl");
    GraphicsPipelineDesc desc;
    desc.shader = &shader;
    desc.vertexLayout = {{{12, false}}, {{0, 0, VertexFormat::Float3, 0}}};
    desc.colorFormats = {Format::RGBA8_UNORM};
    desc.depthFormat = Format::D32_FLOAT;
    desc.depth = {.testEnable = true, .writeEnable = true, .compare = CompareOp::Less};
    desc.name = "depth";
    GraphicsPipeline pipeline = device.createGraphicsPipeline(desc);
    const float rising[] = {-1, -1, 0.1f, 1, -1, 0.9f, 1, 1, 0.9f, -1, -1, 0.1f, 1, 1, 0.9f, -1, 1, 0.1f};
    const float falling[] = {-1, -1, 0.9f, 1, -1, 0.1f, 1, 1, 0.1f, -1, -1, 0.9f, 1, 1, 0.1f, -1, 1, 0.9f};
    Buffer a = device.createBuffer({sizeof rising, BufferUsage::Vertex, "rising"}, rising);
    Buffer b = device.createBuffer({sizeof falling, BufferUsage::Vertex, "falling"}, falling);
    Texture color = target(device, Format::RGBA8_UNORM);
    Texture depth = target(device, Format::D32_FLOAT, 1, "depth");
    CommandList cmd = device.createCommandList();
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &color});
    pass.depth = {.texture = &depth};
    cmd.beginRenderPass(pass);
    cmd.bindPipeline(pipeline);
    cmd.bindVertexBuffer(0, a);
    cmd.pushConstants(Pixel{1, 0.5f, 0, 1});
    cmd.draw(6);
    cmd.bindVertexBuffer(0, b);
    cmd.pushConstants(Pixel{0, 0.5f, 1, 1});
    cmd.draw(6);
    cmd.endRenderPass();
    device.submit(cmd);
    return color.read();
}

std::vector<Scene> scenes() {
    return {
        {"flat triangles", true, {}, [](Device& d) { return drawTriangles(d, kFlat, {}, 1, false); }},
        {"interpolated triangle", false, edgesOf(kFlat),
         [](Device& d) { return drawTriangles(d, kFlat, {}, 1, true); }},
        {"textured quad with mips", false, {}, texturedQuad},
        {"blended triangles", false, edgesOf(kBlended),
         [](Device& d) { return drawTriangles(d, kBlended, BlendState::alpha(), 1, false); }},
        {"depth overlap", false, {{{24, 0}, {24, 48}}}, depthOverlap},
        {"4x MSAA edges", false, edgesOf(kFlat),
         [](Device& d) { return drawTriangles(d, kFlat, {}, 4, false); }},
    };
}

} // namespace

TEST_CASE("OpenGL and Vulkan render the same scenes alike", "[cross-backend]") {
    DeviceDesc glDesc = testDeviceDesc(), vkDesc = testDeviceDesc();
    glDesc.backend = Backend::OpenGL;
    vkDesc.backend = Backend::Vulkan;
    Device gl = Device::create(glDesc);
    Device vk = Device::create(vkDesc);
    for (const Scene& scene : scenes()) {
        INFO("scene: " << scene.name);
        const TextureData a = scene.render(gl), b = scene.render(vk);
        std::string file = scene.name;
        std::replace(file.begin(), file.end(), ' ', '-');
        const std::filesystem::path folder =
            std::filesystem::path(std::getenv("FACET_TEST_OUTPUT")) / "cross-backend";
        writePng(folder / (file + "-opengl.png"), a);
        writePng(folder / (file + "-vulkan.png"), b);
        const ImageRGBA32F ia = toRGBA32F(a), ib = toRGBA32F(b);
        double maxAll = 0, sumAll = 0, maxInterior = 0;
        uint32_t interior = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                double d = 0;
                for (int c = 0; c < 4; ++c)
                    d = std::max(d, double(std::fabs(ia.at(x, y)[c] - ib.at(x, y)[c])));
                maxAll = std::max(maxAll, d);
                sumAll += d;
                const bool onEdge = std::any_of(scene.edges.begin(), scene.edges.end(),
                                                [&](const Edge& e) { return touches(e, x, y); });
                if (!onEdge) maxInterior = std::max(maxInterior, d), ++interior;
            }
        std::printf("%-26s max |GL - VK| %.5f (%.2f/255), mean %.6f, off-edge max %.5f over %u pixels%s\n",
                    scene.name.c_str(), maxAll, maxAll * 255, sumAll / (kSize * kSize), maxInterior, interior,
                    scene.exact ? " [exact by spec]" : "");
        if (scene.exact) {
            requireImage(
                b, [&](uint32_t x, uint32_t y) { return ia.at(x, y); }, 0.0f);
        } else {
            // Where the maximum exceeds 1/255, the images land in the test output folder for a look.
            if (maxInterior > 1.0 / 255 + 1e-6)
                requireImage(
                    b, [&](uint32_t x, uint32_t y) { return ia.at(x, y); }, 1.0f / 255);
            CHECK(maxInterior <= 1.0 / 255 + 1e-6);
        }
    }
    CHECK(gl.stats().validationErrors + gl.stats().validationWarnings == 0);
    CHECK(vk.stats().validationErrors + vk.stats().validationWarnings == 0);
}
