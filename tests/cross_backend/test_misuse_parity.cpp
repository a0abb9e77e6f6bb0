// The cross-backend rule for misuse: every misuse below runs on OpenGL and on Vulkan, each on a fresh device
// with validation on. Both backends must refuse it with the same error code (or, where the refusal depends on
// a capability, each exactly when its device lacks it), and neither driver may say a word: a Facet error
// comes before the API sees the call, and a misuse Facet lets through would show as a validation or KHR_debug
// message here. A new misuse Facet refuses belongs in this list.
#include "conformance_helpers.hpp"

#include <catch2/catch.hpp>

using namespace facet;
using namespace facet::test;

namespace {

constexpr Vec3 kQuad3D[6] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
constexpr TextureUsage kSampledTarget = TextureUsage::RenderTarget | TextureUsage::Sampled;

struct Misuse {
    std::string name;
    std::function<void(Context&)> run;
    // Whether a device with these capabilities must refuse it; unset: every device must.
    std::function<bool(const Capabilities&)> refusedOn;
};

struct Outcome {
    bool refused = false;
    ErrorCode code = ErrorCode::InvalidUsage;
    std::string message;
    uint64_t driverMessages = 0;
    bool expected = true;
};

Texture texture(Context& ctx, Format format, TextureUsage usage, const std::string& name, uint32_t size = 4) {
    return ctx.device.createTexture(
        {.format = format, .width = size, .height = size, .usage = usage, .name = name});
}

Sampler sampler(Context& ctx, Filter filter, const std::string& name) {
    return ctx.device.createSampler(
        {.minFilter = filter,
         .magFilter = filter,
         .mipFilter = filter == Filter::Linear ? MipFilter::Linear : MipFilter::None,
         .name = name});
}

// Opens a pass on `target` with `pipeline` bound and a full-screen quad: what most draw-time misuse needs.
struct PassFixture {
    Buffer quad;
    CommandList cmd;
    PassFixture(Context& ctx, Texture& target, const GraphicsPipeline& pipeline, Texture* depth = nullptr,
                bool depthReadOnly = false)
        : quad(ctx.vertexBuffer(kQuad3D)), cmd(ctx.device.createCommandList("misuse")) {
        RenderPassDesc pass = colorPass(target);
        if (depth) pass.depth = {.texture = depth, .load = LoadOp::Load, .readOnly = depthReadOnly};
        cmd.beginRenderPass(pass);
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, quad);
    }
};

// uniforms.glsl's pipeline (blocks Material and Frame) in an open pass with its quad bound: where the
// uniform-range misuses start.
struct UniformsPass {
    Shader shader;
    Texture target;
    GraphicsPipeline pipeline;
    Buffer quad;
    CommandList cmd;
    explicit UniformsPass(Context& ctx)
        : shader(ctx.shader("uniforms.glsl")),
          target(texture(ctx, Format::RGBA8_UNORM, TextureUsage::RenderTarget, "target")),
          pipeline(ctx.device.createGraphicsPipeline(
              pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D(), "misused"))),
          quad(ctx.vertexBuffer(kFullscreenQuad)), cmd(ctx.device.createCommandList("misuse")) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, quad);
    }
};

GraphicsPipeline pipeline(Context& ctx, const Shader& shader, Format color, Format depth = Format::Undefined,
                          DepthState state = {}) {
    GraphicsPipelineDesc desc = pipelineDesc(shader, {color}, positions3D(), "misused");
    desc.depthFormat = depth;
    desc.depth = state;
    return ctx.device.createGraphicsPipeline(desc);
}

