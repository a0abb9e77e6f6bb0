// Each colour format does what Capabilities::format says and is refused what it says it cannot: cleared and
// drawn as a render target, blended, filtered linearly, and the integer targets cleared and written as
// integers. Also per-instance vertex buffers that step every few instances.
#include "conformance_helpers.hpp"

#include <cmath>

using namespace facet;
using namespace facet::test;

namespace {

constexpr Vec3 kQuad3D[6] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};

// Read-back tolerance: half of one step of the format's coarsest channel (relative for the small floats).
float tolerance(Format format) {
    switch (format) {
    case Format::RGB10A2_UNORM:
        return 0.5f / 1023.0f + 1e-6f;
    case Format::R11G11B10_FLOAT:
        return 1.0f / 64.0f;
    case Format::R16_FLOAT:
    case Format::RG16_FLOAT:
    case Format::RGBA16_FLOAT:
        return 1.0f / 1024.0f;
    case Format::RGBA16_UNORM:
    case Format::R32_FLOAT:
    case Format::RGBA32_FLOAT:
        return 1e-4f;
    default:
        return 1.0f / 255.0f + 1e-6f; // 8 bits, and an sRGB encoding rounded once more
    }
}

// What a target of `format` holds for the linear colour `p`: sRGB formats store the encoding.
Pixel stored(Format format, Pixel p) {
    if (!formatInfo(format).isSrgb) return p;
    for (size_t c = 0; c < 3; ++c)
        p[c] = p[c] <= 0.0031308f ? 12.92f * p[c] : 1.055f * std::pow(p[c], 1.0f / 2.4f) - 0.055f;
    return p;
}

Texture colourTarget(Context& ctx, Format format, uint32_t width, const FormatCapabilities& caps) {
    TextureDesc desc;
    desc.format = format;
    desc.width = width;
    desc.height = 1;
    desc.usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc |
                 (caps.sampled ? TextureUsage::Sampled : TextureUsage::None);
    desc.name = std::string(toString(format)) + " target";
    return ctx.device.createTexture(desc);
}

} // namespace

