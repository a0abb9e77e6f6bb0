// Every invalid field of the compute, storage and indirect descriptions and commands is refused with an
// error that names the object and what is wrong (docs/reliability.md lists the cases).
#include "conformance_helpers.hpp"

using namespace facet;
using namespace facet::test;

namespace {

Shader compile(Context& ctx, const std::string& source, const std::string& name) {
    return ctx.device.createShader(
        ctx.device.shaderCompiler().compileSource(source, name, {}, ctx.device.shaderTarget()));
}

constexpr const char* kTwoBindings = R"(
#shader comp
layout(local_size_x = 1) in;
layout(set = 0, binding = 0) uniform Params { uint value; } params;
layout(std430, set = 0, binding = 1) buffer Data { uint values[]; } data;
void main() { data.values[0] = params.value; }
)";

} // namespace

CONFORMANCE_CASE("dispatch misuse is reported clearly", "[compute][validation]") {
    const Shader shader = compile(ctx, kTwoBindings, "two_bindings.glsl");
    const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, "two bindings"});
    Buffer params = ctx.device.createBuffer({16, BufferUsage::Uniform | BufferUsage::Storage, "params"});
    Buffer data = ctx.device.createBuffer({16, BufferUsage::Storage | BufferUsage::Uniform, "data"});
    Buffer uniformOnly = ctx.device.createBuffer({16, BufferUsage::Uniform, "uniform only"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    const Limits& limits = ctx.device.capabilities().limits;

    CommandList cmd = ctx.device.createCommandList("misuse");
    REQUIRE_FACET_ERROR(cmd.dispatch(1), ErrorCode::InvalidUsage, "without a bound compute pipeline");
    cmd.bindComputePipeline(pipeline);
    REQUIRE_FACET_ERROR(cmd.dispatch(1), ErrorCode::InvalidUsage,
                        "uniform block 'Params' (set 0, binding 0) is not bound");
    // A storage binding given a uniform buffer, and the other way round.
    REQUIRE_FACET_ERROR(cmd.bindStorageBuffer("data", uniformOnly), ErrorCode::InvalidUsage,
                        "'uniform only' bound as a storage buffer lacks BufferUsage::Storage");
    REQUIRE_FACET_ERROR(cmd.bindUniformBuffer("data", data), ErrorCode::InvalidArgument,
                        "has no uniform block named 'data' ('data' is a storage block)");
    REQUIRE_FACET_ERROR(cmd.bindStorageBuffer("params", params), ErrorCode::InvalidArgument,
                        "('params' is a uniform block)");
    cmd.bindStorageBuffer(0, 0, params);
    cmd.bindUniformBuffer(0, 1, data);
    REQUIRE_FACET_ERROR(cmd.dispatch(1), ErrorCode::InvalidUsage,
                        "needs a uniform buffer but a storage buffer is bound there");
    cmd.bindUniformBuffer("params", params);
    REQUIRE_FACET_ERROR(
        cmd.dispatch(1), ErrorCode::InvalidUsage,
        "storage block 'Data' (set 0, binding 1) needs a storage buffer but a uniform buffer");
    cmd.bindStorageBuffer("data", data);
    REQUIRE_FACET_ERROR(cmd.dispatch(0), ErrorCode::InvalidArgument,
                        "'two bindings': zero workgroups along x");
    REQUIRE_FACET_ERROR(cmd.dispatch(1, 1, 0), ErrorCode::InvalidArgument, "zero workgroups along z");
    if (limits.maxComputeWorkGroupCount[1] < UINT32_MAX)
        REQUIRE_FACET_ERROR(cmd.dispatch(1, limits.maxComputeWorkGroupCount[1] + 1), ErrorCode::Unsupported,
                            "workgroups along y; the device allows");
    cmd.dispatch(1);
    cmd.beginRenderPass(colorPass(target));
    REQUIRE_FACET_ERROR(cmd.bindComputePipeline(pipeline), ErrorCode::InvalidUsage, "inside a render pass");
    REQUIRE_FACET_ERROR(cmd.dispatch(1), ErrorCode::InvalidUsage, "dispatch inside a render pass");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("compute pipeline descriptions are checked against the shader and the device",
                 "[compute][validation]") {
    const Shader compute = compile(ctx, kTwoBindings, "two_bindings.glsl");
    const Shader graphics = ctx.shader("solid.glsl");
    REQUIRE_FACET_ERROR(ctx.device.createComputePipeline({nullptr, "empty"}), ErrorCode::InvalidArgument,
                        "compute pipeline 'empty' has no shader");
    REQUIRE_FACET_ERROR(ctx.device.createComputePipeline({&graphics, "graphics"}), ErrorCode::InvalidArgument,
                        "has no '#shader comp' section");
    REQUIRE_FACET_ERROR(ctx.device.createGraphicsPipeline(pipelineDesc(compute, {Format::RGBA8_UNORM}, {})),
                        ErrorCode::InvalidArgument, "is a compute shader; use createComputePipeline");
    const uint32_t limit = ctx.device.capabilities().limits.maxComputeSharedMemoryBytes;
    const std::string big = "#shader comp\nlayout(local_size_x = 1) in;\nshared uint big[" +
                            std::to_string(limit / 4 + 1) +
                            "];\nlayout(std430, binding = 0) buffer Out { uint v; } o;\n"
                            "void main() { big[gl_LocalInvocationIndex] = 1u; o.v = big[0]; }\n";
    const CompiledShader greedy =
        ctx.device.shaderCompiler().compileSource(big, "greedy.glsl", {}, ctx.device.shaderTarget());
    REQUIRE(greedy.reflection.sharedMemoryBytes == (limit / 4 + 1) * 4);
    REQUIRE_FACET_ERROR(ctx.device.createShader(greedy), ErrorCode::Unsupported,
                        "shader 'greedy.glsl': " + std::to_string((limit / 4 + 1) * 4) +
                            " bytes of shared memory; the device allows " + std::to_string(limit));
}

CONFORMANCE_CASE("storage texture misuse is reported clearly", "[compute][storage-image][validation]") {
    REQUIRE_FACET_ERROR(ctx.device.createTexture({.format = Format::RGBA8_SRGB,
                                                  .width = 4,
                                                  .height = 4,
                                                  .usage = TextureUsage::Storage,
                                                  .name = "srgb storage"}),
                        ErrorCode::Unsupported,
                        "'srgb storage': RGBA8_SRGB textures cannot be storage textures");
    REQUIRE_FACET_ERROR(ctx.device.createTexture({.format = Format::RGBA8_UNORM,
                                                  .width = 4,
                                                  .height = 4,
                                                  .samples = 4,
                                                  .usage = TextureUsage::Storage | TextureUsage::RenderTarget,
                                                  .name = "msaa storage"}),
                        ErrorCode::InvalidArgument, "multisampled textures cannot be storage textures");
    const Shader shader = ctx.shader("compute_image.glsl");
    const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, "gradient"});
    Texture sampledOnly = ctx.device.createTexture(
        {.format = Format::RGBA16_FLOAT, .width = 4, .height = 4, .name = "sampled only"});
    Texture wrongFormat = ctx.device.createTexture({.format = Format::RGBA32_FLOAT,
                                                    .width = 4,
                                                    .height = 4,
                                                    .usage = TextureUsage::Storage,
                                                    .name = "rgba32f"});
    Texture image = ctx.device.createTexture({.format = Format::RGBA16_FLOAT,
                                              .width = 4,
                                              .height = 4,
                                              .usage = TextureUsage::Storage,
                                              .name = "image"});
    CommandList cmd = ctx.device.createCommandList("misuse");
    cmd.bindComputePipeline(pipeline);
    REQUIRE_FACET_ERROR(cmd.bindStorageTexture("target", sampledOnly), ErrorCode::InvalidUsage,
                        "'sampled only' is bound as a storage texture but lacks TextureUsage::Storage");
    REQUIRE_FACET_ERROR(
        cmd.bindStorageTexture("target", wrongFormat), ErrorCode::InvalidArgument,
        "'rgba32f' is RGBA32_FLOAT but pipeline 'gradient' declares 'target' as RGBA16_FLOAT");
    REQUIRE_FACET_ERROR(cmd.bindStorageTexture("target", image, 1), ErrorCode::InvalidArgument,
                        "texture 'image' has no mip 1");
    REQUIRE_FACET_ERROR(cmd.bindTexture("target", image, ctx.device.createSampler({})),
                        ErrorCode::InvalidArgument,
                        "has no texture named 'target' ('target' is a storage image)");
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("indirect command misuse is reported clearly", "[indirect][validation]") {
    const Shader shader = ctx.shader("storage_vertex.glsl");
    const GraphicsPipeline draw =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions2D()));
    Buffer vertices = ctx.vertexBuffer(kFullscreenQuad);
    const DrawIndexedIndirectCommand record{6, 1, 0, 0, 0};
    Buffer arguments =
        ctx.device.createBuffer({64, BufferUsage::Indirect | BufferUsage::TransferDst, "arguments"});
    arguments.upload(&record, sizeof record);
    Buffer notIndirect = ctx.device.createBuffer({64, BufferUsage::Storage, "not indirect"});
    const uint16_t indices[8] = {0, 0, 0, 1, 2, 3, 4, 5};
    Buffer indexBuffer = ctx.device.createBuffer({sizeof indices, BufferUsage::Index, "indices"}, indices);
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("misuse");
    cmd.beginRenderPass(colorPass(target));
    cmd.bindPipeline(draw);
    cmd.bindVertexBuffer(0, vertices);
    REQUIRE_FACET_ERROR(cmd.drawIndirect(notIndirect), ErrorCode::InvalidUsage,
                        "drawIndirect: buffer 'not indirect' lacks BufferUsage::Indirect");
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments, 2), ErrorCode::InvalidArgument,
                        "offset 2 into 'arguments' is not a multiple of 4");
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments, 52), ErrorCode::InvalidArgument,
                        "drawIndirect reads 16 bytes at offset 52 of buffer 'arguments', which has 64");
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments, 0, 0), ErrorCode::InvalidArgument, "of zero draws");
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments, 0, 2, 8), ErrorCode::InvalidArgument,
                        "stride 8 must be a multiple of 4 and at least 16");
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments, 0, 5), ErrorCode::InvalidArgument,
                        "reads 80 bytes at offset 0");
    REQUIRE_FACET_ERROR(cmd.drawIndexedIndirect(arguments), ErrorCode::InvalidUsage,
                        "drawIndexedIndirect without a bound index buffer");
    cmd.bindIndexBuffer(indexBuffer, IndexType::UInt16, 4);
    REQUIRE_FACET_ERROR(cmd.drawIndexedIndirect(arguments), ErrorCode::InvalidUsage,
                        "the index buffer is bound at offset 4; indexed indirect draws need it at 0");
    cmd.bindIndexBuffer(indexBuffer, IndexType::UInt16);
    cmd.drawIndexedIndirect(arguments);
    cmd.endRenderPass();
    REQUIRE_FACET_ERROR(cmd.drawIndirect(arguments), ErrorCode::InvalidUsage, "outside a render pass");
    ctx.device.submit(cmd);
}
