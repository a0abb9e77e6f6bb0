// Compute pipelines, storage buffers and images, atomics, and what Facet orders between dispatches and the
// draws and transfers around them.
#include "conformance_helpers.hpp"

#include <cstring>
#include <numeric>

using namespace facet;
using namespace facet::test;

namespace {

constexpr BufferUsage kStorage = BufferUsage::Storage | BufferUsage::TransferSrc | BufferUsage::TransferDst;

std::vector<uint32_t> words(const Buffer& buffer, uint64_t offset = 0, uint64_t size = Buffer::kWholeSize) {
    const std::vector<std::byte> bytes = buffer.read(offset, size);
    std::vector<uint32_t> out(bytes.size() / 4);
    std::memcpy(out.data(), bytes.data(), out.size() * 4);
    return out;
}

ComputePipeline computePipeline(Context& ctx, const std::string& file) {
    const Shader shader = ctx.shader(file);
    return ctx.device.createComputePipeline({&shader, file});
}

// The fill shader's uniform block: scale, base.
Buffer fillParams(Context& ctx, uint32_t scale, uint32_t base) {
    const uint32_t params[4] = {scale, base, 0, 0};
    return ctx.device.createBuffer({sizeof params, BufferUsage::Uniform, "params"}, params);
}

// `count` quads of six vertices each; quad d covers columns 4d..4d+3 of a 12x4 target.
Buffer columnQuads(Context& ctx, uint32_t count) {
    std::vector<Vec2> quads;
    for (uint32_t d = 0; d < count; ++d) {
        const std::vector<Vec2> q = pixelRect(float(4 * d), 0, float(4 * d + 4), 4, 12, 4);
        quads.insert(quads.end(), q.begin(), q.end());
    }
    return ctx.vertexBuffer(quads.data(), quads.size() * sizeof(Vec2), "column quads");
}

} // namespace

CONFORMANCE_CASE("a dispatch writes a storage buffer read back on the host", "[compute][storage]") {
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    REQUIRE(fill.workgroupSize() == std::array<uint32_t, 3>{64, 1, 1});
    constexpr uint32_t count = 1000;
    Buffer values = ctx.device.createBuffer({count * 4, kStorage, "values"});
    Buffer params = fillParams(ctx, 3, 7);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.bindStorageBuffer("outputs", values);
        cmd.pushConstants(count);
        cmd.dispatch((count + 63) / 64);
        CHECK(cmd.stats().dispatches == 1);
    });
    const std::vector<uint32_t> got = words(values);
    for (uint32_t i = 0; i < count; ++i) REQUIRE(got[i] == i * 3 + 7);
}

CONFORMANCE_CASE("storage buffers bind at offsets that honour the device's alignment", "[compute][storage]") {
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    const uint32_t alignment = ctx.device.capabilities().limits.storageBufferOffsetAlignment;
    REQUIRE(alignment >= 1);
    constexpr uint32_t count = 64;
    Buffer values = ctx.device.createBuffer({alignment * 2 + count * 4, kStorage, "values"});
    ctx.run([&](CommandList& cmd) { cmd.fillBuffer(values, 0, Buffer::kWholeSize, 0xdeadbeef); });
    Buffer params = fillParams(ctx, 1, 100);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.bindStorageBuffer(0, 1, values, alignment * 2, count * 4);
        cmd.pushConstants(count);
        cmd.dispatch(1);
    });
    const std::vector<uint32_t> got = words(values);
    for (uint32_t i = 0; i < alignment * 2 / 4; ++i) REQUIRE(got[i] == 0xdeadbeef);
    for (uint32_t i = 0; i < count; ++i) REQUIRE(got[alignment * 2 / 4 + i] == 100 + i);
    if (alignment > 4) {
        CommandList cmd = ctx.device.createCommandList("misaligned");
        cmd.bindComputePipeline(fill);
        REQUIRE_FACET_ERROR(cmd.bindStorageBuffer("outputs", values, 4), ErrorCode::InvalidArgument,
                            "is not a multiple of");
    }
}

