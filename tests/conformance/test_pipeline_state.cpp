// Stencil tests, depth bias, depth clamp and alpha-to-coverage, checked against values computed from the
// specifications.
#include "conformance_helpers.hpp"

#include <cmath>
#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

// D24S8 texels read back as depth in the low 24 bits and stencil in the high 8.
uint32_t depthBits(const TextureData& data, uint32_t x, uint32_t y) {
    uint32_t v = 0;
    std::memcpy(&v, &data.bytes[(size_t(y) * data.width + x) * 4], 4);
    return v & 0xffffff;
}
uint32_t stencilBits(const TextureData& data, uint32_t x, uint32_t y) {
    uint32_t v = 0;
    std::memcpy(&v, &data.bytes[(size_t(y) * data.width + x) * 4], 4);
    return v >> 24;
}

GraphicsPipelineDesc depthPipeline(const Shader& shader, Format depthFormat, const std::string& name) {
    GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D(), name);
    desc.depthFormat = depthFormat;
    desc.depth = {.testEnable = true, .writeEnable = true, .compare = CompareOp::LessOrEqual};
    return desc;
}

RenderPassDesc depthPass(Texture& colour, Texture& depth) {
    RenderPassDesc pass = colorPass(colour);
    pass.depth = {.texture = &depth, .clearDepth = 1.0f, .clearStencil = 0};
    return pass;
}

std::vector<Vec3> rect3D(float x0, float y0, float x1, float y1, uint32_t size, float z) {
    std::vector<Vec3> out;
    for (const Vec2& p : pixelRect(x0, y0, x1, y1, size, size)) out.push_back({p.x, p.y, z});
    return out;
}

} // namespace

CONFORMANCE_CASE("stencil writes a pattern that masks a later draw", "[state][stencil]") {
    const Shader shader = ctx.shader("solid.glsl");
    GraphicsPipelineDesc mark = depthPipeline(shader, Format::D24_UNORM_S8_UINT, "mark");
    mark.depth = {};
    mark.stencil = {
        .enable = true, .front = {.pass = StencilOp::Replace}, .back = {.pass = StencilOp::Replace}};
    mark.blend = {BlendState{.writeMask = ColorMask::None}};
    GraphicsPipelineDesc masked = depthPipeline(shader, Format::D24_UNORM_S8_UINT, "masked");
    masked.depth = {};
    masked.stencil = {
        .enable = true, .front = {.compare = CompareOp::Equal}, .back = {.compare = CompareOp::Equal}};
    const GraphicsPipeline markPipeline = ctx.device.createGraphicsPipeline(mark);
    const GraphicsPipeline maskedPipeline = ctx.device.createGraphicsPipeline(masked);
    const std::vector<Vec3> square = rect3D(2, 2, 6, 6, 8, 0.5f), all = rect3D(0, 0, 8, 8, 8, 0.5f);
    Buffer squareBuffer = ctx.vertexBuffer(square.data(), square.size() * sizeof(Vec3), "square");
    Buffer allBuffer = ctx.vertexBuffer(all.data(), all.size() * sizeof(Vec3), "all");
    Texture colour = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8);
    Texture depth = ctx.renderTarget(Format::D24_UNORM_S8_UINT, 8, 8, 1, "depth-stencil");
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(depthPass(colour, depth));
        cmd.bindPipeline(markPipeline);
        cmd.setStencilReference(5);
        cmd.bindVertexBuffer(0, squareBuffer);
        cmd.pushConstants(rgba(1, 0, 0));
        cmd.draw(6);
        cmd.bindPipeline(maskedPipeline);
        cmd.bindVertexBuffer(0, allBuffer);
        cmd.pushConstants(rgba(0, 1, 0));
        cmd.draw(6); // reference still 5: the square only
        cmd.setStencilReference(0);
        cmd.pushConstants(rgba(0, 0, 1));
        cmd.draw(6); // reference 0: everything else
        REQUIRE_FACET_ERROR(cmd.setStencilReference(256), ErrorCode::InvalidArgument,
                            "stencil values are 8 bits");
        cmd.endRenderPass();
    });
    auto inside = [](uint32_t x, uint32_t y) { return x >= 2 && x < 6 && y >= 2 && y < 6; };
    requireImage(
        colour.read(), [&](uint32_t x, uint32_t y) { return inside(x, y) ? rgba(0, 1, 0) : rgba(0, 0, 1); },
        1.0f / 255);
    const TextureData stencil = depth.read();
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) REQUIRE(stencilBits(stencil, x, y) == (inside(x, y) ? 5u : 0u));
}

