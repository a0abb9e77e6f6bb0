// Copies between buffers and textures recorded in command lists.
#include "conformance_helpers.hpp"

#include <cstring>
#include <numeric>

using namespace facet;
using namespace facet::test;

namespace {

std::vector<std::byte> pattern(size_t n, uint8_t seed) {
    std::vector<std::byte> bytes(n);
    for (size_t i = 0; i < n; ++i) bytes[i] = std::byte(uint8_t(i * 31 + seed));
    return bytes;
}

constexpr BufferUsage kTransfer = BufferUsage::TransferSrc | BufferUsage::TransferDst;

} // namespace

CONFORMANCE_CASE("copyBuffer copies a range", "[transfer]") {
    const std::vector<std::byte> a = pattern(256, 1), b = pattern(256, 2);
    Buffer src = ctx.device.createBuffer({256, kTransfer, "src"}, a.data());
    Buffer dst = ctx.device.createBuffer({256, kTransfer, "dst"}, b.data());
    ctx.run([&](CommandList& cmd) { cmd.copyBuffer(src, 16, dst, 100, 64); });
    std::vector<std::byte> expected = b;
    std::memcpy(&expected[100], &a[16], 64);
    REQUIRE(dst.read() == expected);
    REQUIRE(dst.read(100, 64) == std::vector<std::byte>(a.begin() + 16, a.begin() + 80));
}

CONFORMANCE_CASE("buffer to texture and texture to buffer copies", "[transfer]") {
    const std::vector<std::byte> texels = pattern(8 * 4 * 4, 3);
    Buffer staging = ctx.device.createBuffer({1024, kTransfer, "staging"});
    staging.upload(texels.data(), texels.size(), 64);
    Texture texture =
        ctx.device.createTexture({.width = 8, .height = 8, .mipLevels = 2, .name = "copy target"});
    Buffer back = ctx.device.createBuffer({1024, kTransfer, "read back"});
    ctx.run([&](CommandList& cmd) {
        cmd.copyBufferToTexture(staging, 64, texture, 1, 0); // mip 1 is 4x4: 64 bytes
        cmd.copyTextureToBuffer(texture, 1, 0, back, 8);
    });
    const TextureData level = texture.read(1);
    REQUIRE(level.bytes == std::vector<std::byte>(texels.begin(), texels.begin() + 64));
    REQUIRE(back.read(8, 64) == level.bytes);
}

CONFORMANCE_CASE("copyTexture copies between levels and layers", "[transfer]") {
    Texture a = ctx.device.createTexture({.type = TextureType::Texture2DArray,
                                          .width = 8,
                                          .height = 8,
                                          .layers = 2,
                                          .mipLevels = 2,
                                          .name = "a"});
    Texture b = ctx.device.createTexture({.width = 4, .height = 4, .name = "b"});
    const std::vector<std::byte> texels = pattern(4 * 4 * 4, 9);
    b.upload(texels.data(), texels.size());
    ctx.run([&](CommandList& cmd) { cmd.copyTexture(b, 0, 0, a, 1, 1); });
    REQUIRE(a.read(1, 1).bytes == texels);
}

CONFORMANCE_CASE("transfer misuse is reported clearly", "[transfer][validation]") {
    Buffer small = ctx.device.createBuffer({32, kTransfer, "small"});
    Buffer big = ctx.device.createBuffer({128, kTransfer, "big"});
    Texture texture = ctx.device.createTexture({.width = 4, .height = 4, .name = "tex"});
    Texture other =
        ctx.device.createTexture({.format = Format::R8_UNORM, .width = 4, .height = 4, .name = "r8"});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("misuse");
    REQUIRE_FACET_ERROR(cmd.copyBuffer(big, 0, small, 0, 64), ErrorCode::InvalidArgument, "overruns");
    REQUIRE_FACET_ERROR(cmd.copyBufferToTexture(small, 0, texture), ErrorCode::InvalidArgument,
                        "needs 64 bytes");
    REQUIRE_FACET_ERROR(cmd.copyTexture(texture, 0, 0, other, 0, 0), ErrorCode::InvalidArgument, "formats");
    REQUIRE_FACET_ERROR(small.upload(big.read().data(), 64), ErrorCode::InvalidArgument,
                        "overruns buffer 'small'");
    cmd.beginRenderPass(colorPass(target));
    REQUIRE_FACET_ERROR(cmd.copyBuffer(big, 0, small, 0, 16), ErrorCode::InvalidUsage,
                        "inside a render pass");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("frames in flight take turns, and each reads the upload made before it was submitted",
                 "[transfer][frames-in-flight]") {
    constexpr uint32_t kFrames = 10;
    FramesInFlight frames(ctx.device, 3, "in flight");
    Buffer shared = ctx.device.createBuffer({4, kTransfer, "per-frame value"});
    Buffer results = ctx.device.createBuffer({kFrames * 4, kTransfer, "results"});
    std::vector<uint32_t> turns;
    for (uint32_t f = 0; f < kFrames; ++f) {
        CommandList& commands = frames.next();
        turns.push_back(frames.index());
        // Overwritten while earlier frames may still be on the GPU: each must copy its own value.
        shared.upload(&f, 4);
        commands.copyBuffer(shared, 0, results, f * 4, 4);
        ctx.device.submit(commands);
    }
    ctx.device.waitIdle();
    CHECK(turns == std::vector<uint32_t>{0, 1, 2, 0, 1, 2, 0, 1, 2, 0});
    const std::vector<std::byte> bytes = results.read();
    std::vector<uint32_t> got(kFrames);
    std::memcpy(got.data(), bytes.data(), kFrames * 4);
    std::vector<uint32_t> expected(kFrames);
    std::iota(expected.begin(), expected.end(), 0u);
    CHECK(got == expected);
    // A list returned and never submitted is a mistake that would otherwise deadlock its next turn.
    frames.next();
    frames.next();
    frames.next();
    REQUIRE_THROWS_WITH(frames.next(), Catch::Contains("was never submitted"));
    REQUIRE_THROWS_WITH(FramesInFlight(ctx.device, 0), Catch::Contains("frames in flight must be 1 to 4"));
}