CONFORMANCE_CASE("a histogram with atomics and a shared-memory prefix sum match the CPU",
                 "[compute][atomics]") {
    const ComputePipeline histogram = computePipeline(ctx, "compute_histogram.glsl");
    const ShaderReflection& r = histogram.reflection();
    REQUIRE(r.sharedMemoryBytes == 256 * 4);
    REQUIRE(r.findStorageBlock("Input"));
    CHECK_FALSE(r.findStorageBlock("Input")->writable);
    CHECK(r.findStorageBlock("Input")->runtimeArrayStride == 4);
    CHECK_FALSE(r.findStorageBlock("Prefix")->readable);
    constexpr uint32_t blocks = 8, count = blocks * 256;
    std::vector<uint32_t> input(count);
    uint32_t state = 0x12345678;
    for (uint32_t& w : input) {
        state ^= state << 13, state ^= state >> 17, state ^= state << 5;
        w = state % 1000;
    }
    Buffer in = ctx.device.createBuffer({count * 4, kStorage, "input"}, input.data());
    Buffer bins = ctx.device.createBuffer({16 * 4, kStorage, "bins"});
    Buffer prefix = ctx.device.createBuffer({count * 4, kStorage, "prefix"});
    ctx.run([&](CommandList& cmd) {
        cmd.fillBuffer(bins, 0, Buffer::kWholeSize, 0);
        cmd.bindComputePipeline(histogram);
        cmd.bindStorageBuffer("inputs", in);
        cmd.bindStorageBuffer("histogram", bins);
        cmd.bindStorageBuffer("prefix", prefix);
        cmd.dispatch(blocks);
    });
    std::vector<uint32_t> expectedBins(16, 0), expectedPrefix(count);
    for (uint32_t i = 0; i < count; ++i) {
        ++expectedBins[input[i] & 15];
        expectedPrefix[i] = input[i] + (i % 256 ? expectedPrefix[i - 1] : 0);
    }
    REQUIRE(words(bins) == expectedBins);
    REQUIRE(words(prefix) == expectedPrefix);
}

CONFORMANCE_CASE("a dispatch writes the vertices and the indirect arguments of a draw",
                 "[compute][indirect]") {
    const ComputePipeline generate = computePipeline(ctx, "compute_vertices.glsl");
    const Shader shader = ctx.shader("storage_vertex.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer vertices =
        ctx.device.createBuffer({6 * sizeof(Vec2), BufferUsage::Storage | BufferUsage::Vertex, "vertices"});
    Buffer arguments = ctx.device.createBuffer(
        {sizeof(DrawIndirectCommand), BufferUsage::Storage | BufferUsage::Indirect, "arguments"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 16, 16);
    const float bounds[4] = {-0.5f, -1.0f, 1.0f, 0.5f}; // pixels x 4..15, y 4..15
    uint32_t barriers = 0;
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(generate);
        cmd.bindStorageBuffer("vertices", vertices);
        cmd.bindStorageBuffer("arguments", arguments);
        cmd.pushConstants(bounds);
        cmd.dispatch(1);
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(draw);
        cmd.bindVertexBuffer(0, vertices);
        cmd.drawIndirect(arguments);
        cmd.endRenderPass();
        barriers = cmd.stats().barriers;
    });
    CHECK(barriers == 1); // one, before the render pass: nothing else needed ordering
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t y) { return x >= 4 && y >= 4 ? rgba(0.25f, 1, 0) : rgba(0, 0, 0, 0); },
        1.0f / 255);
}

