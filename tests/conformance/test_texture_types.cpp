// Cube maps, cube arrays and 3D textures (upload, read-back, copies, mips, rendering into a face or slice,
// sampling), comparison and border samplers, and clearTexture.
#include "conformance_helpers.hpp"

#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

constexpr TextureUsage kAll = TextureUsage::Sampled | TextureUsage::TransferSrc | TextureUsage::TransferDst;

std::vector<std::byte> solid(uint32_t texels, std::array<uint8_t, 4> rgba) {
    std::vector<std::byte> bytes(texels * 4);
    for (uint32_t i = 0; i < texels * 4; ++i) bytes[i] = std::byte(rgba[i % 4]);
    return bytes;
}

// A colour per (face or slice, mip) that no two share.
std::array<uint8_t, 4> tag(uint32_t layer, uint32_t mip) {
    return {uint8_t(40 * layer + 10), uint8_t(100 + 50 * mip), uint8_t(7 * layer + 3 * mip), 255};
}

// Renders a 1-row target whose pixel x samples `texture` at probes[x] through probe.glsl with `features`.
TextureData probe(Context& ctx, const Texture& texture, const Sampler& sampler,
                  const std::vector<ShaderDefine>& features,
                  const std::vector<std::array<float, 4>>& probes) {
    const Shader shader = ctx.shader("probe.glsl", features);
    const GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA32_FLOAT}, positions2D()));
    Buffer quad = ctx.vertexBuffer(kFullscreenQuad);
    Texture target = ctx.renderTarget(Format::RGBA32_FLOAT, uint32_t(probes.size()), 1);
    std::array<std::array<float, 4>, 8> at{};
    std::copy(probes.begin(), probes.end(), at.begin());
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, quad);
        cmd.bindTexture("image", texture, sampler);
        cmd.pushConstants(at);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    return target.read();
}

Pixel unorm(std::array<uint8_t, 4> c) {
    return {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f};
}

SamplerDesc nearest() {
    return {.minFilter = Filter::Nearest, .magFilter = Filter::Nearest, .mipFilter = MipFilter::None};
}

// The six axis directions in Facet's face order: +X, -X, +Y, -Y, +Z, -Z.
const std::vector<std::array<float, 4>> kFaceDirections = {{1, 0, 0, 0},  {-1, 0, 0, 0}, {0, 1, 0, 0},
                                                           {0, -1, 0, 0}, {0, 0, 1, 0},  {0, 0, -1, 0}};

} // namespace

CONFORMANCE_CASE("cube faces upload, read back, copy and sample per face and mip", "[texture][cube]") {
    Texture cube = ctx.device.createTexture(
        {.type = TextureType::Cube, .width = 4, .height = 4, .layers = 6, .mipLevels = 2, .name = "cube"});
    for (uint32_t face = 0; face < kCubeFaces; ++face)
        for (uint32_t mip = 0; mip < 2; ++mip) {
            const std::vector<std::byte> texels = solid(mip ? 4 : 16, tag(face, mip));
            cube.upload(texels.data(), texels.size(), mip, face);
        }
    const Texture copy = cube;
    for (uint32_t face = 0; face < kCubeFaces; ++face)
        for (uint32_t mip = 0; mip < 2; ++mip) {
            INFO("face " << face << " mip " << mip);
            REQUIRE(cube.read(mip, face).bytes == solid(mip ? 4 : 16, tag(face, mip)));
            REQUIRE(copy.read(mip, face).bytes == cube.read(mip, face).bytes);
        }
    Texture flat = ctx.device.createTexture({.width = 2, .height = 2, .name = "flat"});
    ctx.run([&](CommandList& cmd) { cmd.copyTexture(cube, 1, 3, flat, 0, 0); });
    REQUIRE(flat.read().bytes == solid(4, tag(3, 1)));
    // generateMips filters every face on its own: mip 1 of each face becomes its mip 0 colour again.
    Texture filtered = cube;
    ctx.run([&](CommandList& cmd) { cmd.generateMips(filtered); });
    for (uint32_t face = 0; face < kCubeFaces; ++face)
        REQUIRE(filtered.read(1, face).bytes == solid(4, tag(face, 0)));

    const TextureData seen =
        probe(ctx, cube, ctx.device.createSampler(nearest()), {{"CUBE"}}, kFaceDirections);
    requireImage(
        seen, [](uint32_t x, uint32_t) { return unorm(tag(x, 0)); }, 1.0f / 255);
}

