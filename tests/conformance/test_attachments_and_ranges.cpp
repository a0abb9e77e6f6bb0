// What a draw reads against what the pass writes and the shader declares: feedback loops refused, a read-only
// depth attachment sampled legally, buffer ranges shorter than their blocks refused, and a command list that
// an error left inside a pass destroyed or reset without a validation message.
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

constexpr uint32_t kSize = 8;
constexpr TextureUsage kSampledTarget = TextureUsage::RenderTarget | TextureUsage::Sampled |
                                        TextureUsage::TransferSrc | TextureUsage::TransferDst;

Texture sampledTarget(Context& ctx, Format format, const std::string& name,
                      TextureUsage extra = TextureUsage::None) {
    TextureDesc desc;
    desc.format = format;
    desc.width = desc.height = kSize;
    desc.usage = kSampledTarget | extra;
    desc.name = name;
    return ctx.device.createTexture(desc);
}

Buffer quadAt(Context& ctx, float x0, float x1, float z) {
    std::vector<Vec3> quad;
    for (const Vec2& v : pixelRect(x0, 0, x1, float(kSize), kSize, kSize)) quad.push_back({v.x, v.y, z});
    return ctx.vertexBuffer(quad.data(), quad.size() * sizeof(Vec3), "quad");
}

Sampler nearest(Context& ctx) {
    return ctx.device.createSampler({.minFilter = Filter::Nearest,
                                     .magFilter = Filter::Nearest,
                                     .mipFilter = MipFilter::None,
                                     .name = "nearest"});
}

GraphicsPipeline readingPipeline(Context& ctx, const Shader& shader, Format color, Format depth,
                                 DepthState state) {
    GraphicsPipelineDesc desc = pipelineDesc(shader, {color}, positions3D(), "attachment reader");
    desc.depthFormat = depth;
    desc.depth = state;
    return ctx.device.createGraphicsPipeline(desc);
}

} // namespace