CONFORMANCE_CASE("dispatchIndirect and drawIndirectCount read arguments a dispatch wrote",
                 "[compute][indirect]") {
    const Capabilities& caps = ctx.device.capabilities();
    const ComputePipeline arguments = computePipeline(ctx, "compute_dispatch_args.glsl");
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    const Shader shader = ctx.shader("storage_vertex.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    constexpr uint32_t drawCount = 3;
    Buffer dispatchArgs =
        ctx.device.createBuffer({sizeof(DispatchIndirectCommand),
                                 BufferUsage::Storage | BufferUsage::Indirect, "dispatch arguments"});
    Buffer drawArgs =
        ctx.device.createBuffer({16 + 4 * sizeof(DrawIndirectCommand),
                                 BufferUsage::Storage | BufferUsage::Indirect, "draw arguments"});
    Buffer vertices = columnQuads(ctx, 4);
    Buffer values = ctx.device.createBuffer({256 * 4, kStorage, "values"});
    Buffer params = fillParams(ctx, 2, 1);
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 12, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(arguments);
        cmd.bindStorageBuffer("dispatch", dispatchArgs);
        cmd.bindStorageBuffer("draws", drawArgs);
        const uint32_t push[2] = {2, drawCount};
        cmd.pushConstants(push);
        cmd.dispatch(1);
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.bindStorageBuffer("outputs", values);
        cmd.pushConstants(128u);
        cmd.dispatchIndirect(dispatchArgs); // 2 groups of 64
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(draw);
        cmd.bindVertexBuffer(0, vertices);
        if (caps.drawIndirectCount)
            cmd.drawIndirectCount(drawArgs, 16, drawArgs, 0, 4);
        else
            REQUIRE_FACET_ERROR(cmd.drawIndirectCount(drawArgs, 16, drawArgs, 0, 4), ErrorCode::Unsupported,
                                "drawIndirectCount");
        cmd.endRenderPass();
    });
    const std::vector<uint32_t> got = words(values, 0, 128 * 4);
    for (uint32_t i = 0; i < 128; ++i) REQUIRE(got[i] == 2 * i + 1);
    if (!caps.drawIndirectCount) return;
    // Three draws, instance d for quad d; the fourth quad is beyond the count.
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t) {
            const uint32_t d = x / 4;
            return d < drawCount ? rgba(0.25f * float(d + 1), 1, 0) : rgba(0, 0, 0, 0);
        },
        1.0f / 255);
}

CONFORMANCE_CASE("multi-draw indirect draws each record with its own first vertex and instance",
                 "[indirect]") {
    const Shader shader = ctx.shader("storage_vertex.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer vertices = columnQuads(ctx, 3);
    // Indexed: quad d's six vertices through indices 0..5 offset by vertexOffset 6d; drawn in reverse order,
    // with a padded stride.
    const uint16_t indices[6] = {0, 1, 2, 3, 4, 5};
    Buffer indexBuffer = ctx.device.createBuffer({sizeof indices, BufferUsage::Index, "indices"}, indices);
    struct Padded {
        DrawIndexedIndirectCommand command;
        uint32_t padding[3];
    };
    const Padded records[3] = {{{6, 1, 0, 12, 2}, {}}, {{6, 1, 0, 6, 1}, {}}, {{6, 1, 0, 0, 0}, {}}};
    Buffer arguments = ctx.device.createBuffer({sizeof records, BufferUsage::Indirect, "arguments"}, records);
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 12, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(draw);
        cmd.bindVertexBuffer(0, vertices);
        cmd.bindIndexBuffer(indexBuffer, IndexType::UInt16);
        cmd.drawIndexedIndirect(arguments, 0, 3, sizeof(Padded));
        cmd.endRenderPass();
        CHECK(cmd.stats().draws == 1);
    });
    requireImage(
        target.read(), [](uint32_t x, uint32_t) { return rgba(0.25f * float(x / 4 + 1), 1, 0); }, 1.0f / 255);
}

CONFORMANCE_CASE("a storage image written by a dispatch is sampled by a fragment shader",
                 "[compute][storage-image]") {
    const ComputePipeline gradient = computePipeline(ctx, "compute_image.glsl");
    REQUIRE(gradient.reflection().storageImages.size() == 1);
    CHECK(gradient.reflection().storageImages[0].format == Format::RGBA16_FLOAT);
    CHECK_FALSE(gradient.reflection().storageImages[0].readable);
    Texture image = ctx.device.createTexture(
        {.format = Format::RGBA16_FLOAT,
         .width = 16,
         .height = 16,
         .mipLevels = 2,
         .usage = TextureUsage::Storage | TextureUsage::Sampled | TextureUsage::TransferSrc,
         .name = "gradient"});
    const Shader shader = ctx.shader("sample_storage.glsl");
    const GraphicsPipeline sample =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA32_FLOAT}, positions2D()));
    const Sampler nearest = ctx.device.createSampler(
        {.minFilter = Filter::Nearest, .magFilter = Filter::Nearest, .mipFilter = MipFilter::None});
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 16, 16);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(gradient);
        cmd.bindStorageTexture("target", image, 1); // mip 1 first: 8x8
        cmd.dispatch(1, 1);
        cmd.bindStorageTexture("target", image, 0);
        cmd.dispatch(2, 2);
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(sample);
        cmd.bindVertexBuffer(0, quad);
        cmd.bindTexture("source", image, nearest);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    auto gradientAt = [](uint32_t size) {
        return [size](uint32_t x, uint32_t y) {
            return rgba((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size), 0.25f);
        };
    };
    requireImage(target.read(), gradientAt(16), 1e-3f);
    requireImage(image.read(1), gradientAt(8), 1e-3f);
}