CONFORMANCE_CASE("depth bias moves depth by the constant and slope factors", "[state][depth]") {
    const Shader shader = ctx.shader("solid.glsl");
    constexpr uint32_t size = 16;
    // A plane from z 0.25 at the left edge to 0.75 at the right: dz/dx is 1/32 per pixel.
    const std::vector<Vec3> slope = {{-1, -1, 0.25f}, {1, -1, 0.75f}, {1, 1, 0.75f},
                                     {-1, -1, 0.25f}, {1, 1, 0.75f},  {-1, 1, 0.25f}};
    const std::vector<Vec3> flat = rect3D(0, 0, size, size, size, 0.5f);
    Buffer slopeBuffer = ctx.vertexBuffer(slope.data(), slope.size() * sizeof(Vec3), "slope");
    Buffer flatBuffer = ctx.vertexBuffer(flat.data(), flat.size() * sizeof(Vec3), "flat");
    auto render = [&](const DepthState& state, const Buffer& vertices) {
        GraphicsPipelineDesc desc = depthPipeline(shader, Format::D24_UNORM_S8_UINT, "biased");
        desc.depth.biasConstant = state.biasConstant;
        desc.depth.biasSlope = state.biasSlope;
        desc.depth.biasClamp = state.biasClamp;
        desc.depth.compare = CompareOp::Always;
        const GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
        Texture colour = ctx.renderTarget(Format::RGBA8_UNORM, size, size);
        Texture depth = ctx.renderTarget(Format::D24_UNORM_S8_UINT, size, size, 1, "depth");
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(depthPass(colour, depth));
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, vertices);
            cmd.pushConstants(rgba(1, 1, 1));
            cmd.draw(6);
            cmd.endRenderPass();
        });
        return depth.read();
    };
    constexpr double unit = 16777215.0; // D24: r = 2^-24, one step of the format
    const TextureData none = render({}, flatBuffer);
    const TextureData constant = render({.biasConstant = 256}, flatBuffer);
    const double base = depthBits(none, 8, 8), shifted = depthBits(constant, 8, 8);
    INFO("unbiased " << base << ", biased " << shifted);
    CHECK(std::abs(base - 0.5 * unit) <= 1);
    // r is the driver's: 2^-24 on most GPUs, 2^-23 on Mesa's llvmpipe and lavapipe (the reason
    // VK_EXT_depth_bias_control exists). Either way the shift is 256 of those units.
    CHECK((std::abs(shifted - base - 256) <= 3 || std::abs(shifted - base - 512) <= 3));

    const TextureData plain = render({}, slopeBuffer);
    const TextureData sloped = render({.biasSlope = 2}, slopeBuffer); // + 2 * 1/32
    for (uint32_t x : {2u, 8u, 13u}) {
        const double z = depthBits(plain, x, 8) / unit, biased = depthBits(sloped, x, 8) / unit;
        INFO("pixel " << x << ": " << z << " -> " << biased);
        CHECK(std::abs(z - (0.25 + 0.5 * (x + 0.5) / size)) < 1e-5);
        CHECK(std::abs(biased - z - 2.0 / 32) < 1e-4);
    }
    if (ctx.device.capabilities().depthBiasClamp) {
        const TextureData clamped = render({.biasSlope = 2, .biasClamp = 0.01f}, slopeBuffer);
        CHECK(std::abs(depthBits(clamped, 8, 8) / unit - depthBits(plain, 8, 8) / unit - 0.01) < 1e-4);
    }
}

CONFORMANCE_CASE("depth clamp keeps geometry beyond the far plane at the far depth", "[state][depth]") {
    const Shader shader = ctx.shader("solid.glsl");
    const std::vector<Vec3> far = rect3D(0, 0, 4, 4, 4, 1.5f);
    Buffer farBuffer = ctx.vertexBuffer(far.data(), far.size() * sizeof(Vec3), "beyond far");
    for (const bool clamp : {false, true}) {
        GraphicsPipelineDesc desc = depthPipeline(shader, Format::D32_FLOAT, clamp ? "clamped" : "clipped");
        desc.depth.clamp = clamp;
        if (clamp && !ctx.device.capabilities().depthClamp) {
            REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::Unsupported,
                                "depthClamp");
            continue;
        }
        const GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
        Texture colour = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
        Texture depth = ctx.renderTarget(Format::D32_FLOAT, 4, 4, 1, "depth");
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(depthPass(colour, depth));
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, farBuffer);
            cmd.pushConstants(rgba(1, 1, 1));
            cmd.draw(6);
            cmd.endRenderPass();
        });
        INFO(desc.name);
        requireImage(colour.read(), everywhere(clamp ? rgba(1, 1, 1) : rgba(0, 0, 0, 0)), 1.0f / 255);
        requireImage(depth.read(), everywhere(rgba(1, 0, 0, 1)), 1e-6f);
    }
}

CONFORMANCE_CASE("alpha-to-coverage covers samples in proportion to alpha", "[state][msaa]") {
    const Capabilities& caps = ctx.device.capabilities();
    if (!caps.supportsSampleCount(Format::RGBA8_UNORM, 4)) return;
    const Shader shader = ctx.shader("solid.glsl");
    const std::vector<Vec3> all = rect3D(0, 0, 8, 8, 8, 0.5f);
    Buffer allBuffer = ctx.vertexBuffer(all.data(), all.size() * sizeof(Vec3), "all");
    auto resolved = [&](bool alphaToCoverage) {
        GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D(), "a2c");
        desc.samples = 4;
        desc.alphaToCoverage = alphaToCoverage;
        const GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
        Texture msaa = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, 4, "msaa");
        Texture resolve = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, 1, "resolved");
        RenderPassDesc pass;
        pass.colors.push_back({.texture = &msaa, .resolveTarget = &resolve});
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(pass);
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, allBuffer);
            cmd.pushConstants(rgba(1, 1, 1, 0.5f));
            cmd.draw(6);
            cmd.endRenderPass();
        });
        const TextureData data = resolve.read();
        double sum = 0;
        for (uint32_t y = 0; y < 8; ++y)
            for (uint32_t x = 0; x < 8; ++x) sum += pixelAt(data, x, y)[0];
        return sum / 64;
    };
    CHECK(resolved(false) == 1.0);
    const double covered = resolved(true);
    INFO("mean red with alpha-to-coverage at alpha 0.5: " << covered);
    CHECK(covered > 0.3);
    CHECK(covered < 0.7);
    GraphicsPipelineDesc single = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D(), "single");
    single.alphaToCoverage = true;
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(single), ErrorCode::InvalidArgument,
                        "alphaToCoverage needs a multisampled pipeline");
    GraphicsPipelineDesc noStencil = depthPipeline(shader, Format::D32_FLOAT, "no stencil");
    noStencil.stencil.enable = true;
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(noStencil), ErrorCode::InvalidArgument,
                        "stencil.enable needs a depth format with stencil, not D32_FLOAT");
}