CONFORMANCE_CASE("every colour format clears, draws, blends and filters as its capabilities say",
                 "[formats][capabilities]") {
    const Shader solid = ctx.shader("solid.glsl");
    const Shader solidUint = ctx.shader("solid_uint.glsl");
    const Shader sampler = ctx.shader("sample_point.glsl");
    Buffer quad = ctx.vertexBuffer(kQuad3D);
    std::vector<Vec3> halves[2];
    for (uint32_t i = 0; i < 2; ++i)
        for (const Vec2& v : pixelRect(float(i), 0, float(i + 1), 1, 2, 1))
            halves[i].push_back({v.x, v.y, 0});
    Buffer left = ctx.vertexBuffer(halves[0].data(), halves[0].size() * sizeof(Vec3), "left");
    Buffer right = ctx.vertexBuffer(halves[1].data(), halves[1].size() * sizeof(Vec3), "right");
    const Sampler linear = ctx.device.createSampler({.mipFilter = MipFilter::None, .name = "linear"});
    const Capabilities& all = ctx.device.capabilities();
    for (const Format format : kAllFormats) {
        if (isDepthFormat(format)) continue;
        INFO("format " << toString(format));
        const FormatCapabilities& caps = all.format(format);
        const bool integer = formatInfo(format).isInteger;
        CHECK(caps.sampleCountMask == (caps.renderTarget ? caps.sampleCountMask | 1u : 0u));
        if (!caps.renderTarget) {
            REQUIRE_FACET_ERROR(colourTarget(ctx, format, 2, caps), ErrorCode::Unsupported,
                                "cannot be render targets on this device");
            continue;
        }
        Texture target = colourTarget(ctx, format, 2, caps);
        const float tol = tolerance(format);

        // A clear, then a draw over the right half.
        const Pixel clear = integer ? Pixel{7, 3000, 0, 0} : Pixel{0.25f, 0.5f, 0.75f, 1.0f};
        const Pixel drawn = integer ? Pixel{4000, 9, 0, 0} : Pixel{1.0f, 0.25f, 0.0f, 1.0f};
        GraphicsPipelineDesc desc = pipelineDesc(integer ? solidUint : solid, {format}, positions3D(),
                                                 "solid " + std::string(toString(format)));
        const GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(colorPass(target, clear));
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, right);
            if (integer) {
                const uint32_t value[4] = {4000, 9, 0, 0};
                cmd.pushConstants(value, sizeof value);
            } else {
                cmd.pushConstants(drawn);
            }
            cmd.draw(6);
            cmd.endRenderPass();
        });
        requireImage(
            target.read(), [&](uint32_t x, uint32_t) { return stored(format, x == 0 ? clear : drawn); }, tol);
        if (integer && all.supportsSampleCount(format, 4)) {
            // Integer samples cannot be averaged: a resolve of one is refused (Vulkan forbids AVERAGE for
            // them).
            TextureDesc msaa{.format = format,
                             .width = 2,
                             .height = 1,
                             .samples = 4,
                             .usage = TextureUsage::RenderTarget,
                             .name = "multisampled IDs"};
            Texture samples = ctx.device.createTexture(msaa);
            RenderPassDesc resolve = colorPass(samples);
            resolve.colors[0].resolveTarget = &target;
            REQUIRE_FACET_ERROR(ctx.run([&](CommandList& cmd) { cmd.beginRenderPass(resolve); }),
                                ErrorCode::Unsupported,
                                "whose samples cannot be averaged into a resolve target");
        }
        if (integer) {
            REQUIRE_FACET_ERROR(
                ctx.run([&](CommandList& cmd) { cmd.beginRenderPass(colorPass(target, {1.5f})); }),
                ErrorCode::InvalidArgument, "is not a whole number from 0 to 16777216");
        }

        // Additive blending doubles what is there, or is refused at the pipeline.
        desc.blend = {BlendState::additive()};
        if (!caps.blend) {
            REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::Unsupported,
                                "cannot blend on this device (FormatCapabilities::blend)");
        } else {
            const GraphicsPipeline additive = ctx.device.createGraphicsPipeline(desc);
            const Pixel quarter{0.25f, 0.125f, 0.0625f, 0.5f};
            ctx.run([&](CommandList& cmd) {
                cmd.beginRenderPass(colorPass(target, quarter));
                cmd.bindPipeline(additive);
                cmd.bindVertexBuffer(0, quad);
                cmd.pushConstants(quarter);
                cmd.draw(6);
                cmd.endRenderPass();
            });
            // RGB10A2's two alpha bits cannot hold the cleared 0.5; its alpha is left out.
            requireImage(target.read(), everywhere(stored(format, {0.5f, 0.25f, 0.125f, 1.0f})), tol * 2,
                         format != Format::RGB10A2_UNORM);
        }

        // Sampled halfway between a texel of 0 and one of 1: linear filtering gives 0.5, or is refused.
        if (!caps.sampled || integer) continue;
        const GraphicsPipeline black =
            ctx.device.createGraphicsPipeline(pipelineDesc(solid, {format}, positions3D(), "halves"));
        const GraphicsPipeline probe = ctx.device.createGraphicsPipeline(
            pipelineDesc(sampler, {Format::RGBA32_FLOAT}, positions3D(), "probe"));
        Texture result = ctx.renderTarget(Format::RGBA32_FLOAT, 1, 1, 1, "probe result");
        CommandList cmd = ctx.device.createCommandList("filter");
        cmd.beginRenderPass(colorPass(target, {0, 0, 0, 0}));
        cmd.bindPipeline(black);
        cmd.bindVertexBuffer(0, left);
        cmd.pushConstants(Pixel{0, 0, 0, 0});
        cmd.draw(6);
        cmd.bindVertexBuffer(0, right);
        cmd.pushConstants(Pixel{1, 1, 1, 1});
        cmd.draw(6);
        cmd.endRenderPass();
        cmd.beginRenderPass(colorPass(result));
        cmd.bindPipeline(probe);
        cmd.bindVertexBuffer(0, quad);
        const float middle[2] = {0.5f, 0.5f};
        cmd.pushConstants(middle, sizeof middle);
        if (!caps.linearFilter) {
            REQUIRE_FACET_ERROR(
                cmd.bindTexture("image", target, linear), ErrorCode::Unsupported,
                "cannot be filtered linearly on this device (FormatCapabilities::linearFilter), "
                "but sampler 'linear' filters linearly");
            cmd.endRenderPass();
            ctx.device.submit(cmd);
            continue;
        }
        cmd.bindTexture("image", target, linear);
        cmd.draw(6);
        cmd.endRenderPass();
        ctx.device.submit(cmd);
        const uint32_t channels = formatInfo(format).channels;
        const Pixel half{0.5f, channels > 1 ? 0.5f : 0.0f, channels > 2 ? 0.5f : 0.0f,
                         channels > 3 ? 0.5f : 1.0f};
        requireImage(result.read(), everywhere(half), 2 * tol);
    }
}