CONFORMANCE_CASE("image atomics on an R32UI storage texture count every invocation", "[compute][atomics]") {
    const ComputePipeline count = computePipeline(ctx, "compute_image_atomics.glsl");
    Texture counters = ctx.device.createTexture(
        {.format = Format::R32_UINT,
         .width = 16,
         .height = 4,
         .usage = TextureUsage::Storage | TextureUsage::TransferSrc | TextureUsage::TransferDst,
         .name = "counters"});
    const std::vector<uint32_t> zeros(16 * 4, 0);
    counters.upload(zeros.data(), zeros.size() * 4);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(count);
        cmd.bindStorageTexture("counters", counters);
        cmd.dispatch(1, 4); // 16 x 4 invocations; invocation x adds 1 to texels 0..x of its row
        cmd.dispatch(1, 4); // twice: the second dispatch must see the first one's counts
    });
    const TextureData data = counters.read();
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            uint32_t v = 0;
            std::memcpy(&v, &data.bytes[(y * 16 + x) * 4], 4);
            REQUIRE(v == 2 * (16 - x));
        }
}

CONFORMANCE_CASE("dependent dispatches are ordered and independent ones are not", "[compute][hazards]") {
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    Buffer a = ctx.device.createBuffer({256, kStorage, "a"});
    Buffer b = ctx.device.createBuffer({256, kStorage, "b"});
    Buffer params = fillParams(ctx, 1, 0);
    Buffer copy = ctx.device.createBuffer({256, kStorage, "copy"});
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.pushConstants(64u);
        cmd.bindStorageBuffer("outputs", a);
        cmd.dispatch(1);
        cmd.bindStorageBuffer("outputs", b);
        cmd.dispatch(1); // independent of the first
        CHECK(cmd.stats().barriers == 0);
        cmd.dispatch(1); // writes b again: ordered after the second
        CHECK(cmd.stats().barriers == 1);
        cmd.copyBuffer(a, 0, copy, 0, 256); // reads a dispatch's output: ordered
        CHECK(cmd.stats().barriers == 2);
    });
    std::vector<uint32_t> expected(64);
    std::iota(expected.begin(), expected.end(), 0u);
    REQUIRE(words(copy) == expected);
    REQUIRE(words(b) == expected);
}

CONFORMANCE_CASE("storage written by a fragment shader is read by a later dispatch", "[compute][storage]") {
    const Shader shader = ctx.shader("fragment_storage.glsl");
    const GraphicsPipeline count =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer counter = ctx.device.createBuffer({4, kStorage, "counter"});
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad);
    Buffer copy = ctx.device.createBuffer({4, kStorage, "copy"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 8, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.fillBuffer(counter, 0, 4, 0);
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(count);
        cmd.bindVertexBuffer(0, quad);
        cmd.bindStorageBuffer("counter", counter);
        cmd.draw(6);
        cmd.endRenderPass();
        cmd.copyBuffer(counter, 0, copy, 0, 4);
    });
    REQUIRE(words(copy) == std::vector<uint32_t>{32});
}

CONFORMANCE_CASE("copies of storage-written buffers and textures hold the same contents",
                 "[compute][handles]") {
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    const ComputePipeline gradient = computePipeline(ctx, "compute_image.glsl");
    Buffer values = ctx.device.createBuffer({256, kStorage, "values"});
    Buffer params = fillParams(ctx, 5, 1);
    Texture image = ctx.device.createTexture(
        {.format = Format::RGBA16_FLOAT,
         .width = 8,
         .height = 8,
         .usage = TextureUsage::Storage | TextureUsage::TransferSrc | TextureUsage::TransferDst,
         .name = "image"});
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.bindStorageBuffer("outputs", values);
        cmd.pushConstants(64u);
        cmd.dispatch(1);
        cmd.bindComputePipeline(gradient);
        cmd.bindStorageTexture("target", image);
        cmd.dispatch(1, 1);
    });
    const Buffer valuesCopy = values;
    const Texture imageCopy = image;
    REQUIRE(valuesCopy.read() == values.read());
    REQUIRE(imageCopy.read().bytes == image.read().bytes);
    // The copies are separate objects: writing the original leaves them as they were.
    const std::vector<std::byte> before = valuesCopy.read();
    ctx.run([&](CommandList& cmd) { cmd.fillBuffer(values, 0, Buffer::kWholeSize, 0); });
    REQUIRE(valuesCopy.read() == before);
    REQUIRE(words(values) == std::vector<uint32_t>(64, 0));
}