std::vector<Misuse> misuses() {
    std::vector<Misuse> list;
    list.push_back({"a colour attachment sampled by its own pass", [](Context& ctx) {
                        const Shader s = ctx.shader("attachment_reads.glsl");
                        Texture target = texture(ctx, Format::RGBA8_UNORM, kSampledTarget, "target");
                        const GraphicsPipeline p = pipeline(ctx, s, Format::RGBA8_UNORM);
                        const Sampler point = sampler(ctx, Filter::Nearest, "point");
                        PassFixture f(ctx, target, p);
                        f.cmd.bindTexture("image", target, point);
                        f.cmd.draw(6);
                    }});
    list.push_back({"a colour attachment loaded as a storage image by its own pass", [](Context& ctx) {
                        const Shader s = ctx.shader("attachment_reads.glsl", {{"STORAGE"}});
                        Texture target = texture(ctx, Format::RGBA8_UNORM,
                                                 kSampledTarget | TextureUsage::Storage, "target");
                        const GraphicsPipeline p = pipeline(ctx, s, Format::RGBA8_UNORM);
                        PassFixture f(ctx, target, p);
                        f.cmd.bindStorageTexture("image", target);
                        f.cmd.draw(6);
                    }});
    list.push_back({"a depth attachment sampled by a pass that may write it", [](Context& ctx) {
                        const Shader s = ctx.shader("attachment_reads.glsl");
                        Texture target = texture(ctx, Format::RGBA32_FLOAT, kSampledTarget, "target");
                        Texture depth = texture(ctx, Format::D32_FLOAT, kSampledTarget, "depth");
                        const GraphicsPipeline p =
                            pipeline(ctx, s, Format::RGBA32_FLOAT, Format::D32_FLOAT, {.testEnable = true});
                        const Sampler point = sampler(ctx, Filter::Nearest, "point");
                        PassFixture f(ctx, target, p, &depth);
                        f.cmd.bindTexture("image", depth, point);
                        f.cmd.draw(6);
                    }});
    list.push_back({"a depth-writing pipeline in a read-only depth pass", [](Context& ctx) {
                        const Shader s = ctx.shader("solid.glsl");
                        Texture target = texture(ctx, Format::RGBA8_UNORM, kSampledTarget, "target");
                        Texture depth = texture(ctx, Format::D32_FLOAT, kSampledTarget, "depth");
                        const GraphicsPipeline writer =
                            pipeline(ctx, s, Format::RGBA8_UNORM, Format::D32_FLOAT,
                                     {.testEnable = true, .writeEnable = true});
                        PassFixture f(ctx, target, writer, &depth, true);
                    }});
    list.push_back(
        {"a uniform range shorter than its block, bound by (set, binding)", [](Context& ctx) {
             UniformsPass f(ctx);
             const std::vector<std::byte> zeros(256);
             Buffer lights = ctx.device.createBuffer({256, BufferUsage::Uniform, "lights"}, zeros.data());
             f.cmd.bindUniformBuffer(0, 0, lights, 0, 32);
             f.cmd.bindUniformBuffer("Frame", lights);
             f.cmd.draw(6);
         }});
    list.push_back({"a uniform range shorter than its block, bound by name", [](Context& ctx) {
                        UniformsPass f(ctx);
                        Buffer lights = ctx.device.createBuffer({64, BufferUsage::Uniform, "lights"});
                        f.cmd.bindUniformBuffer("Material", lights);
                    }});
    list.push_back({"a storage range shorter than its block", [](Context& ctx) {
                        const Shader s = ctx.shader("block_members_compute.glsl", {{"GROUP", "7"}});
                        const ComputePipeline p = ctx.device.createComputePipeline({&s, "misused"});
                        Buffer buffer = ctx.device.createBuffer({256, BufferUsage::Storage, "members"});
                        CommandList cmd = ctx.device.createCommandList("misuse");
                        cmd.bindComputePipeline(p);
                        cmd.bindStorageBuffer("Copied", buffer);
                        cmd.bindStorageBuffer(0, 1, buffer, 0, 64);
                        cmd.dispatch(1);
                    }});
    list.push_back({"an integer texture through a linear sampler", [](Context& ctx) {
                        const Shader s = ctx.shader("sample_point.glsl");
                        Texture target =
                            texture(ctx, Format::RGBA32_FLOAT, TextureUsage::RenderTarget, "target");
                        Texture ids = texture(ctx, Format::R32_UINT, TextureUsage::Sampled, "ids");
                        const GraphicsPipeline p = pipeline(ctx, s, Format::RGBA32_FLOAT);
                        const Sampler linear = sampler(ctx, Filter::Linear, "linear");
                        PassFixture f(ctx, target, p);
                        f.cmd.bindTexture(0, 0, ids, linear);
                    }});
    list.push_back({"a depth texture through a linear sampler",
                    [](Context& ctx) {
                        const Shader s = ctx.shader("sample_point.glsl");
                        Texture target =
                            texture(ctx, Format::RGBA32_FLOAT, TextureUsage::RenderTarget, "target");
                        Texture depth = texture(ctx, Format::D32_FLOAT, kSampledTarget, "depth");
                        const GraphicsPipeline p = pipeline(ctx, s, Format::RGBA32_FLOAT);
                        const Sampler linear = sampler(ctx, Filter::Linear, "linear");
                        const float uv[2] = {0.5f, 0.5f};
                        PassFixture f(ctx, target, p);
                        f.cmd.pushConstants(uv, sizeof uv);
                        f.cmd.bindTexture("image", depth, linear);
                        f.cmd.draw(6);
                        f.cmd.endRenderPass();
                        ctx.device.submit(f.cmd);
                    },
                    [](const Capabilities& caps) { return !caps.format(Format::D32_FLOAT).linearFilter; }});
    list.push_back({"blending into an integer target", [](Context& ctx) {
                        const Shader s = ctx.shader("solid_uint.glsl");
                        GraphicsPipelineDesc desc =
                            pipelineDesc(s, {Format::R32_UINT}, positions3D(), "misused");
                        desc.blend = {BlendState::additive()};
                        ctx.device.createGraphicsPipeline(desc);
                    }});
    list.push_back({"an integer target cleared to a fraction", [](Context& ctx) {
                        Texture ids = texture(ctx, Format::R32_UINT, TextureUsage::RenderTarget, "ids");
                        CommandList cmd = ctx.device.createCommandList("misuse");
                        cmd.beginRenderPass(colorPass(ids, {0.5f, 0, 0, 0}));
                    }});
    list.push_back({"an integer target resolved", [](Context& ctx) {
                        Texture samples = ctx.device.createTexture({.format = Format::R32_UINT,
                                                                    .width = 4,
                                                                    .height = 4,
                                                                    .samples = 4,
                                                                    .usage = TextureUsage::RenderTarget,
                                                                    .name = "samples"});
                        Texture ids = texture(ctx, Format::R32_UINT, TextureUsage::RenderTarget, "ids");
                        RenderPassDesc pass = colorPass(samples);
                        pass.colors[0].resolveTarget = &ids;
                        CommandList cmd = ctx.device.createCommandList("misuse");
                        cmd.beginRenderPass(pass);
                    }});
    list.push_back(
        {"a per-instance step rate of zero", [](Context& ctx) {
             const Shader s = ctx.shader("instanced.glsl");
             VertexLayout layout;
             layout.buffers = {{8, false}, {8, true, 0}};
             layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, VertexFormat::Float2, 0}};
             ctx.device.createGraphicsPipeline(pipelineDesc(s, {Format::RGBA32_FLOAT}, layout));
         }});
    list.push_back({"a draw with no pipeline, left inside its pass", [](Context& ctx) {
                        Texture target =
                            texture(ctx, Format::RGBA8_UNORM, TextureUsage::RenderTarget, "target");
                        CommandList cmd = ctx.device.createCommandList("misuse");
                        cmd.beginRenderPass(colorPass(target));
                        cmd.draw(3);
                    }});
    list.push_back({"a draw with a uniform block left unbound", [](Context& ctx) {
                        UniformsPass f(ctx);
                        f.cmd.draw(6);
                    }});
    list.push_back({"a push-constant range beyond the block", [](Context& ctx) {
                        const Shader s = ctx.shader("block_members_compute.glsl", {{"GROUP", "2"}, {"PUSH"}});
                        const ComputePipeline p = ctx.device.createComputePipeline({&s, "misused"});
                        const std::vector<std::byte> bytes(kMaxPushConstantBytes);
                        CommandList cmd = ctx.device.createCommandList("misuse");
                        cmd.bindComputePipeline(p);
                        cmd.pushConstants(bytes.data(), kMaxPushConstantBytes);
                    }});
    return list;
}

