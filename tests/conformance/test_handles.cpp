// Handle semantics: copies are deep, moves transfer, immutable objects are shared, and every object is
// released exactly once, as the device's live-object counters show.
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

std::vector<std::byte> bytes(size_t n, uint8_t value) {
    return std::vector<std::byte>(n, std::byte(value));
}

uint32_t live(const Device& device, ObjectKind kind) {
    return device.stats().liveObjects(kind);
}

} // namespace

CONFORMANCE_CASE("a buffer copy is a new buffer with the same contents", "[handles][copy]") {
    Buffer original = ctx.device.createBuffer({64, BufferUsage::Uniform, "original"}, bytes(64, 1).data());
    Buffer copy = original;
    REQUIRE(live(ctx.device, ObjectKind::Buffer) == 2);
    REQUIRE(copy.size() == 64);
    REQUIRE(copy.desc().usage == original.desc().usage);
    original.upload(bytes(64, 2).data(), 64);
    REQUIRE(copy.read() == bytes(64, 1));
    REQUIRE(original.read() == bytes(64, 2));
    Buffer assigned = ctx.device.createBuffer({16, BufferUsage::Vertex, "assigned"});
    assigned = original;
    REQUIRE(live(ctx.device, ObjectKind::Buffer) == 3);
    REQUIRE(assigned.size() == 64);
    REQUIRE(assigned.read() == bytes(64, 2));
}

CONFORMANCE_CASE("a texture copy copies every mip level and layer", "[handles][copy]") {
    Texture original = ctx.device.createTexture({.type = TextureType::Texture2DArray,
                                                 .width = 4,
                                                 .height = 4,
                                                 .layers = 2,
                                                 .mipLevels = kAllMips,
                                                 .name = "orig"});
    for (uint32_t layer = 0; layer < 2; ++layer)
        for (uint32_t mip = 0; mip < 3; ++mip) {
            const size_t n = size_t(original.width(mip)) * original.height(mip) * 4;
            original.upload(bytes(n, uint8_t(10 * layer + mip + 1)).data(), n, mip, layer);
        }
    Texture copy = original;
    for (uint32_t layer = 0; layer < 2; ++layer)
        for (uint32_t mip = 0; mip < 3; ++mip)
            original.upload(bytes(size_t(original.width(mip)) * original.height(mip) * 4, 0xee).data(),
                            size_t(original.width(mip)) * original.height(mip) * 4, mip, layer);
    for (uint32_t layer = 0; layer < 2; ++layer)
        for (uint32_t mip = 0; mip < 3; ++mip) {
            INFO("layer " << layer << " mip " << mip);
            REQUIRE(copy.read(mip, layer).bytes ==
                    bytes(size_t(copy.width(mip)) * copy.height(mip) * 4, uint8_t(10 * layer + mip + 1)));
        }
    // Render targets, depth and multisampled textures copy too.
    Texture depth = ctx.renderTarget(Format::D32_FLOAT, 4, 4, 1, "depth");
    ctx.run([&](CommandList& cmd) {
        RenderPassDesc pass;
        pass.depth = {.texture = &depth, .clearDepth = 0.5f};
        cmd.beginRenderPass(pass);
        cmd.endRenderPass();
    });
    Texture depthCopy = depth;
    float d;
    std::memcpy(&d, depthCopy.read().bytes.data(), 4);
    REQUIRE(d == 0.5f);
    const uint32_t maxSamples = ctx.device.capabilities().sampleCounts(Format::RGBA8_UNORM).back();
    if (maxSamples > 1) {
        Texture ms = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4, maxSamples, "ms");
        Texture msCopy = ms;
        REQUIRE(msCopy.desc().samples == maxSamples);
    }
}

CONFORMANCE_CASE("self-assignment keeps the object and its contents", "[handles][copy]") {
    Buffer buffer = ctx.device.createBuffer({32, BufferUsage::Uniform, "self"}, bytes(32, 7).data());
    Texture texture = ctx.device.createTexture({.width = 2, .height = 2, .name = "self texture"});
    texture.upload(bytes(16, 5).data(), 16);
    Buffer& sameBuffer = buffer;
    Texture& sameTexture = texture;
    buffer = sameBuffer;
    texture = sameTexture;
    buffer = std::move(sameBuffer);
    texture = std::move(sameTexture);
    REQUIRE(buffer.valid());
    REQUIRE(buffer.read() == bytes(32, 7));
    REQUIRE(texture.read().bytes == bytes(16, 5));
    REQUIRE(live(ctx.device, ObjectKind::Buffer) == 1);
    REQUIRE(live(ctx.device, ObjectKind::Texture) == 1);
}