CONFORMANCE_CASE("fillBuffer sets a range to a repeated word", "[transfer]") {
    Buffer buffer =
        ctx.device.createBuffer({64, BufferUsage::TransferSrc | BufferUsage::TransferDst, "buffer"});
    ctx.run([&](CommandList& cmd) {
        cmd.fillBuffer(buffer, 0, Buffer::kWholeSize, 0x01020304);
        cmd.fillBuffer(buffer, 16, 8, 0xffffffff);
    });
    std::vector<uint32_t> expected(16, 0x01020304);
    expected[4] = expected[5] = 0xffffffff;
    REQUIRE(words(buffer) == expected);
    CommandList cmd = ctx.device.createCommandList("misuse");
    REQUIRE_FACET_ERROR(cmd.fillBuffer(buffer, 2, 4, 0), ErrorCode::InvalidArgument, "multiples of 4");
    REQUIRE_FACET_ERROR(cmd.fillBuffer(buffer, 60, 8, 0), ErrorCode::InvalidArgument, "overruns");
}

CONFORMANCE_CASE("debug groups and labels nest and must be closed before submit", "[debug]") {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.pushDebugGroup("frame");
        cmd.insertDebugLabel("start");
        cmd.pushDebugGroup("pass");
        cmd.beginRenderPass(colorPass(target));
        cmd.endRenderPass();
        cmd.popDebugGroup();
        cmd.popDebugGroup();
    });
    CommandList cmd = ctx.device.createCommandList("unbalanced");
    REQUIRE_FACET_ERROR(cmd.popDebugGroup(), ErrorCode::InvalidUsage, "no open debug group");
    cmd.pushDebugGroup("left open");
    REQUIRE_FACET_ERROR(ctx.device.submit(cmd), ErrorCode::InvalidUsage, "debug group(s) still open");
    cmd.popDebugGroup();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("storage images of every dimension take writes per layer, slice and face",
                 "[compute][storage-image]") {
    struct Shape {
        TextureDesc desc;
        std::vector<ShaderDefine> features;
    };
    const TextureUsage usage = TextureUsage::Storage | TextureUsage::TransferSrc;
    std::vector<Shape> shapes = {
        {{.type = TextureType::Texture2DArray,
          .width = 4,
          .height = 4,
          .layers = 3,
          .usage = usage,
          .name = "array"},
         {}},
        {{.type = TextureType::Texture3D,
          .width = 4,
          .height = 4,
          .depth = 3,
          .usage = usage,
          .name = "volume"},
         {{"VOLUME"}}},
        {{.type = TextureType::Cube, .width = 4, .height = 4, .layers = 6, .usage = usage, .name = "cube"},
         {{"CUBE"}}},
    };
    for (const Shape& shape : shapes) {
        INFO(shape.desc.name);
        const Shader shader = ctx.shader("compute_dimensions.glsl", shape.features);
        const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, shape.desc.name});
        Texture image = ctx.device.createTexture(shape.desc);
        const uint32_t layers = layerCount(shape.desc, 0);
        ctx.run([&](CommandList& cmd) {
            cmd.bindComputePipeline(pipeline);
            cmd.bindStorageTexture("target", image);
            cmd.dispatch(1, 1, layers);
        });
        for (uint32_t z = 0; z < layers; ++z) {
            const TextureData data = image.read(0, z);
            for (uint32_t y = 0; y < 4; ++y)
                for (uint32_t x = 0; x < 4; ++x) {
                    const size_t at = (y * 4 + x) * 4;
                    REQUIRE(std::to_integer<uint32_t>(data.bytes[at]) == x);
                    REQUIRE(std::to_integer<uint32_t>(data.bytes[at + 1]) == y);
                    REQUIRE(std::to_integer<uint32_t>(data.bytes[at + 2]) == z);
                }
        }
    }
}

