// Misuse of the RHI that the other cases do not already cover: resources destroyed while bound, resources
// of another device, depth textures where colour data is expected, and requests beyond the device.
#include "conformance_helpers.hpp"

using namespace facet;
using namespace facet::test;

namespace {

constexpr Vec3 kFullscreenQuad3D[6] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};

} // namespace

CONFORMANCE_CASE("a buffer or pipeline destroyed while bound is not drawn with", "[misuse][lifetime]") {
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad3D);
    const float white[4] = {1, 1, 1, 1};
    CommandList cmd = ctx.device.createCommandList("destroyed while bound");
    cmd.beginRenderPass(colorPass(target));
    cmd.bindPipeline(pipeline);
    cmd.bindVertexBuffer(0, quad);
    cmd.pushConstants(white, sizeof white);
    quad = Buffer();
    REQUIRE_FACET_ERROR(cmd.draw(6), ErrorCode::InvalidUsage,
                        "draw: the buffer at vertex slot 0 was destroyed after it was bound");
    pipeline = GraphicsPipeline();
    REQUIRE_FACET_ERROR(cmd.pushConstants(white, sizeof white), ErrorCode::InvalidUsage,
                        "pushConstants: the pipeline was destroyed after it was bound");
    REQUIRE_FACET_ERROR(cmd.draw(6), ErrorCode::InvalidUsage, "the pipeline was destroyed after it was bound");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
    requireImage(target.read(), everywhere(rgba(0, 0, 0, 0)), 0.0f);
}

CONFORMANCE_CASE("resources of another device are refused", "[misuse][lifetime]") {
    Device other = Device::create(testDeviceDesc());
    Buffer foreign = other.createBuffer({sizeof kFullscreenQuad3D, BufferUsage::Vertex, "foreign"},
                                        kFullscreenQuad3D);
    Texture foreignTexture = other.createTexture({.width = 4, .height = 4, .name = "foreign texture"});
    Buffer local = ctx.device.createBuffer({64, BufferUsage::TransferSrc | BufferUsage::TransferDst, "local"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("foreign");
    REQUIRE_FACET_ERROR(cmd.copyBuffer(foreign, 0, local, 0, 16), ErrorCode::InvalidUsage, "another device");
    REQUIRE_FACET_ERROR(cmd.copyTexture(foreignTexture, 0, 0, target, 0, 0), ErrorCode::InvalidUsage,
                        "another device");
    cmd.beginRenderPass(colorPass(target));
    REQUIRE_FACET_ERROR(cmd.bindVertexBuffer(0, foreign), ErrorCode::InvalidUsage, "another device");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("depth textures are refused where colour data is expected", "[misuse][depth]") {
    Texture depth = ctx.renderTarget(Format::D32_FLOAT, 4, 4, 1, "depth");
    Texture color = ctx.renderTarget(Format::R32_FLOAT, 4, 4, 1, "colour");
    Buffer buffer = ctx.device.createBuffer({64, BufferUsage::TransferSrc | BufferUsage::TransferDst, "bytes"});
    CommandList cmd = ctx.device.createCommandList("depth as colour");
    REQUIRE_FACET_ERROR(cmd.copyTextureToBuffer(depth, 0, 0, buffer, 0), ErrorCode::Unsupported,
                        "only single-sampled colour textures can be copied to buffers");
    REQUIRE_FACET_ERROR(cmd.copyBufferToTexture(buffer, 0, depth), ErrorCode::Unsupported,
                        "only single-sampled colour textures can be filled from buffers");
    REQUIRE_FACET_ERROR(cmd.copyTexture(depth, 0, 0, color, 0, 0), ErrorCode::InvalidArgument,
                        "formats, sample counts and level sizes must match");
    REQUIRE_FACET_ERROR(cmd.generateMips(depth), ErrorCode::Unsupported, "single-sampled colour texture");
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &depth});
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(pass), ErrorCode::InvalidArgument, "has the depth format");
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("requests beyond the device are clear errors", "[misuse][limits]") {
    const Limits& limits = ctx.device.capabilities().limits;
    REQUIRE_FACET_ERROR(ctx.device.createTexture({.width = limits.maxTextureSize2D + 1, .height = 1, .name = "wide"}),
                        ErrorCode::Unsupported, "the device allows at most");
    // 64 TiB: beyond any device and any host this suite runs on.
    REQUIRE_FACET_ERROR(ctx.device.createBuffer({uint64_t(1) << 46, BufferUsage::Vertex, "huge"}),
                        ErrorCode::OutOfMemory, "'huge'");
    // The device stays usable.
    Buffer small = ctx.device.createBuffer({16, BufferUsage::Vertex, "small"});
    REQUIRE(small.read().size() == 16);
}
