// Texture upload, sampling (filters, mip selection, wrap modes), mip generation, sRGB and array layers.
#include "conformance_helpers.hpp"

#include <cmath>

using namespace facet;
using namespace facet::test;

namespace {

struct TexturedVertex {
    Vec2 position;
    Vec2 uv;
};

float srgbDecode(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
float srgbEncode(float v) {
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// A quad over the whole target with uv (0,0) at the top-left and (uMax, vMax) at the bottom-right.
std::vector<TexturedVertex> texturedQuad(float uMax = 1, float vMax = 1) {
    const TexturedVertex tl{{-1, 1}, {0, 0}}, tr{{1, 1}, {uMax, 0}}, br{{1, -1}, {uMax, vMax}},
        bl{{-1, -1}, {0, vMax}};
    return {bl, br, tr, bl, tr, tl};
}

struct SamplingScene {
    Shader shader;
    GraphicsPipeline pipeline;
    Buffer quad;
    SamplingScene(Context& ctx, Format target, std::vector<ShaderDefine> defines, float uMax = 1,
                  float vMax = 1) {
        shader = ctx.shader("textured.glsl", defines);
        VertexLayout layout;
        layout.buffers = {{sizeof(TexturedVertex), false}};
        layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float2, 8}};
        pipeline = ctx.device.createGraphicsPipeline(pipelineDesc(shader, {target}, layout));
        const std::vector<TexturedVertex> vertices = texturedQuad(uMax, vMax);
        quad = ctx.vertexBuffer(vertices.data(), vertices.size() * sizeof(TexturedVertex));
    }
    TextureData render(Context& ctx, Texture& target, const Texture& texture, const Sampler& sampler,
                       float lod = 0, float layer = 0) {
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(colorPass(target));
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, quad);
            cmd.bindTexture("image", texture, sampler);
            const float constants[2] = {lod, layer};
            if (shader.reflection().pushConstants) cmd.pushConstants(constants, sizeof constants);
            cmd.draw(6);
            cmd.endRenderPass();
        });
        return target.read();
    }
};

std::vector<uint8_t> solidLevel(uint32_t w, uint32_t h, std::array<uint8_t, 4> c) {
    std::vector<uint8_t> texels(size_t(w) * h * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = c[i % 4];
    return texels;
}

SamplerDesc nearest(WrapMode wrap = WrapMode::ClampToEdge, MipFilter mip = MipFilter::None) {
    return {.minFilter = Filter::Nearest,
            .magFilter = Filter::Nearest,
            .mipFilter = mip,
            .wrapU = wrap,
            .wrapV = wrap,
            .wrapW = wrap};
}

const std::array<std::array<uint8_t, 4>, 5> kLevelColors = {
    {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {0, 255, 255, 255}}};

Texture mipTexture(Context& ctx) {
    Texture texture =
        ctx.device.createTexture({.width = 16, .height = 16, .mipLevels = kAllMips, .name = "mips"});
    REQUIRE(texture.desc().mipLevels == 5);
    for (uint32_t mip = 0; mip < 5; ++mip) {
        const std::vector<uint8_t> level =
            solidLevel(texture.width(mip), texture.height(mip), kLevelColors[mip]);
        texture.upload(level.data(), level.size(), mip);
    }
    return texture;
}

Pixel toPixel(const std::array<uint8_t, 4>& c) {
    return rgba(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
}

} // namespace

CONFORMANCE_CASE("nearest sampling returns texels exactly, row 0 at the top", "[texture][filter]") {
    std::vector<uint8_t> texels(4 * 4 * 4);
    for (size_t i = 0; i < 16; ++i) {
        texels[i * 4 + 0] = uint8_t(i * 16);
        texels[i * 4 + 1] = uint8_t(255 - i * 16);
        texels[i * 4 + 2] = uint8_t(i * 5);
        texels[i * 4 + 3] = 255;
    }
    Texture texture = ctx.device.createTexture({.width = 4, .height = 4, .name = "texels"});
    texture.upload(texels.data(), texels.size());
    Sampler sampler = ctx.device.createSampler(nearest());
    SamplingScene scene(ctx, Format::RGBA8_UNORM, {});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    requireImage(
        scene.render(ctx, target, texture, sampler),
        [&](uint32_t x, uint32_t y) {
            const size_t i = (y * 4 + x) * 4;
            return rgba(texels[i] / 255.0f, texels[i + 1] / 255.0f, texels[i + 2] / 255.0f, 1);
        },
        0.0f);
}

CONFORMANCE_CASE("linear sampling weights neighbouring texels", "[texture][filter]") {
    const uint8_t texels[] = {0, 0, 0, 255, 255, 0, 0, 255};
    Texture texture = ctx.device.createTexture({.width = 2, .height = 1, .name = "ramp"});
    texture.upload(texels, sizeof texels);
    Sampler sampler =
        ctx.device.createSampler({.mipFilter = MipFilter::None, .wrapU = WrapMode::ClampToEdge});
    SamplingScene scene(ctx, Format::RGBA32_FLOAT, {});
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 1);
    // Pixel centres sample u = 1/8, 3/8, 5/8, 7/8: between texel centres 1/4 and 3/4 that is 0, 1/4, 3/4, 1.
    const float expected[] = {0, 0.25f, 0.75f, 1};
    requireImage(
        scene.render(ctx, target, texture, sampler),
        [&](uint32_t x, uint32_t) { return rgba(expected[x], 0, 0, 1); }, 1.0f / 128);
}