CONFORMANCE_CASE("a vertex shader pulls its positions from a storage buffer a dispatch wrote",
                 "[compute][storage]") {
    const ComputePipeline generate = computePipeline(ctx, "compute_vertices.glsl");
    const Shader shader = ctx.shader("vertex_pulling.glsl");
    const GraphicsPipeline pull =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, {}));
    REQUIRE(pull.reflection().storageBlocks.size() == 1);
    Buffer positions = ctx.device.createBuffer({6 * sizeof(Vec2), BufferUsage::Storage, "positions"});
    Buffer unused = ctx.device.createBuffer({sizeof(DrawIndirectCommand), BufferUsage::Storage, "arguments"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8);
    const float bounds[4] = {-1, -1, 0, 0}; // the bottom-left quarter
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(generate);
        cmd.bindStorageBuffer("vertices", positions);
        cmd.bindStorageBuffer("arguments", unused);
        cmd.pushConstants(bounds);
        cmd.dispatch(1);
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pull);
        cmd.bindStorageBuffer("positions", positions);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t y) { return x < 4 && y >= 4 ? rgba(1, 0.5f, 0) : rgba(0, 0, 0, 0); },
        1.0f / 255);
}

CONFORMANCE_CASE("a compute shader samples a texture with a sampler", "[compute][texture]") {
    const ComputePipeline sample = computePipeline(ctx, "compute_sample.glsl");
    std::vector<std::byte> texels(4 * 4 * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = std::byte(uint8_t(i * 3));
    Texture texture = ctx.device.createTexture({.width = 4, .height = 4, .name = "texels"});
    texture.upload(texels.data(), texels.size());
    const Sampler nearest = ctx.device.createSampler(
        {.minFilter = Filter::Nearest, .magFilter = Filter::Nearest, .mipFilter = MipFilter::None});
    Buffer result = ctx.device.createBuffer({16 * 16, kStorage, "result"});
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(sample);
        cmd.bindTexture("source", texture, nearest);
        cmd.bindStorageBuffer("result", result);
        cmd.dispatch(1, 1);
    });
    const std::vector<std::byte> bytes = result.read();
    for (size_t i = 0; i < texels.size(); ++i) {
        float v = 0;
        std::memcpy(&v, &bytes[i * 4], 4);
        REQUIRE(std::abs(v - float(std::to_integer<uint8_t>(texels[i])) / 255.0f) < 1e-6f);
    }
}

CONFORMANCE_CASE("a GPU timer measures a dispatch", "[compute][timer]") {
    if (!ctx.device.capabilities().timestamps) return;
    const ComputePipeline fill = computePipeline(ctx, "compute_fill.glsl");
    Buffer values = ctx.device.createBuffer({64 * 1024 * 4, kStorage, "values"});
    Buffer params = fillParams(ctx, 1, 0);
    GpuTimer timer = ctx.device.createGpuTimer("dispatch");
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(fill);
        cmd.bindUniformBuffer("Params", params);
        cmd.bindStorageBuffer("outputs", values);
        cmd.pushConstants(64u * 1024u);
        cmd.beginTimer(timer);
        cmd.dispatch(1024);
        cmd.endTimer(timer);
    });
    const double ms = timer.elapsedMilliseconds();
    CHECK(ms >= 0.0);
    CHECK(ms < 60000.0);
    CHECK(words(values, 4 * 65535, 4) == std::vector<uint32_t>{65535});
}

CONFORMANCE_CASE("a buffer a dispatch wrote is read by a draw as a uniform block", "[compute][hazards]") {
    const ComputePipeline write = computePipeline(ctx, "compute_uniform.glsl");
    const Shader shader = ctx.shader("uniform_colour.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer colour = ctx.device.createBuffer({16, BufferUsage::Storage | BufferUsage::Uniform, "colour"});
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad);
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    ctx.run([&](CommandList& cmd) {
        for (const Pixel& value :
             {rgba(1, 0, 0), rgba(0.2f, 0.4f, 0.8f)}) { // the second overwrites the first
            cmd.bindComputePipeline(write);
            cmd.bindStorageBuffer("colour", colour);
            cmd.pushConstants(value);
            cmd.dispatch(1);
        }
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(draw);
        cmd.bindVertexBuffer(0, quad);
        cmd.bindUniformBuffer("Colour", colour);
        cmd.draw(6);
        cmd.endRenderPass();
        CHECK(cmd.stats().barriers == 2); // write after write, then before the pass
    });
    requireImage(target.read(), everywhere(rgba(0.2f, 0.4f, 0.8f)), 1.0f / 255);
}