CONFORMANCE_CASE("sampling or storing a colour attachment of the open pass is refused at the draw",
                 "[misuse][feedback]") {
    const Shader sampling = ctx.shader("attachment_reads.glsl");
    const Shader storing = ctx.shader("attachment_reads.glsl", {{"STORAGE"}});
    const GraphicsPipeline sampler =
        readingPipeline(ctx, sampling, Format::RGBA8_UNORM, Format::Undefined, {});
    const GraphicsPipeline loader = readingPipeline(ctx, storing, Format::RGBA8_UNORM, Format::Undefined, {});
    Texture target = sampledTarget(ctx, Format::RGBA8_UNORM, "lit colour", TextureUsage::Storage);
    Texture other = sampledTarget(ctx, Format::RGBA8_UNORM, "other", TextureUsage::Storage);
    const Sampler point = nearest(ctx);
    Buffer quad = quadAt(ctx, 0, float(kSize), 0.5f);
    CommandList cmd = ctx.device.createCommandList("feedback");
    // Bound before the pass, the loop is found at the draw all the same.
    cmd.bindTexture(0, 0, target, point);
    RenderPassDesc pass = colorPass(target);
    pass.label = "lighting";
    cmd.beginRenderPass(pass);
    cmd.bindPipeline(sampler);
    cmd.bindVertexBuffer(0, quad);
    REQUIRE_FACET_ERROR(
        cmd.draw(6), ErrorCode::InvalidUsage,
        "draw with pipeline 'attachment reader': texture 'lit colour' is bound for sampling to "
        "'image' (set 0, binding 0) while it is colour attachment 0 of the open render pass "
        "'lighting' (a feedback loop)");
    cmd.bindTexture("image", other, point);
    cmd.draw(6);
    cmd.bindPipeline(loader);
    cmd.bindStorageTexture("image", target);
    REQUIRE_FACET_ERROR(cmd.draw(6), ErrorCode::InvalidUsage,
                        "texture 'lit colour' is bound as storage image 'image' (set 0, binding 0) at mip 0 "
                        "while it is colour attachment 0 of the open render pass 'lighting'");
    cmd.bindStorageTexture("image", other);
    cmd.draw(6);
    cmd.endRenderPass();
    // Outside the pass the same binding is no loop.
    RenderPassDesc elsewhere = colorPass(other);
    cmd.beginRenderPass(elsewhere);
    cmd.bindPipeline(sampler);
    cmd.bindVertexBuffer(0, quad);
    cmd.bindTexture("image", target, point);
    cmd.draw(6);
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("a read-only depth attachment is sampled by the pass that tests against it",
                 "[depth][feedback]") {
    const Shader writeDepth = ctx.shader("solid.glsl");
    const Shader fade = ctx.shader("attachment_reads.glsl");
    GraphicsPipelineDesc opaqueDesc =
        pipelineDesc(writeDepth, {Format::RGBA32_FLOAT}, positions3D(), "opaque");
    opaqueDesc.depthFormat = Format::D32_FLOAT;
    opaqueDesc.depth = {.testEnable = true, .writeEnable = true};
    const GraphicsPipeline opaque = ctx.device.createGraphicsPipeline(opaqueDesc);
    const GraphicsPipeline particles =
        readingPipeline(ctx, fade, Format::RGBA32_FLOAT, Format::D32_FLOAT,
                        {.testEnable = true, .writeEnable = false, .compare = CompareOp::Less});
    Texture color = sampledTarget(ctx, Format::RGBA32_FLOAT, "colour");
    Texture depth = sampledTarget(ctx, Format::D32_FLOAT, "scene depth");
    const Sampler point = nearest(ctx);
    Buffer leftHalf = quadAt(ctx, 0, kSize / 2, 0.5f);
    Buffer nearQuad = quadAt(ctx, 0, kSize, 0.25f);
    Buffer farQuad = quadAt(ctx, 0, kSize, 0.75f);
    const float grey[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    auto draw = [&](const Buffer& particle) {
        ctx.run([&](CommandList& cmd) {
            RenderPassDesc scene = colorPass(color, rgba(0, 0, 0, 0));
            scene.depth = {.texture = &depth, .clearDepth = 1.0f};
            cmd.beginRenderPass(scene);
            cmd.bindPipeline(opaque);
            cmd.bindVertexBuffer(0, leftHalf);
            cmd.pushConstants(grey, sizeof grey);
            cmd.draw(6);
            cmd.endRenderPass();

            RenderPassDesc soft = colorPass(color);
            soft.colors[0].load = LoadOp::Load;
            soft.depth = {.texture = &depth, .load = LoadOp::Load, .readOnly = true};
            soft.label = "particles";
            cmd.beginRenderPass(soft);
            // A pipeline that writes depth has no place in it.
            REQUIRE_FACET_ERROR(
                cmd.bindPipeline(opaque), ErrorCode::InvalidUsage,
                "pipeline 'opaque' writes depth or stencil, but the open render pass declares "
                "its depth attachment read-only");
            cmd.bindPipeline(particles);
            cmd.bindVertexBuffer(0, particle);
            cmd.bindTexture("image", depth, point);
            cmd.draw(6);
            cmd.endRenderPass();
        });
        return color.read();
    };
    // In front of everything: red is the scene's depth, green the distance to it.
    requireImage(
        draw(nearQuad),
        [](uint32_t x, uint32_t) { return x < kSize / 2 ? rgba(0.5f, 0.25f, 0) : rgba(1.0f, 0.75f, 0); },
        1e-6f);
    // Behind the opaque half: the depth test, reading the same attachment, hides it there.
    requireImage(
        draw(farQuad),
        [](uint32_t x, uint32_t) { return x < kSize / 2 ? rgba(0.1f, 0.1f, 0.1f) : rgba(1.0f, 0.25f, 0); },
        1e-6f);
}

CONFORMANCE_CASE("sampling the depth attachment of a pass that may write it is refused",
                 "[misuse][feedback][depth]") {
    const Shader fade = ctx.shader("attachment_reads.glsl");
    const GraphicsPipeline reader =
        readingPipeline(ctx, fade, Format::RGBA32_FLOAT, Format::D32_FLOAT, {.testEnable = true});
    Texture color = sampledTarget(ctx, Format::RGBA32_FLOAT, "colour");
    Texture depth = sampledTarget(ctx, Format::D32_FLOAT, "scene depth");
    const Sampler point = nearest(ctx);
    Buffer quad = quadAt(ctx, 0, kSize, 0.5f);
    CommandList cmd = ctx.device.createCommandList("depth feedback");
    RenderPassDesc pass = colorPass(color);
    pass.depth = {.texture = &depth};
    pass.label = "scene";
    cmd.beginRenderPass(pass);
    cmd.bindPipeline(reader);
    cmd.bindVertexBuffer(0, quad);
    cmd.bindTexture("image", depth, point);
    REQUIRE_FACET_ERROR(
        cmd.draw(6), ErrorCode::InvalidUsage,
        "texture 'scene depth' is bound for sampling to 'image' (set 0, binding 0) while it is the "
        "depth attachment of the open render pass 'scene' (a feedback loop); a pass samples its "
        "depth attachment only when it declares it read-only (DepthAttachment::readOnly)");
    cmd.endRenderPass();
    // Read-only needs the depth loaded: a clear would write it.
    pass.depth.readOnly = true;
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(pass), ErrorCode::InvalidArgument,
                        "render pass 'scene': its read-only depth attachment 'scene depth' must be loaded "
                        "(LoadOp::Load)");
    RenderPassDesc noDepth = colorPass(color);
    noDepth.depth.readOnly = true;
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(noDepth), ErrorCode::InvalidArgument,
                        "declares a read-only depth attachment but has none");
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("a buffer range shorter than the block the shader declares is refused", "[misuse][ranges]") {
    const Shader shader = ctx.shader("uniforms.glsl");
    const GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D(), "lit"));
    const uint32_t materialSize = shader.reflection().findUniformBlock("Material")->size;
    REQUIRE(materialSize == 96);
    const std::vector<std::byte> zeros(1024);
    Buffer lights = ctx.device.createBuffer({1024, BufferUsage::Uniform, "lights"}, zeros.data());
    Buffer frame = ctx.device.createBuffer({256, BufferUsage::Uniform, "frame"}, zeros.data());
    Buffer small = ctx.device.createBuffer({64, BufferUsage::Uniform, "small"}, zeros.data());
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad);
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("ranges");
    cmd.beginRenderPass(colorPass(target));
    cmd.bindPipeline(pipeline);
    cmd.bindVertexBuffer(0, quad);
    // By name, the bind itself is refused.
    REQUIRE_FACET_ERROR(
        cmd.bindUniformBuffer("Material", lights, 0, 80), ErrorCode::InvalidArgument,
        "bindUniformBuffer: uniform block 'Material' of pipeline 'lit' is 96 bytes, but buffer "
        "'lights' is bound with a range of 80 bytes at offset 0");
    REQUIRE_FACET_ERROR(cmd.bindUniformBuffer("Material", small), ErrorCode::InvalidArgument,
                        "buffer 'small' is bound with a range of 64 bytes");
    // By (set, binding), which knows no block, the draw refuses it.
    cmd.bindUniformBuffer(0, 0, lights, 0, 80);
    cmd.bindUniformBuffer("Frame", frame);
    REQUIRE_FACET_ERROR(
        cmd.draw(6), ErrorCode::InvalidUsage,
        "draw with pipeline 'lit': uniform block 'Material' (set 0, binding 0) is 96 bytes, but "
        "buffer 'lights' is bound there with a range of 80 bytes");
    cmd.bindUniformBuffer("Material", lights, 0, 96);
    cmd.draw(6);
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("a storage range shorter than the fixed part of its block is refused", "[misuse][ranges]") {
    const Shader shader = ctx.shader("block_members_compute.glsl", {{"GROUP", "7"}});
    const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, "copy"});
    REQUIRE(shader.reflection().findStorageBlock("Members")->size == 128);
    REQUIRE(shader.reflection().findStorageBlock("Copied")->runtimeArrayStride == 4);
    Buffer members = ctx.device.createBuffer({256, BufferUsage::Storage, "members"});
    Buffer copied = ctx.device.createBuffer({256, BufferUsage::Storage, "copied"});
    CommandList cmd = ctx.device.createCommandList("storage ranges");
    cmd.bindComputePipeline(pipeline);
    cmd.bindStorageBuffer("Copied", copied);
    REQUIRE_FACET_ERROR(
        cmd.bindStorageBuffer("Members", members, 0, 112), ErrorCode::InvalidArgument,
        "storage block 'Members' of pipeline 'copy' is 128 bytes, but buffer 'members' is bound "
        "with a range of 112 bytes");
    cmd.bindStorageBuffer(0, 1, members, 0, 64);
    REQUIRE_FACET_ERROR(
        cmd.dispatch(1), ErrorCode::InvalidUsage,
        "dispatch with pipeline 'copy': storage block 'Members' (set 0, binding 1) is 128 bytes, "
        "but buffer 'members' is bound there with a range of 64 bytes");
    cmd.bindStorageBuffer("Members", members, 0, 128);
    cmd.dispatch(1);
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("a command list an error left inside a render pass is destroyed or reset cleanly",
                 "[misuse][render-pass]") {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    for (const bool reset : {false, true}) {
        INFO((reset ? "reset and recorded again" : "destroyed"));
        CommandList cmd = ctx.device.createCommandList("left in a pass");
        cmd.beginRenderPass(colorPass(target));
        REQUIRE_FACET_ERROR(cmd.draw(3), ErrorCode::InvalidUsage, "draw without a bound pipeline");
        REQUIRE_FACET_ERROR(ctx.device.submit(cmd), ErrorCode::InvalidUsage, "render pass");
        if (!reset) continue; // destroyed here, the pass still open
        cmd.reset();
        cmd.beginRenderPass(colorPass(target, rgba(0, 1, 0)));
        cmd.endRenderPass();
        ctx.device.submit(cmd);
        requireImage(target.read(), everywhere(rgba(0, 1, 0)), 0.0f);
    }
}
