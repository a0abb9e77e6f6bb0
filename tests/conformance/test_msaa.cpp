// Multisampled rendering with resolve, and sample counts the device does not support.
#include "conformance_helpers.hpp"

using namespace facet;
using namespace facet::test;

CONFORMANCE_CASE("4x MSAA resolves edges to intermediate values and interiors exactly", "[msaa]") {
    if (!ctx.device.capabilities().supportsSampleCount(Format::RGBA8_UNORM, 4)) {
        WARN("4x MSAA of RGBA8_UNORM is not supported on this device");
        return;
    }
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D());
    desc.samples = 4;
    GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
    // The lower-right half below the diagonal from (0, 16) to (16, 0): centres on x + y = 15 lie on the edge.
    const Vec3 tri[] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}};
    Buffer vbo = ctx.vertexBuffer(tri);
    Texture msaa = ctx.renderTarget(Format::RGBA8_UNORM, 16, 16, 4, "msaa colour");
    Texture resolved = ctx.renderTarget(Format::RGBA8_UNORM, 16, 16, 1, "resolved");
    ctx.run([&](CommandList& cmd) {
        RenderPassDesc pass;
        pass.colors.push_back({.texture = &msaa,
                               .store = StoreOp::DontCare,
                               .clearColor = {0, 0, 0, 1},
                               .resolveTarget = &resolved});
        cmd.beginRenderPass(pass);
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.pushConstants(rgba(1, 1, 1));
        cmd.draw(3);
        cmd.endRenderPass();
    });
    const TextureData image = resolved.read();
    uint32_t intermediate = 0;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const float r = pixelAt(image, x, y)[0];
            INFO("pixel (" << x << ", " << y << ") = " << r);
            if (x + y >= 16)
                REQUIRE(r == 1.0f); // all samples inside
            else if (x + y <= 14)
                REQUIRE(r == 0.0f); // all samples outside
            else {
                REQUIRE(r > 0.0f);
                REQUIRE(r < 1.0f);
                ++intermediate;
            }
        }
    REQUIRE(intermediate == 16);
}

CONFORMANCE_CASE("an unsupported sample count is a clear error listing the supported ones",
                 "[msaa][validation]") {
    const Capabilities& caps = ctx.device.capabilities();
    const std::vector<uint32_t> supported = caps.sampleCounts(Format::RGBA8_UNORM);
    REQUIRE(!supported.empty());
    REQUIRE(supported.front() == 1);
    std::string list;
    for (uint32_t s : supported) list += (list.empty() ? "" : ", ") + std::to_string(s);
    uint32_t unsupported = 2;
    while (caps.supportsSampleCount(Format::RGBA8_UNORM, unsupported)) unsupported *= 2;
    REQUIRE_FACET_ERROR(ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, unsupported), ErrorCode::Unsupported,
                        "supported sample counts: " + list);
    REQUIRE_FACET_ERROR(ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, 3), ErrorCode::Unsupported, "3 samples");
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D());
    desc.samples = unsupported;
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::Unsupported,
                        "supported sample counts: " + list);
    TextureDesc sampled{
        .format = Format::RGBA8_UNORM, .width = 4, .height = 4, .samples = supported.back(), .name = "ms"};
    if (supported.back() > 1)
        REQUIRE_FACET_ERROR(ctx.device.createTexture(sampled), ErrorCode::InvalidArgument,
                            "cannot be sampled");
}