CONFORMANCE_CASE("mip levels are selected by the screen-space footprint", "[texture][mip]") {
    Texture texture = mipTexture(ctx);
    Sampler sampler = ctx.device.createSampler(nearest(WrapMode::ClampToEdge, MipFilter::Nearest));
    SamplingScene scene(ctx, Format::RGBA8_UNORM, {});
    for (uint32_t size : {16u, 8u, 4u, 2u}) {
        const uint32_t level = static_cast<uint32_t>(std::log2(16 / size));
        INFO("a 16x16 texture over " << size << "x" << size << " pixels reads level " << level);
        Texture target = ctx.renderTarget(Format::RGBA8_UNORM, size, size);
        requireImage(scene.render(ctx, target, texture, sampler), everywhere(toPixel(kLevelColors[level])),
                     0.0f);
    }
}

CONFORMANCE_CASE("an explicit LOD reads each mip level", "[texture][mip]") {
    Texture texture = mipTexture(ctx);
    Sampler sampler = ctx.device.createSampler(nearest(WrapMode::ClampToEdge, MipFilter::Nearest));
    SamplingScene scene(ctx, Format::RGBA8_UNORM, {{"EXPLICIT_LOD"}});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    for (uint32_t level = 0; level < 5; ++level) {
        INFO("level " << level);
        requireImage(scene.render(ctx, target, texture, sampler, float(level)),
                     everywhere(toPixel(kLevelColors[level])), 0.0f);
    }
}

CONFORMANCE_CASE("generateMips averages each level into the next", "[texture][mip]") {
    std::vector<uint8_t> checker(4 * 4 * 4);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x)
            for (uint32_t c = 0; c < 4; ++c) checker[(y * 4 + x) * 4 + c] = ((x + y) % 2 || c == 3) ? 255 : 0;
    Texture texture =
        ctx.device.createTexture({.width = 4, .height = 4, .mipLevels = kAllMips, .name = "checker"});
    texture.upload(checker.data(), checker.size());
    ctx.run([&](CommandList& cmd) { cmd.generateMips(texture); });
    for (uint32_t mip = 1; mip < 3; ++mip) {
        INFO("level " << mip);
        const TextureData level = texture.read(mip);
        REQUIRE(level.width == 4u >> mip);
        requireImage(level, everywhere(rgba(0.5f, 0.5f, 0.5f, 1)), 1.0f / 255 + 1e-4f);
    }
}