CONFORMANCE_CASE("rendering into each cube face, then sampling each face", "[texture][cube][render]") {
    Texture cube = ctx.device.createTexture({.type = TextureType::Cube,
                                             .format = Format::RGBA8_UNORM,
                                             .width = 8,
                                             .height = 8,
                                             .layers = 6,
                                             .usage = TextureUsage::RenderTarget | kAll,
                                             .name = "rendered cube"});
    const Shader solidShader = ctx.shader("solid.glsl");
    const GraphicsPipeline fill =
        ctx.device.createGraphicsPipeline(pipelineDesc(solidShader, {Format::RGBA8_UNORM}, positions3D()));
    const Vec3 quad[6] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    Buffer vertices = ctx.vertexBuffer(quad);
    ctx.run([&](CommandList& cmd) {
        for (uint32_t face = 0; face < kCubeFaces; ++face) {
            RenderPassDesc pass;
            pass.colors.push_back({.texture = &cube, .layer = face});
            cmd.beginRenderPass(pass);
            cmd.bindPipeline(fill);
            cmd.bindVertexBuffer(0, vertices);
            cmd.pushConstants(unorm(tag(face, 0)));
            cmd.draw(6);
            cmd.endRenderPass();
        }
    });
    for (uint32_t face = 0; face < kCubeFaces; ++face)
        requireImage(cube.read(0, face), everywhere(unorm(tag(face, 0))), 1.0f / 255);
    const TextureData seen =
        probe(ctx, cube, ctx.device.createSampler(nearest()), {{"CUBE"}}, kFaceDirections);
    requireImage(
        seen, [](uint32_t x, uint32_t) { return unorm(tag(x, 0)); }, 1.0f / 255);
}

CONFORMANCE_CASE("cube maps filter seamlessly across face edges", "[texture][cube][sampling]") {
    Texture cube = ctx.device.createTexture(
        {.type = TextureType::Cube, .width = 2, .height = 2, .layers = 6, .name = "edges"});
    for (uint32_t face = 0; face < kCubeFaces; ++face) {
        const std::array<uint8_t, 4> colour = face == 0   ? std::array<uint8_t, 4>{255, 0, 0, 255}
                                              : face == 4 ? std::array<uint8_t, 4>{0, 0, 255, 255}
                                                          : std::array<uint8_t, 4>{0, 255, 0, 255};
        const std::vector<std::byte> texels = solid(4, colour);
        cube.upload(texels.data(), texels.size(), 0, face);
    }
    const Sampler linear = ctx.device.createSampler({.mipFilter = MipFilter::None, .name = "linear"});
    // On the edge between +X (red) and +Z (blue), and just inside +X.
    const TextureData seen = probe(ctx, cube, linear, {{"CUBE"}}, {{1, 0, 1, 0}, {1, 0, 0.01f, 0}});
    requireImage(
        seen, [](uint32_t x, uint32_t) { return x == 0 ? rgba(0.5f, 0, 0.5f) : rgba(1, 0, 0); }, 0.02f);
}

CONFORMANCE_CASE("cube arrays sample the face of the cube they name", "[texture][cube]") {
    if (!ctx.device.capabilities().cubeArrays) {
        REQUIRE_FACET_ERROR(
            ctx.device.createTexture({.type = TextureType::CubeArray, .width = 2, .height = 2, .layers = 12}),
            ErrorCode::Unsupported, "no cube map arrays");
        return;
    }
    Texture cubes = ctx.device.createTexture(
        {.type = TextureType::CubeArray, .width = 2, .height = 2, .layers = 12, .name = "cubes"});
    for (uint32_t layer = 0; layer < 12; ++layer) {
        const std::vector<std::byte> texels = solid(4, tag(layer, 0));
        cubes.upload(texels.data(), texels.size(), 0, layer);
    }
    REQUIRE(Texture(cubes).read(0, 9).bytes == solid(4, tag(9, 0)));
    // Cube 1, faces -X and +Z: layers 7 and 10.
    const TextureData seen = probe(ctx, cubes, ctx.device.createSampler(nearest()), {{"CUBE_ARRAY"}},
                                   {{-1, 0, 0, 1}, {0, 0, 1, 1}});
    requireImage(
        seen, [](uint32_t x, uint32_t) { return unorm(tag(x == 0 ? 7 : 10, 0)); }, 1.0f / 255);
}

