// Depth test, compare and write; blending and colour write masks.
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

std::vector<Vec3> quadAt(float x0, float y0, float x1, float y1, float z, uint32_t size) {
    std::vector<Vec3> out;
    for (const Vec2& v : pixelRect(x0, y0, x1, y1, size, size)) out.push_back({v.x, v.y, z});
    return out;
}

struct DepthScene {
    Shader shader;
    GraphicsPipeline pipeline;
    DepthScene(Context& ctx, DepthState depth) {
        shader = ctx.shader("solid.glsl");
        GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D());
        desc.depthFormat = Format::D32_FLOAT;
        desc.depth = depth;
        pipeline = ctx.device.createGraphicsPipeline(desc);
    }
    // Draws the quads in order into a colour target and a D32 depth buffer cleared to `clearDepth`.
    std::pair<TextureData, TextureData> draw(Context& ctx,
                                             const std::vector<std::pair<std::vector<Vec3>, Pixel>>& quads,
                                             float clearDepth = 1.0f) {
        Texture color = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8);
        Texture depth = ctx.renderTarget(Format::D32_FLOAT, 8, 8, 1, "depth");
        std::vector<Buffer> buffers;
        for (const auto& q : quads)
            buffers.push_back(ctx.vertexBuffer(q.first.data(), q.first.size() * sizeof(Vec3)));
        ctx.run([&](CommandList& cmd) {
            RenderPassDesc pass = colorPass(color, rgba(0, 0, 0, 1));
            pass.depth = {.texture = &depth, .clearDepth = clearDepth};
            cmd.beginRenderPass(pass);
            cmd.bindPipeline(pipeline);
            for (size_t i = 0; i < quads.size(); ++i) {
                cmd.bindVertexBuffer(0, buffers[i]);
                cmd.pushConstants(quads[i].second);
                cmd.draw(6);
            }
            cmd.endRenderPass();
        });
        return {color.read(), depth.read()};
    }
};

float depthAt(const TextureData& d, uint32_t x, uint32_t y) {
    float v;
    std::memcpy(&v, &d.bytes[(size_t(y) * d.width + x) * 4], 4);
    return v;
}

} // namespace

CONFORMANCE_CASE("the depth test keeps the nearer surface and writes its depth", "[depth]") {
    DepthScene scene(ctx, {.testEnable = true, .writeEnable = true, .compare = CompareOp::Less});
    // Left quad at 0.5 drawn first, then a full quad at 0.75 (behind) and a right quad at 0.25 (in front).
    const auto [color, depth] = scene.draw(ctx, {{quadAt(0, 0, 6, 8, 0.5f, 8), rgba(1, 0, 0)},
                                                 {quadAt(0, 0, 8, 8, 0.75f, 8), rgba(0, 1, 0)},
                                                 {quadAt(4, 0, 8, 8, 0.25f, 8), rgba(0, 0, 1)}});
    requireImage(
        color, [](uint32_t x, uint32_t) { return x >= 4 ? rgba(0, 0, 1) : rgba(1, 0, 0); }, 0.0f);
    for (uint32_t x = 0; x < 8; ++x) REQUIRE(depthAt(depth, x, 3) == (x >= 4 ? 0.25f : 0.5f));
}

CONFORMANCE_CASE("depth compare Greater and Always", "[depth]") {
    DepthScene greater(ctx, {.testEnable = true, .writeEnable = true, .compare = CompareOp::Greater});
    const auto [color, depth] = greater.draw(ctx,
                                             {{quadAt(0, 0, 8, 8, 0.5f, 8), rgba(1, 0, 0)},
                                              {quadAt(0, 0, 4, 8, 0.25f, 8), rgba(0, 1, 0)},
                                              {quadAt(4, 0, 8, 8, 0.75f, 8), rgba(0, 0, 1)}},
                                             0.0f);
    requireImage(
        color, [](uint32_t x, uint32_t) { return x >= 4 ? rgba(0, 0, 1) : rgba(1, 0, 0); }, 0.0f);
    DepthScene always(ctx, {.testEnable = true, .writeEnable = true, .compare = CompareOp::Always});
    const auto [last, lastDepth] = always.draw(
        ctx, {{quadAt(0, 0, 8, 8, 0.25f, 8), rgba(1, 0, 0)}, {quadAt(0, 0, 8, 8, 0.75f, 8), rgba(0, 1, 0)}});
    requireImage(last, everywhere(rgba(0, 1, 0)), 0.0f);
    REQUIRE(depthAt(lastDepth, 2, 2) == 0.75f);
}