CONFORMANCE_CASE("wrap modes repeat, mirror and clamp", "[texture][wrap]") {
    const uint8_t texels[] = {255, 0, 0, 255, 0, 255, 0, 255}; // red, green
    Texture texture = ctx.device.createTexture({.width = 2, .height = 1, .name = "red green"});
    texture.upload(texels, sizeof texels);
    SamplingScene scene(ctx, Format::RGBA8_UNORM, {}, 3.0f, 1.0f); // u runs from 0 to 3 across the target
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 12, 1);
    const Pixel red = rgba(1, 0, 0), green = rgba(0, 1, 0);
    for (WrapMode mode : {WrapMode::Repeat, WrapMode::MirroredRepeat, WrapMode::ClampToEdge}) {
        INFO("wrap mode " << int(mode));
        Sampler sampler = ctx.device.createSampler(nearest(mode));
        requireImage(
            scene.render(ctx, target, texture, sampler),
            [&](uint32_t x, uint32_t) {
                const float u = (float(x) + 0.5f) / 4.0f;
                float t = u;
                if (mode == WrapMode::Repeat) t = u - std::floor(u);
                if (mode == WrapMode::MirroredRepeat) {
                    t = std::fmod(u, 2.0f);
                    if (t > 1) t = 2 - t;
                }
                if (mode == WrapMode::ClampToEdge) t = std::min(u, 0.99f);
                return t < 0.5f ? red : green;
            },
            0.0f);
    }
}

CONFORMANCE_CASE("sRGB textures are decoded when sampled", "[texture][srgb]") {
    const uint8_t texel[] = {188, 128, 64, 200};
    Texture texture = ctx.device.createTexture({.format = Format::RGBA8_SRGB, .name = "srgb texel"});
    texture.upload(texel, sizeof texel);
    Sampler sampler = ctx.device.createSampler(nearest());
    SamplingScene scene(ctx, Format::RGBA32_FLOAT, {});
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 2, 2);
    // Alpha is linear in sRGB formats.
    const Pixel expected =
        rgba(srgbDecode(188 / 255.0f), srgbDecode(128 / 255.0f), srgbDecode(64 / 255.0f), 200 / 255.0f);
    requireImage(scene.render(ctx, target, texture, sampler), everywhere(expected), 2e-3f);
}

CONFORMANCE_CASE("sRGB targets encode on write", "[texture][srgb]") {
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_SRGB}, positions3D()));
    std::vector<Vec3> quad;
    for (const Vec2& v : kFullscreenQuad) quad.push_back({v.x, v.y, 0});
    Buffer vbo = ctx.vertexBuffer(quad.data(), quad.size() * sizeof(Vec3));
    Texture target = ctx.renderTarget(Format::RGBA8_SRGB, 4, 4);
    const Pixel linear = rgba(0.5f, 0.214f, 0.05f, 0.6f);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.pushConstants(linear);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    const Pixel stored = rgba(srgbEncode(linear[0]), srgbEncode(linear[1]), srgbEncode(linear[2]), linear[3]);
    requireImage(target.read(), everywhere(stored), 1.0f / 255 + 1e-4f);
}

CONFORMANCE_CASE("2D array layers are sampled and rendered individually", "[texture][array]") {
    Texture array = ctx.device.createTexture({.type = TextureType::Texture2DArray,
                                              .width = 2,
                                              .height = 2,
                                              .layers = 3,
                                              .usage = TextureUsage::Sampled | TextureUsage::RenderTarget |
                                                       TextureUsage::TransferSrc | TextureUsage::TransferDst,
                                              .name = "layers"});
    for (uint32_t layer = 0; layer < 3; ++layer) {
        const std::vector<uint8_t> texels = solidLevel(2, 2, kLevelColors[layer]);
        array.upload(texels.data(), texels.size(), 0, layer);
    }
    Sampler sampler = ctx.device.createSampler(nearest());
    SamplingScene scene(ctx, Format::RGBA8_UNORM, {{"ARRAY"}});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 2, 2);
    for (uint32_t layer = 0; layer < 3; ++layer) {
        INFO("sampling layer " << layer);
        requireImage(scene.render(ctx, target, array, sampler, 0, float(layer)),
                     everywhere(toPixel(kLevelColors[layer])), 0.0f);
    }
    // Clearing layer 1 as an attachment leaves layers 0 and 2 as uploaded.
    ctx.run([&](CommandList& cmd) {
        RenderPassDesc pass;
        pass.colors.push_back({.texture = &array, .layer = 1, .clearColor = {1, 1, 1, 1}});
        cmd.beginRenderPass(pass);
        cmd.endRenderPass();
    });
    requireImage(array.read(0, 0), everywhere(toPixel(kLevelColors[0])), 0.0f);
    requireImage(array.read(0, 1), everywhere(rgba(1, 1, 1, 1)), 0.0f);
    requireImage(array.read(0, 2), everywhere(toPixel(kLevelColors[2])), 0.0f);
}
