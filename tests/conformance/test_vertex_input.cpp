// Vertex attribute formats, index buffers, instancing and vertex-layout validation.
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

constexpr Vec2 kCoverAll[3] = {{-1, -1}, {3, -1}, {-1, 3}};

struct AttributeCase {
    VertexFormat format;
    std::vector<uint8_t> bytes; // one vertex's attribute
    Pixel expected;
};

template <class T>
std::vector<uint8_t> bytesOf(std::initializer_list<T> values) {
    std::vector<uint8_t> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.begin(), out.size());
    return out;
}

// Draws a triangle covering the 4x4 RGBA32F target whose three vertices all carry `c.bytes` at location 1.
TextureData drawAttribute(Context& ctx, const Shader& shader, const AttributeCase& c) {
    const uint32_t stride = static_cast<uint32_t>(c.bytes.size() < 4 ? 4 : c.bytes.size());
    std::vector<uint8_t> attribute(stride * 3, 0);
    for (int v = 0; v < 3; ++v) std::memcpy(&attribute[v * stride], c.bytes.data(), c.bytes.size());
    Buffer positions = ctx.vertexBuffer(kCoverAll, "positions");
    Buffer values = ctx.vertexBuffer(attribute.data(), attribute.size(), "attribute");
    VertexLayout layout;
    layout.buffers = {{sizeof(Vec2), false}, {stride, false}};
    layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, c.format, 0}};
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA32_FLOAT}, layout));
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 4, 4);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, positions);
        cmd.bindVertexBuffer(1, values);
        cmd.draw(3);
        cmd.endRenderPass();
    });
    return target.read();
}

} // namespace

CONFORMANCE_CASE("every float vertex format reaches the shader", "[vertex]") {
    Shader shader = ctx.shader("vertex_color.glsl");
    const AttributeCase cases[] = {
        {VertexFormat::Float, bytesOf<float>({0.25f}), rgba(0.25f, 0, 0, 1)},
        {VertexFormat::Float2, bytesOf<float>({0.25f, 0.5f}), rgba(0.25f, 0.5f, 0, 1)},
        {VertexFormat::Float3, bytesOf<float>({0.25f, 0.5f, 0.75f}), rgba(0.25f, 0.5f, 0.75f, 1)},
        {VertexFormat::Float4, bytesOf<float>({0.25f, 0.5f, 0.75f, 0.125f}),
         rgba(0.25f, 0.5f, 0.75f, 0.125f)},
        {VertexFormat::Half2, bytesOf<uint16_t>({0x3400, 0x3800}), rgba(0.25f, 0.5f, 0, 1)},
        {VertexFormat::Half4, bytesOf<uint16_t>({0x3400, 0x3800, 0x3A00, 0x3000}),
         rgba(0.25f, 0.5f, 0.75f, 0.125f)},
        {VertexFormat::UByte4Norm, bytesOf<uint8_t>({51, 102, 153, 255}), rgba(0.2f, 0.4f, 0.6f, 1)},
        {VertexFormat::Byte4Norm, bytesOf<int8_t>({64, -127, 127, -64}),
         rgba(64 / 127.0f, -1, 1, -64 / 127.0f)},
        {VertexFormat::UShort2Norm, bytesOf<uint16_t>({16384, 65535}), rgba(16384 / 65535.0f, 1, 0, 1)},
        {VertexFormat::Short2Norm, bytesOf<int16_t>({-32767, 16384}), rgba(-1, 16384 / 32767.0f, 0, 1)},
        {VertexFormat::UShort4Norm, bytesOf<uint16_t>({0, 65535, 32768, 13107}),
         rgba(0, 1, 32768 / 65535.0f, 13107 / 65535.0f)},
    };
    for (const AttributeCase& c : cases) {
        INFO("vertex format " << vertexFormatInfo(c.format).name);
        requireImage(drawAttribute(ctx, shader, c), everywhere(c.expected), 1e-5f);
    }
}

CONFORMANCE_CASE("integer vertex formats reach the shader unconverted", "[vertex]") {
    Shader unsignedShader = ctx.shader("vertex_uint.glsl");
    Shader signedShader = ctx.shader("vertex_uint.glsl", {{"SIGNED"}});
    const AttributeCase unsignedCases[] = {
        {VertexFormat::UByte4, bytesOf<uint8_t>({1, 2, 3, 200}), rgba(1, 2, 3, 200)},
        {VertexFormat::UShort2, bytesOf<uint16_t>({7, 60000}), rgba(7, 60000, 0, 1)},
        {VertexFormat::UInt, bytesOf<uint32_t>({123456}), rgba(123456, 0, 0, 1)},
        {VertexFormat::UInt2, bytesOf<uint32_t>({5, 16000000}), rgba(5, 16000000, 0, 1)},
        {VertexFormat::UInt4, bytesOf<uint32_t>({1, 2, 3, 4000000}), rgba(1, 2, 3, 4000000)},
    };
    for (const AttributeCase& c : unsignedCases) {
        INFO("vertex format " << vertexFormatInfo(c.format).name);
        requireImage(drawAttribute(ctx, unsignedShader, c), everywhere(c.expected), 0.0f);
    }
    const AttributeCase signedCases[] = {
        {VertexFormat::Int, bytesOf<int32_t>({-5}), rgba(-5, 0, 0, 1)},
        {VertexFormat::Int4, bytesOf<int32_t>({-1, 2, -3, 100000}), rgba(-1, 2, -3, 100000)},
    };
    for (const AttributeCase& c : signedCases) {
        INFO("vertex format " << vertexFormatInfo(c.format).name);
        requireImage(drawAttribute(ctx, signedShader, c), everywhere(c.expected), 0.0f);
    }
}