CONFORMANCE_CASE("a move transfers ownership and leaves an empty handle that errors on use",
                 "[handles][move]") {
    Buffer a = ctx.device.createBuffer({16, BufferUsage::Vertex, "moved"}, bytes(16, 3).data());
    Buffer b = std::move(a);
    REQUIRE(live(ctx.device, ObjectKind::Buffer) == 1);
    REQUIRE(b.read() == bytes(16, 3));
    REQUIRE_FALSE(a.valid()); // NOLINT(bugprone-use-after-move): checking the moved-from state is the point
    REQUIRE_FACET_ERROR(a.read(), ErrorCode::InvalidUsage, "empty Buffer handle");
    REQUIRE_FACET_ERROR(a.upload(bytes(4, 0).data(), 4), ErrorCode::InvalidUsage, "empty Buffer handle");
    Buffer copyOfEmpty = a; // copying an empty handle gives an empty handle
    REQUIRE_FALSE(copyOfEmpty.valid());
    Texture t = ctx.device.createTexture({.width = 2, .height = 2, .name = "moved texture"});
    Texture u;
    u = std::move(t);
    REQUIRE_FACET_ERROR(t.read(), ErrorCode::InvalidUsage, "empty Texture handle");
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 2, 2);
    CommandList cmd = ctx.device.createCommandList();
    cmd.beginRenderPass(colorPass(target));
    REQUIRE_FACET_ERROR(cmd.bindVertexBuffer(0, a), ErrorCode::InvalidUsage, "empty Buffer handle");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
    GraphicsPipeline none;
    REQUIRE_FACET_ERROR(none.reflection(), ErrorCode::InvalidUsage, "empty GraphicsPipeline handle");
    b = std::move(copyOfEmpty);
    REQUIRE(live(ctx.device, ObjectKind::Buffer) == 0);
}

CONFORMANCE_CASE("copies of samplers, shaders and pipelines share the immutable object",
                 "[handles][shared]") {
    Sampler s1 = ctx.device.createSampler({});
    Sampler s2 = s1;
    REQUIRE(live(ctx.device, ObjectKind::Sampler) == 1);
    Shader shader = ctx.shader("solid.glsl");
    Shader shader2 = shader;
    REQUIRE(live(ctx.device, ObjectKind::Shader) == 1);
    GraphicsPipeline p1 =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
    {
        // The pipeline keeps its shader alive after every Shader handle is gone.
        Shader released = std::move(shader);
        shader2 = Shader();
    }
    REQUIRE(live(ctx.device, ObjectKind::Shader) == 1);
    GraphicsPipeline p2 = p1;
    REQUIRE(live(ctx.device, ObjectKind::Pipeline) == 1);
    p1 = GraphicsPipeline();
    REQUIRE(p2.reflection().pushConstants.has_value());
    p2 = GraphicsPipeline();
    REQUIRE(live(ctx.device, ObjectKind::Pipeline) == 0);
    REQUIRE(live(ctx.device, ObjectKind::Shader) == 0);
}

CONFORMANCE_CASE("a device destroyed before its objects reports them by name and disarms their handles",
                 "[handles][lifetime]") {
    Buffer survivor;
    Texture texture;
    {
        Device device = Device::create(testDeviceDesc());
        survivor = device.createBuffer({16, BufferUsage::Uniform, "survivor buffer"});
        texture = device.createTexture({.width = 2, .height = 2, .name = "survivor texture"});
        REQUIRE(device.stats().totalLiveObjects() == 2);
    }
    REQUIRE(ctx.log->contains("device destroyed while 2 object(s) are alive"));
    REQUIRE(ctx.log->contains("Buffer 'survivor buffer'"));
    REQUIRE(ctx.log->contains("Texture 'survivor texture'"));
    REQUIRE_FACET_ERROR(survivor.read(), ErrorCode::InvalidUsage, "used after its device was destroyed");
    REQUIRE_FACET_ERROR(Buffer copy = survivor, ErrorCode::InvalidUsage,
                        "used after its device was destroyed");
    REQUIRE_FACET_ERROR(texture.read(), ErrorCode::InvalidUsage, "used after its device was destroyed");
    // Destroying the disarmed handles afterwards is safe (the scope ends here).
}

CONFORMANCE_CASE("live-object counters follow creation and destruction of every kind",
                 "[handles][lifetime]") {
    Shader shader = ctx.shader("solid.glsl");
    {
        Buffer b = ctx.device.createBuffer({16, BufferUsage::Vertex, "b"});
        Texture t = ctx.device.createTexture({.name = "t"});
        Sampler s = ctx.device.createSampler({});
        GraphicsPipeline p =
            ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
        CommandList c = ctx.device.createCommandList("c");
        const DeviceStats stats = ctx.device.stats();
        CHECK(stats.liveObjects(ObjectKind::Buffer) == 1);
        CHECK(stats.liveObjects(ObjectKind::Texture) == 1);
        CHECK(stats.liveObjects(ObjectKind::Sampler) == 1);
        CHECK(stats.liveObjects(ObjectKind::Shader) == 1);
        CHECK(stats.liveObjects(ObjectKind::Pipeline) == 1);
        CHECK(stats.liveObjects(ObjectKind::CommandList) == 1);
        if (ctx.device.capabilities().timestamps) {
            GpuTimer timer = ctx.device.createGpuTimer("timer");
            CHECK(ctx.device.stats().liveObjects(ObjectKind::GpuTimer) == 1);
        }
        CHECK(ctx.device.stats().totalLiveObjects() == 6);
    }
    CHECK(ctx.device.stats().totalLiveObjects() == 1); // the shader
}
