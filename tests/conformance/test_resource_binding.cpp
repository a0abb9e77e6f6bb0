// Uniform buffers by reflected layout, offsets, push constants, binding by name and by (set, binding).
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

struct UniformScene {
    Shader shader;
    GraphicsPipeline pipeline;
    Buffer quad;
    uint32_t materialOffset = 0, frameOffset = 0;
    Buffer uniforms; // junk, then Material and Frame at aligned offsets

    explicit UniformScene(Context& ctx) {
        shader = ctx.shader("uniforms.glsl");
        pipeline =
            ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA32_FLOAT}, positions2D()));
        quad = ctx.vertexBuffer(kFullscreenQuad);
        const ShaderReflection& r = shader.reflection();
        const UniformBlock* material = r.findUniformBlock("Material");
        const UniformBlock* frame = r.findUniformBlock("Frame");
        REQUIRE(material);
        REQUIRE(frame);
        const uint32_t alignment = ctx.device.capabilities().limits.uniformBufferOffsetAlignment;
        auto alignUp = [&](uint32_t v) { return (v + alignment - 1) / alignment * alignment; };
        materialOffset = alignUp(64);
        frameOffset = alignUp(materialOffset + material->size + 1);
        std::vector<std::byte> data(frameOffset + 256, std::byte{0x7f}); // junk where nothing should be read
        auto write = [&](const UniformBlock& block, size_t base, const std::string& member,
                         std::vector<float> values) {
            for (const BlockMember& m : block.members)
                if (m.name == member) {
                    REQUIRE(values.size() * 4 <= m.size);
                    std::memcpy(&data[base + m.offset], values.data(), values.size() * 4);
                    return;
                }
            FAIL("no member " << member);
        };
        std::memset(&data[materialOffset], 0, material->size);
        write(*material, materialOffset, "scale", {0.5f});
        write(*material, materialOffset, "tint", {0.2f, 0.4f, 0.6f});
        write(*material, materialOffset, "bias", {0.05f, 0.1f});
        write(*material, materialOffset, "extra", {0, 0, 0, 0.2f});
        write(*frame, frameOffset, "add", {0.25f, 0.125f, 0.0625f, 0});
        uniforms = ctx.device.createBuffer({data.size(), BufferUsage::Uniform, "uniforms"}, data.data());
    }

    // Binds everything the pipeline reads, Material and Frame from `blocks`, and draws the quad.
    void draw(CommandList& cmd, const Buffer& blocks) const {
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, quad);
        cmd.bindUniformBuffer("Material", blocks, materialOffset, 96);
        cmd.bindUniformBuffer("frame", blocks, frameOffset, 16);
        cmd.draw(6);
    }
};

const Pixel kUniformResult = rgba(0.1f + 0.05f + 0.25f, 0.2f + 0.1f + 0.125f, 0.3f + 0.2f + 0.0625f, 1);

} // namespace

CONFORMANCE_CASE("reflection gives std140 offsets and sizes of uniform block members",
                 "[binding][reflection]") {
    Shader shader = ctx.shader("uniforms.glsl");
    const UniformBlock* material = shader.reflection().findUniformBlock("Material");
    REQUIRE(material);
    CHECK(material->set == 0);
    CHECK(material->binding == 0);
    CHECK(material->instanceName == "material");
    REQUIRE(material->members.size() == 5);
    const uint32_t offsets[] = {0, 16, 32, 48, 80};
    for (size_t i = 0; i < 5; ++i) CHECK(material->members[i].offset == offsets[i]);
    CHECK(material->size == 96);
    const UniformBlock* frame = shader.reflection().findUniformBlock("frame");
    REQUIRE(frame);
    CHECK(frame->set == 1);
    CHECK(frame->binding == 2);
}

CONFORMANCE_CASE("uniform buffers bound at aligned offsets feed the shader", "[binding][uniform]") {
    UniformScene scene(ctx);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        scene.draw(cmd, scene.uniforms);
        cmd.endRenderPass();
    });
    requireImage(target.read(), everywhere(kUniformResult), 1e-6f);
}

CONFORMANCE_CASE("binding by (set, binding) equals binding by name", "[binding][uniform]") {
    UniformScene scene(ctx);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        // Bindings made before the pipeline stay valid for it.
        cmd.bindUniformBuffer(0, 0, scene.uniforms, scene.materialOffset, 96);
        cmd.bindUniformBuffer(1, 2, scene.uniforms, scene.frameOffset, 16);
        cmd.bindPipeline(scene.pipeline);
        cmd.bindVertexBuffer(0, scene.quad);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    requireImage(target.read(), everywhere(kUniformResult), 1e-6f);
}