Outcome attempt(Backend backend, const Misuse& misuse) {
    LogCapture log;
    DeviceDesc desc = testDeviceDesc();
    desc.backend = backend;
    Context ctx{Device::create(desc), &log};
    Outcome out;
    out.expected = misuse.refusedOn ? misuse.refusedOn(ctx.device.capabilities()) : true;
    try {
        misuse.run(ctx);
    } catch (const Error& e) {
        out.refused = true;
        out.code = e.code();
        out.message = e.what();
    }
    ctx.device.waitIdle();
    const DeviceStats stats = ctx.device.stats();
    out.driverMessages = stats.validationErrors + stats.validationWarnings;
    for (const std::string& m : log.messages()) UNSCOPED_INFO(toString(backend) << ": " << m);
    return out;
}

} // namespace

TEST_CASE("every misuse is refused alike on OpenGL and Vulkan, and no driver speaks", "[misuse][parity]") {
    for (const Misuse& misuse : misuses()) {
        INFO("misuse: " << misuse.name);
        const Outcome gl = attempt(Backend::OpenGL, misuse);
        const Outcome vk = attempt(Backend::Vulkan, misuse);
        INFO("OpenGL: " << (gl.refused ? gl.message : "not refused"));
        INFO("Vulkan: " << (vk.refused ? vk.message : "not refused"));
        CHECK(gl.refused == gl.expected);
        CHECK(vk.refused == vk.expected);
        if (gl.refused && vk.refused) CHECK(gl.code == vk.code);
        CHECK(gl.driverMessages == 0);
        CHECK(vk.driverMessages == 0);
    }
}