CONFORMANCE_CASE("with depth writes off the depth buffer keeps its clear value", "[depth]") {
    DepthScene scene(ctx, {.testEnable = true, .writeEnable = false, .compare = CompareOp::Less});
    const auto [color, depth] = scene.draw(
        ctx, {{quadAt(0, 0, 8, 8, 0.5f, 8), rgba(1, 0, 0)}, {quadAt(0, 0, 8, 8, 0.75f, 8), rgba(0, 1, 0)}},
        0.9f);
    // Both pass against 0.9 because neither writes: the later one wins.
    requireImage(color, everywhere(rgba(0, 1, 0)), 0.0f);
    for (uint32_t y = 0; y < 8; ++y) REQUIRE(depthAt(depth, 1, y) == 0.9f);
}

namespace {

TextureData blendOnto(Context& ctx, BlendState blend, Pixel clear, Pixel source,
                      Format format = Format::RGBA8_UNORM) {
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipelineDesc desc = pipelineDesc(shader, {format}, positions3D());
    desc.blend = {blend};
    GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
    std::vector<Vec3> quad;
    for (const Vec2& v : kFullscreenQuad) quad.push_back({v.x, v.y, 0});
    Buffer vbo = ctx.vertexBuffer(quad.data(), quad.size() * sizeof(Vec3));
    Texture target = ctx.renderTarget(format, 4, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target, clear));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.pushConstants(source);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    return target.read();
}

} // namespace

CONFORMANCE_CASE("alpha blending mixes source over destination", "[blend]") {
    const TextureData image =
        blendOnto(ctx, BlendState::alpha(), rgba(0, 0, 1, 1), rgba(1, 0, 0, 0.25f), Format::RGBA32_FLOAT);
    // colour: src * 0.25 + dst * 0.75; alpha: 0.25 + 1 * 0.75.
    requireImage(image, everywhere(rgba(0.25f, 0, 0.75f, 1.0f)), 1e-6f);
}

CONFORMANCE_CASE("additive, subtractive and min/max blending", "[blend]") {
    requireImage(blendOnto(ctx, BlendState::additive(), rgba(0.25f, 0.5f, 0, 0.5f),
                           rgba(0.5f, 0.25f, 0.125f, 0.25f), Format::RGBA32_FLOAT),
                 everywhere(rgba(0.75f, 0.75f, 0.125f, 0.75f)), 1e-6f);
    BlendState subtract = BlendState::additive();
    subtract.colorOp = BlendOp::ReverseSubtract; // dst - src
    requireImage(blendOnto(ctx, subtract, rgba(0.75f, 0.5f, 0.25f, 1), rgba(0.25f, 0.25f, 0.25f, 0),
                           Format::RGBA32_FLOAT),
                 everywhere(rgba(0.5f, 0.25f, 0.0f, 1)), 1e-6f);
    BlendState minimum = BlendState::additive();
    minimum.colorOp = BlendOp::Min;
    minimum.alphaOp = BlendOp::Max;
    requireImage(blendOnto(ctx, minimum, rgba(0.75f, 0.25f, 0.5f, 0.5f), rgba(0.25f, 0.5f, 0.5f, 0.25f),
                           Format::RGBA32_FLOAT),
                 everywhere(rgba(0.25f, 0.25f, 0.5f, 0.5f)), 1e-6f);
}

CONFORMANCE_CASE("colour write masks keep the masked channels", "[blend][mask]") {
    BlendState mask;
    mask.writeMask = ColorMask::R | ColorMask::A;
    requireImage(blendOnto(ctx, mask, rgba(0.2f, 0.4f, 0.6f, 0.8f), rgba(1, 1, 1, 1)),
                 everywhere(rgba(1, 102 / 255.0f, 153 / 255.0f, 1)), 0.0f);
}