CONFORMANCE_CASE("missing bindings and pipelines are clear errors", "[binding][validation]") {
    UniformScene scene(ctx);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    CommandList cmd = ctx.device.createCommandList("misuse");
    cmd.beginRenderPass(colorPass(target));
    REQUIRE_FACET_ERROR(cmd.draw(3), ErrorCode::InvalidUsage, "without a bound pipeline");
    cmd.bindPipeline(scene.pipeline);
    REQUIRE_FACET_ERROR(cmd.draw(6), ErrorCode::InvalidUsage, "vertex buffer slot 0 is not bound");
    cmd.bindVertexBuffer(0, scene.quad);
    cmd.bindUniformBuffer("Material", scene.uniforms, scene.materialOffset, 96);
    REQUIRE_FACET_ERROR(cmd.draw(6), ErrorCode::InvalidUsage,
                        "uniform block 'Frame' (set 1, binding 2) is not bound");
    REQUIRE_FACET_ERROR(cmd.bindUniformBuffer("Nope", scene.uniforms), ErrorCode::InvalidArgument,
                        "has no uniform block named 'Nope'");
    if (ctx.device.capabilities().limits.uniformBufferOffsetAlignment > 1)
        REQUIRE_FACET_ERROR(cmd.bindUniformBuffer("Material", scene.uniforms, 1, 16),
                            ErrorCode::InvalidArgument, "is not a multiple of");
    REQUIRE_FACET_ERROR(cmd.bindVertexBuffer(1, scene.uniforms), ErrorCode::InvalidUsage,
                        "lacks BufferUsage::Vertex");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("push constants change per draw", "[binding][push-constants]") {
    Shader shader = ctx.shader("solid.glsl");
    REQUIRE(shader.reflection().pushConstants);
    CHECK(shader.reflection().pushConstants->size == 16);
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
    std::vector<Vec3> quads;
    for (int i = 0; i < 4; ++i)
        for (const Vec2& v : pixelRect(float(i * 4), 0, float(i * 4 + 4), 4, 16, 4))
            quads.push_back({v.x, v.y, 0});
    Buffer vbo = ctx.vertexBuffer(quads.data(), quads.size() * sizeof(Vec3));
    const Pixel colors[] = {rgba(1, 0, 0), rgba(0, 1, 0), rgba(0, 0, 1), rgba(1, 1, 1)};
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 16, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        for (uint32_t i = 0; i < 4; ++i) {
            cmd.pushConstants(colors[i]);
            cmd.draw(6, 1, i * 6);
        }
        REQUIRE_FACET_ERROR(cmd.pushConstants(quads.data(), 32), ErrorCode::InvalidArgument,
                            "overruns the 16-byte block");
        cmd.endRenderPass();
    });
    requireImage(
        target.read(), [&](uint32_t x, uint32_t) { return colors[x / 4]; }, 0.0f);
}

CONFORMANCE_CASE("binds that change nothing are counted but not issued", "[binding][redundant-state]") {
    UniformScene scene(ctx);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    CommandStats stats;
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        for (int i = 0; i < 10; ++i) scene.draw(cmd, scene.uniforms);
        cmd.endRenderPass();
        stats = cmd.stats();
    });
    requireImage(target.read(), everywhere(kUniformResult), 1e-6f);
    CHECK(stats.draws == 10);
    CHECK(stats.requested.pipelines == 10);
    CHECK(stats.requested.vertexBuffers == 10);
    CHECK(stats.requested.uniformBuffers == 20);
    CHECK(stats.issued.pipelines == 1);
    CHECK(stats.issued.vertexBuffers <= 1);
    CHECK(stats.issued.uniformBuffers <= 2);
    CHECK(stats.issued.descriptorSets <= 2); // Vulkan: one per set, OpenGL: none
}

// OpenGL hands a deleted buffer's name to the next buffer made; a cache that remembered the name as bound
// would skip binding the new buffer, and the draw would read nothing.
CONFORMANCE_CASE("a buffer made in place of a destroyed one is bound afresh", "[binding][redundant-state]") {
    UniformScene scene(ctx);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    auto drawWith = [&](const Buffer& uniforms) {
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(colorPass(target));
            scene.draw(cmd, uniforms);
            cmd.endRenderPass();
        });
    };
    drawWith(scene.uniforms);
    requireImage(target.read(), everywhere(kUniformResult), 1e-6f);
    std::vector<std::byte> data = scene.uniforms.read();
    std::memset(&data[scene.frameOffset], 0, 16); // Frame.add = 0
    scene.uniforms = Buffer();
    Buffer replacement =
        ctx.device.createBuffer({data.size(), BufferUsage::Uniform, "replacement"}, data.data());
    drawWith(replacement);
    requireImage(target.read(), everywhere(rgba(0.1f + 0.05f, 0.2f + 0.1f, 0.3f + 0.2f, 1)), 1e-6f);
}