CONFORMANCE_CASE("3D textures round-trip slices, copy, filter mips, render into a slice and sample",
                 "[texture][3d]") {
    Texture volume = ctx.device.createTexture({.type = TextureType::Texture3D,
                                               .width = 4,
                                               .height = 4,
                                               .depth = 4,
                                               .mipLevels = kAllMips,
                                               .usage = TextureUsage::RenderTarget | kAll,
                                               .name = "volume"});
    REQUIRE(volume.desc().mipLevels == 3);
    for (uint32_t slice = 0; slice < 4; ++slice) {
        const std::vector<std::byte> texels = solid(16, tag(slice, 0));
        volume.upload(texels.data(), texels.size(), 0, slice);
    }
    for (uint32_t slice = 0; slice < 4; ++slice)
        REQUIRE(volume.read(0, slice).bytes == solid(16, tag(slice, 0)));
    REQUIRE_FACET_ERROR(volume.read(1, 2), ErrorCode::InvalidArgument, "2 slice(s) at that mip");
    ctx.run([&](CommandList& cmd) { cmd.generateMips(volume); });
    // Mip 1 slice 0 averages slices 0 and 1 of mip 0.
    const TextureData averaged = volume.read(1, 0);
    for (size_t c = 0; c < 3; ++c)
        CHECK(std::abs(int(std::to_integer<uint8_t>(averaged.bytes[c])) -
                       (tag(0, 0)[c] + tag(1, 0)[c]) / 2) <= 1);
    const Texture copy = volume;
    for (uint32_t mip = 0; mip < 3; ++mip)
        for (uint32_t slice = 0; slice < layerCount(volume.desc(), mip); ++slice)
            REQUIRE(copy.read(mip, slice).bytes == volume.read(mip, slice).bytes);

    RenderPassDesc pass;
    pass.colors.push_back({.texture = &volume, .layer = 2, .clearColor = {1, 0, 1, 1}});
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(pass);
        cmd.endRenderPass();
    });
    REQUIRE(volume.read(0, 2).bytes == solid(16, {255, 0, 255, 255}));
    REQUIRE(volume.read(0, 1).bytes == solid(16, tag(1, 0)));
    // Slice centres at w = (slice + 0.5) / 4.
    const TextureData seen =
        probe(ctx, volume, ctx.device.createSampler(nearest()), {{"VOLUME"}},
              {{0.5f, 0.5f, 0.125f, 0}, {0.5f, 0.5f, 0.625f, 0}, {0.5f, 0.5f, 0.875f, 0}});
    requireImage(
        seen, [](uint32_t x, uint32_t) { return x == 1 ? rgba(1, 0, 1) : unorm(tag(x == 0 ? 0 : 3, 0)); },
        1.0f / 255);
}

CONFORMANCE_CASE("comparison samplers test references against known depths", "[texture][shadow]") {
    const float depths[4] = {0.1f, 0.3f, 0.5f, 0.7f};
    Texture depth =
        ctx.device.createTexture({.format = Format::D32_FLOAT, .width = 4, .height = 1, .name = "depths"});
    depth.upload(depths, sizeof depths);
    const Sampler lessOrEqual = ctx.device.createSampler({.minFilter = Filter::Nearest,
                                                          .magFilter = Filter::Nearest,
                                                          .mipFilter = MipFilter::None,
                                                          .wrapU = WrapMode::ClampToEdge,
                                                          .wrapV = WrapMode::ClampToEdge,
                                                          .compare = CompareOp::LessOrEqual,
                                                          .name = "shadow"});
    // Texel x at u = (x + 0.5) / 4; reference 0.4 passes where 0.4 <= depth.
    std::vector<std::array<float, 4>> at;
    for (uint32_t x = 0; x < 4; ++x) at.push_back({(float(x) + 0.5f) / 4, 0.5f, 0.4f, 0});
    const TextureData seen = probe(ctx, depth, lessOrEqual, {{"SHADOW"}}, at);
    requireImage(
        seen, [](uint32_t x, uint32_t) { return x >= 2 ? rgba(1, 1, 1, 1) : rgba(0, 0, 0, 0); }, 1e-4f);

    // The same through a 2D array (layer 1) and a cube (face -Y).
    Texture layers = ctx.device.createTexture({.type = TextureType::Texture2DArray,
                                               .format = Format::D32_FLOAT,
                                               .width = 4,
                                               .height = 1,
                                               .layers = 2});
    layers.upload(depths, sizeof depths, 0, 1);
    for (auto& p : at) p = {p[0], p[1], 1.0f, 0.4f};
    requireImage(
        probe(ctx, layers, lessOrEqual, {{"SHADOW"}, {"ARRAY"}}, at),
        [](uint32_t x, uint32_t) { return x >= 2 ? rgba(1, 1, 1, 1) : rgba(0, 0, 0, 0); }, 1e-4f);
    Texture cube = ctx.device.createTexture(
        {.type = TextureType::Cube, .format = Format::D32_FLOAT, .width = 1, .height = 1, .layers = 6});
    for (uint32_t face = 0; face < kCubeFaces; ++face) cube.upload(&depths[face % 4], 4, 0, face);
    // Face -Y (3) holds 0.7: references 0.6 and 0.8.
    requireImage(
        probe(ctx, cube, lessOrEqual, {{"CUBE"}, {"SHADOW"}}, {{0, -1, 0, 0.6f}, {0, -1, 0, 0.8f}}),
        [](uint32_t x, uint32_t) { return x == 0 ? rgba(1, 1, 1, 1) : rgba(0, 0, 0, 0); }, 1e-4f);
}