CONFORMANCE_CASE("drawIndexedIndirectCount draws the records and the count a dispatch wrote",
                 "[compute][indirect]") {
    const Capabilities& caps = ctx.device.capabilities();
    const ComputePipeline arguments = computePipeline(ctx, "compute_indexed_args.glsl");
    const Shader shader = ctx.shader("storage_vertex.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer vertices = columnQuads(ctx, 3);
    const uint16_t indices[6] = {0, 1, 2, 3, 4, 5};
    Buffer indexBuffer = ctx.device.createBuffer({sizeof indices, BufferUsage::Index, "indices"}, indices);
    // The count, then records at offset 4 with the std430 stride of 20 bytes.
    Buffer records = ctx.device.createBuffer({4 + 3 * sizeof(DrawIndexedIndirectCommand),
                                              BufferUsage::Storage | BufferUsage::Indirect, "records"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 12, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.bindComputePipeline(arguments);
        cmd.bindStorageBuffer("draws", records);
        cmd.pushConstants(2u);
        cmd.dispatch(1);
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(draw);
        cmd.bindVertexBuffer(0, vertices);
        cmd.bindIndexBuffer(indexBuffer, IndexType::UInt16);
        if (caps.drawIndirectCount)
            cmd.drawIndexedIndirectCount(records, 4, records, 0, 3);
        else
            REQUIRE_FACET_ERROR(cmd.drawIndexedIndirectCount(records, 4, records, 0, 3),
                                ErrorCode::Unsupported, "drawIndirectCount");
        cmd.endRenderPass();
    });
    if (!caps.drawIndirectCount) return;
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t) {
            const uint32_t d = x / 4;
            return d < 2 ? rgba(0.25f * float(d + 1), 1, 0) : rgba(0, 0, 0, 0);
        },
        1.0f / 255);
}

CONFORMANCE_CASE("push constants of every shape reach the shader, as plain uniforms or through a buffer",
                 "[compute][push-constants]") {
    for (const bool padded : {false, true}) {
        INFO((padded ? "a 3-row matrix (storage-buffer emulation on OpenGL)" : "4-row matrix and vectors"));
        const Shader shader = ctx.shader("push_shapes.glsl", padded ? std::vector<ShaderDefine>{{"PADDED"}}
                                                                    : std::vector<ShaderDefine>{});
        REQUIRE(shader.reflection().pushConstants->glUniforms() == !padded);
        const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, "push shapes"});
        // The block's bytes as std430 lays them out: the matrix's columns (padded to 16 bytes when 3 rows),
        // two colours, a pair, an int, a uint, a float.
        std::array<float, 32> block{};
        std::vector<float> expected(29, 0.0f);
        for (int i = 0; i < 16; ++i) {
            const bool present = !padded || (i % 4 < 3 && i < 12);
            block[size_t(i)] = present ? 1.5f + float(i) : 0.0f;
            expected[size_t(i)] = block[size_t(i)];
        }
        const size_t colours = padded ? 12 : 16;
        for (size_t i = 0; i < 8; ++i) expected[16 + i] = block[colours + i] = 0.25f * float(i) - 1.0f;
        expected[24] = block[colours + 8] = 7.0f;
        expected[25] = block[colours + 9] = -3.5f;
        const int32_t signedValue = -42;
        const uint32_t count = 4000000000u;
        std::memcpy(&block[colours + 10], &signedValue, 4);
        std::memcpy(&block[colours + 11], &count, 4);
        block[colours + 12] = 0.125f;
        expected[26] = -42.0f, expected[27] = float(count), expected[28] = 0.125f;
        Buffer out = ctx.device.createBuffer({29 * 4, kStorage, "values"});
        auto dispatch = [&] {
            ctx.run([&](CommandList& cmd) {
                cmd.bindComputePipeline(pipeline);
                cmd.bindStorageBuffer("outputs", out);
                cmd.pushConstants(block.data(), shader.reflection().pushConstants->size);
                cmd.dispatch(1);
            });
            const std::vector<std::byte> bytes = out.read();
            std::vector<float> got(29);
            std::memcpy(got.data(), bytes.data(), got.size() * 4);
            return got;
        };
        CHECK(dispatch() == expected);
        // One member changed, in a new command list: OpenGL sets only that member again, and the shader sees
        // it beside the others it kept.
        expected[28] = block[colours + 12] = 0.5f;
        CHECK(dispatch() == expected);
    }
}