CONFORMANCE_CASE("indexed draws with 16-bit and 32-bit indices, first index and vertex offset",
                 "[vertex][indexed]") {
    Shader shader = ctx.shader("solid.glsl");
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
    // Four decoys far outside the target, then the corners of the pixel rectangle (4,2)-(12,6) of 16x8.
    auto corner = [](float x, float y) { return Vec3{ndcX(x, 16), ndcY(y, 8), 0}; };
    const Vec3 vertices[] = {{9, 9, 0},    {9, 9, 0},     {9, 9, 0},     {9, 9, 0},
                             corner(4, 6), corner(12, 6), corner(12, 2), corner(4, 2)};
    const uint16_t indices16[] = {4, 5, 6, 4, 6, 7};
    const uint32_t indices32[] = {3, 3, 3, 0, 1, 2, 0, 2, 3};
    Buffer vbo = ctx.vertexBuffer(vertices);
    Buffer ibo16 = ctx.device.createBuffer({sizeof indices16, BufferUsage::Index, "indices16"}, indices16);
    Buffer ibo32 = ctx.device.createBuffer({sizeof indices32, BufferUsage::Index, "indices32"}, indices32);
    for (bool wide : {false, true}) {
        INFO((wide ? "32-bit indices" : "16-bit indices"));
        Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 16, 8);
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(colorPass(target, rgba(0, 0, 0, 1)));
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, vbo);
            cmd.pushConstants(rgba(0, 1, 0));
            if (wide) {
                cmd.bindIndexBuffer(ibo32, IndexType::UInt32);
                cmd.drawIndexed(6, 1, 3, 4); // skip the three decoy indices, add 4 to every index
            } else {
                cmd.bindIndexBuffer(ibo16, IndexType::UInt16);
                cmd.drawIndexed(6);
            }
            cmd.endRenderPass();
        });
        requireImage(
            target.read(),
            [](uint32_t x, uint32_t y) {
                return x >= 4 && x < 12 && y >= 2 && y < 6 ? rgba(0, 1, 0) : rgba(0, 0, 0);
            },
            0.0f);
    }
}

CONFORMANCE_CASE("instanced draws step per-instance attributes from the first instance",
                 "[vertex][instanced]") {
    Shader shader = ctx.shader("instanced.glsl");
    VertexLayout layout;
    layout.buffers = {{sizeof(Vec2), false}, {sizeof(Vec2), true}};
    layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 1, VertexFormat::Float2, 0}};
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA32_FLOAT}, layout));
    const std::vector<Vec2> quad = pixelRect(0, 0, 4, 4, 16, 16);
    const Vec2 offsets[] = {{0, 0}, {0.5f, 0}, {1.0f, 0}, {1.5f, 0}, {0, -0.5f}};
    Buffer vbo = ctx.vertexBuffer(quad.data(), quad.size() * sizeof(Vec2));
    Buffer instances = ctx.vertexBuffer(offsets, "instance offsets");
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, 16, 16);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.bindVertexBuffer(1, instances);
        cmd.draw(6, 3, 0, 2); // instances 2, 3 and 4
        cmd.endRenderPass();
    });
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t y) {
            if (y < 4 && x >= 8 && x < 12) return rgba(2 / 8.0f, 0, 0, 1);
            if (y < 4 && x >= 12) return rgba(3 / 8.0f, 0, 0, 1);
            if (y >= 4 && y < 8 && x < 4) return rgba(4 / 8.0f, 0, 0, 1);
            return rgba(0, 0, 0, 0);
        },
        0.0f);
}

CONFORMANCE_CASE("a vertex layout that does not match the shader is rejected", "[vertex][validation]") {
    Shader shader = ctx.shader("vertex_color.glsl");
    VertexLayout missing = positions2D();
    REQUIRE_FACET_ERROR(
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, missing)),
        ErrorCode::InvalidArgument, "location 1 has no vertex attribute");
    VertexLayout wrongType = positions2D();
    wrongType.attributes.push_back({1, 0, VertexFormat::UInt4, 0});
    REQUIRE_FACET_ERROR(
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, wrongType)),
        ErrorCode::InvalidArgument, "does not match the type of 'inValue'");
    VertexLayout noBuffer = positions2D();
    noBuffer.attributes.push_back({1, 3, VertexFormat::Float4, 0});
    REQUIRE_FACET_ERROR(
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, noBuffer)),
        ErrorCode::InvalidArgument, "buffer slot 3");
}