CONFORMANCE_CASE("clamp-to-border samplers return the border colour outside the texture",
                 "[texture][sampling]") {
    Texture texture = ctx.device.createTexture({.width = 2, .height = 2, .name = "red"});
    const std::vector<std::byte> red = solid(4, {255, 0, 0, 255});
    texture.upload(red.data(), red.size());
    for (const auto& [border, expected] : {std::pair{BorderColor::OpaqueWhite, rgba(1, 1, 1, 1)},
                                           std::pair{BorderColor::OpaqueBlack, rgba(0, 0, 0, 1)},
                                           std::pair{BorderColor::TransparentBlack, rgba(0, 0, 0, 0)}}) {
        SamplerDesc desc = nearest();
        desc.wrapU = desc.wrapV = WrapMode::ClampToBorder;
        desc.borderColor = border;
        const TextureData seen = probe(ctx, texture, ctx.device.createSampler(desc), {},
                                       {{0.5f, 0.5f, 0, 0}, {1.5f, 0.5f, 0, 0}, {0.5f, -0.5f, 0, 0}});
        const Pixel inside = rgba(1, 0, 0);
        requireImage(
            seen, [&](uint32_t x, uint32_t) { return x == 0 ? inside : expected; }, 1.0f / 255);
    }
}

CONFORMANCE_CASE("clearTexture sets one level of one layer", "[texture][transfer]") {
    Texture layers = ctx.device.createTexture({.type = TextureType::Texture2DArray,
                                               .width = 4,
                                               .height = 4,
                                               .layers = 2,
                                               .mipLevels = 2,
                                               .name = "layers"});
    const std::vector<std::byte> zeros(64, std::byte{0});
    for (uint32_t layer = 0; layer < 2; ++layer) {
        layers.upload(zeros.data(), 64, 0, layer);
        layers.upload(zeros.data(), 16, 1, layer);
    }
    Texture srgb =
        ctx.device.createTexture({.format = Format::RGBA8_SRGB, .width = 2, .height = 2, .name = "srgb"});
    Texture counters =
        ctx.device.createTexture({.format = Format::R32_UINT, .width = 2, .height = 2, .name = "uints"});
    Texture depth =
        ctx.device.createTexture({.format = Format::D32_FLOAT, .width = 2, .height = 2, .name = "depth"});
    ctx.run([&](CommandList& cmd) {
        cmd.clearTexture(layers, {1, 0.6f, 0, 1}, 1, 1);
        cmd.clearTexture(srgb, {0.25f, 0.25f, 0.25f, 1});
        cmd.clearTexture(counters, {77, 0, 0, 0});
        cmd.clearTexture(depth, {0.25f, 0, 0, 0});
    });
    REQUIRE(layers.read(1, 1).bytes == solid(4, {255, 153, 0, 255}));
    REQUIRE(layers.read(1, 0).bytes == std::vector<std::byte>(16, std::byte{0}));
    REQUIRE(layers.read(0, 1).bytes == zeros);
    // 0.25 linear encodes to 136.96: 137, give or take the driver's rounding.
    for (size_t i = 0; i < 16; ++i)
        CHECK(std::abs(int(std::to_integer<uint8_t>(srgb.read().bytes[i])) - (i % 4 == 3 ? 255 : 137)) <= 1);
    uint32_t value = 0;
    std::memcpy(&value, counters.read().bytes.data(), 4);
    REQUIRE(value == 77);
    float d = 0;
    std::memcpy(&d, depth.read().bytes.data(), 4);
    REQUIRE(d == 0.25f);
}