CONFORMANCE_CASE("a depth format sampled through a linear sampler is refused where it cannot filter",
                 "[formats][capabilities][depth]") {
    const Shader sampler = ctx.shader("sample_point.glsl");
    const GraphicsPipeline probe = ctx.device.createGraphicsPipeline(
        pipelineDesc(sampler, {Format::RGBA32_FLOAT}, positions3D(), "probe"));
    TextureDesc desc{.format = Format::D32_FLOAT, .width = 2, .height = 2, .name = "shadow depth"};
    desc.usage = TextureUsage::Sampled | TextureUsage::RenderTarget;
    Texture depth = ctx.device.createTexture(desc);
    const Sampler linear = ctx.device.createSampler({.name = "linear"});
    const Sampler point = ctx.device.createSampler({.minFilter = Filter::Nearest,
                                                    .magFilter = Filter::Nearest,
                                                    .mipFilter = MipFilter::None,
                                                    .name = "point"});
    Texture result = ctx.renderTarget(Format::RGBA32_FLOAT, 1, 1);
    Buffer quad = ctx.vertexBuffer(kQuad3D);
    const bool filters = ctx.device.capabilities().format(Format::D32_FLOAT).linearFilter;
    ctx.run([&](CommandList& cmd) {
        RenderPassDesc clear;
        clear.depth = {.texture = &depth, .clearDepth = 0.25f};
        cmd.beginRenderPass(clear);
        cmd.endRenderPass();
        cmd.beginRenderPass(colorPass(result));
        cmd.bindPipeline(probe);
        cmd.bindVertexBuffer(0, quad);
        const float middle[2] = {0.5f, 0.5f};
        cmd.pushConstants(middle, sizeof middle);
        if (filters)
            cmd.bindTexture("image", depth, linear);
        else
            REQUIRE_FACET_ERROR(
                cmd.bindTexture("image", depth, linear), ErrorCode::Unsupported,
                "texture 'shadow depth' (D32_FLOAT) cannot be filtered linearly on this device");
        if (!filters) cmd.bindTexture("image", depth, point);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    CHECK(pixelAt(result.read(), 0, 0)[0] == 0.25f);
}

CONFORMANCE_CASE("a per-instance vertex buffer steps once every stepRate instances",
                 "[vertex][capabilities]") {
    const Capabilities& caps = ctx.device.capabilities();
    Shader shader = ctx.shader("instanced.glsl");
    VertexLayout layout;
    layout.buffers = {{sizeof(Vec2), false}, {sizeof(Vec2), true, 2}};
    layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, VertexFormat::Float2, 0}};
    GraphicsPipelineDesc desc = pipelineDesc(shader, {Format::RGBA32_FLOAT}, layout, "stepping");
    if (!caps.vertexStepRate) {
        REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::Unsupported,
                            "(Capabilities::vertexStepRate)");
        return;
    }
    const GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(desc);
    const std::vector<Vec2> square = pixelRect(0, 0, 4, 4, 16, 16);
    const Vec2 offsets[] = {{0, 0}, {0.5f, 0}, {1.0f, 0}};
    Buffer vbo = ctx.vertexBuffer(square.data(), square.size() * sizeof(Vec2));
    Buffer instances = ctx.vertexBuffer(offsets, "instance offsets");
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 16, 16);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.bindVertexBuffer(1, instances);
        cmd.draw(6, 6); // instances 0 and 1 at the first offset, 2 and 3 at the second, 4 and 5 at the third
        cmd.endRenderPass();
    });
    // Where two instances overlap, the later one is drawn last.
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t y) {
            if (y >= 4 || x >= 12) return rgba(0, 0, 0, 0);
            return rgba(float(2 * (x / 4) + 1) / 8.0f, 0, 0, 1);
        },
        0.0f);
    desc.vertexLayout.buffers[1].stepRate = 0;
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::InvalidArgument,
                        "vertex buffer slot 1 has a step rate of 0");
    desc.vertexLayout.buffers[1] = {sizeof(Vec2), false, 3};
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(desc), ErrorCode::InvalidArgument,
                        "step rates count instances");
}