CONFORMANCE_CASE("texture type and sampler misuse is reported clearly", "[texture][validation]") {
    REQUIRE_FACET_ERROR(
        ctx.device.createTexture(
            {.type = TextureType::Cube, .width = 4, .height = 2, .layers = 6, .name = "oblong"}),
        ErrorCode::InvalidArgument, "'oblong' is a Cube of 4x2; cube faces are square");
    REQUIRE_FACET_ERROR(
        ctx.device.createTexture({.type = TextureType::Cube, .width = 4, .height = 4, .name = "one face"}),
        ErrorCode::InvalidArgument, "a Cube with 1 layers; a cube has 6");
    REQUIRE_FACET_ERROR(ctx.device.createTexture({.type = TextureType::Texture3D,
                                                  .width = 4,
                                                  .height = 4,
                                                  .depth = 4,
                                                  .layers = 2,
                                                  .name = "layered volume"}),
                        ErrorCode::InvalidArgument, "3D textures have depth slices, not layers");
    REQUIRE_FACET_ERROR(ctx.device.createTexture({.width = 4, .height = 4, .depth = 2, .name = "deep"}),
                        ErrorCode::InvalidArgument, "only a Texture3D has depth");
    Texture colour = ctx.device.createTexture({.width = 2, .height = 2, .name = "colour"});
    Texture cube = ctx.device.createTexture(
        {.type = TextureType::Cube, .width = 2, .height = 2, .layers = 6, .name = "cube"});
    Texture volume = ctx.device.createTexture(
        {.type = TextureType::Texture3D, .width = 2, .height = 2, .depth = 2, .name = "volume"});
    const Sampler shadow = ctx.device.createSampler({.compare = CompareOp::Less, .name = "shadow"});
    const Sampler plain = ctx.device.createSampler({.name = "plain"});
    REQUIRE_FACET_ERROR(ctx.device.createSampler({.maxAnisotropy = 4, .compare = CompareOp::Less}),
                        ErrorCode::InvalidArgument, "cannot filter anisotropically");
    const Shader shader2D = ctx.shader("probe.glsl");
    const Shader shadowShader = ctx.shader("probe.glsl", {{"SHADOW"}});
    const GraphicsPipeline sample2D =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader2D, {Format::RGBA8_UNORM}, positions2D(), "2D"));
    const GraphicsPipeline sampleShadow = ctx.device.createGraphicsPipeline(
        pipelineDesc(shadowShader, {Format::RGBA8_UNORM}, positions2D(), "shadow"));
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("misuse");
    cmd.beginRenderPass(colorPass(target));
    cmd.bindPipeline(sample2D);
    REQUIRE_FACET_ERROR(cmd.bindTexture("image", cube, plain), ErrorCode::InvalidArgument,
                        "texture 'cube' is a Cube but pipeline '2D' declares 'image' as 2D");
    REQUIRE_FACET_ERROR(cmd.bindTexture("image", colour, shadow), ErrorCode::InvalidArgument,
                        "a comparison sampler needs a shadow sampler in the shader");
    REQUIRE_FACET_ERROR(
        cmd.bindTexture(0, 0, colour, shadow), ErrorCode::InvalidArgument,
        "comparison sampler 'shadow' bound with texture 'colour' of the colour format RGBA8_UNORM");
    cmd.bindPipeline(sampleShadow);
    REQUIRE_FACET_ERROR(cmd.bindTexture("image", colour, plain), ErrorCode::InvalidArgument,
                        "the shader declares a shadow sampler, which needs SamplerDesc::compare");
    cmd.endRenderPass();
    REQUIRE_FACET_ERROR(cmd.clearTexture(volume, {0, 0, 0, 0}, 0, 1), ErrorCode::InvalidArgument,
                        "a 3D level is cleared whole");
    REQUIRE_FACET_ERROR(cmd.clearTexture(volume, {0, 0, 0, 0}, 0, 2), ErrorCode::InvalidArgument,
                        "has no mip 0 layer 2");
    ctx.device.submit(cmd);
}
