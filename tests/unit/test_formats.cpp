// Format facts, mip arithmetic and read-back conversion.
#include "facet/facet.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

using namespace facet;

TEST_CASE("format facts", "[formats]") {
    CHECK(formatInfo(Format::RGBA16_FLOAT).bytesPerTexel == 8);
    CHECK(formatInfo(Format::RGBA32_FLOAT).bytesPerTexel == 16);
    CHECK(formatInfo(Format::RG8_UNORM).channels == 2);
    CHECK(isDepthFormat(Format::D24_UNORM_S8_UINT));
    CHECK(formatInfo(Format::D24_UNORM_S8_UINT).hasStencil);
    CHECK(formatInfo(Format::RGBA8_SRGB).isSrgb);
    CHECK_FALSE(isColorFormat(Format::Undefined));
    CHECK(toString(Format::BGRA8_UNORM) == "BGRA8_UNORM");
    for (Format f : kAllFormats) CHECK(formatInfo(f).bytesPerTexel > 0);
}

TEST_CASE("mip chains", "[formats]") {
    CHECK(fullMipCount(1, 1) == 1);
    CHECK(fullMipCount(16, 16) == 5);
    CHECK(fullMipCount(17, 3) == 5);
    CHECK(fullMipCount(640, 480) == 10);
    CHECK(mipExtent(640, 9) == 1);
    CHECK(mipExtent(640, 3) == 80);
}

TEST_CASE("read-back data converts to float RGBA", "[formats][image]") {
    TextureData bgra{
        Format::BGRA8_UNORM, 1, 1, {std::byte{0}, std::byte{51}, std::byte{255}, std::byte{255}}};
    CHECK(toRGBA32F(bgra).at(0, 0) == std::array<float, 4>{1.0f, 0.2f, 0.0f, 1.0f});
    TextureData half{Format::RGBA16_FLOAT, 1, 1, std::vector<std::byte>(8)};
    const uint16_t halves[4] = {0x3C00, 0xC000, 0x3400, 0x0001}; // 1, -2, 0.25, smallest subnormal
    std::memcpy(half.bytes.data(), halves, 8);
    const auto p = toRGBA32F(half).at(0, 0);
    CHECK(p[0] == 1.0f);
    CHECK(p[1] == -2.0f);
    CHECK(p[2] == 0.25f);
    CHECK(p[3] == Approx(5.9604645e-8f));
    TextureData r8{Format::R8_UNORM, 2, 1, {std::byte{0}, std::byte{255}}};
    CHECK(toRGBA32F(r8).at(1, 0) == std::array<float, 4>{1.0f, 0.0f, 0.0f, 1.0f});
    // Packed formats, red in the low bits: 10-bit 1023, 0, 512 and alpha 1 of 3; unsigned small floats 1.0
    // (exponent 15), 0.5 and 2^-14 * 1/32 (a denormal 10-bit float).
    auto packed = [](uint32_t v) {
        std::vector<std::byte> b(4);
        std::memcpy(b.data(), &v, 4);
        return b;
    };
    const TextureData rgb10a2{Format::RGB10A2_UNORM, 1, 1, packed(1023u | 512u << 20 | 1u << 30)};
    CHECK(toRGBA32F(rgb10a2).at(0, 0) == std::array<float, 4>{1.0f, 0.0f, 512.0f / 1023.0f, 1.0f / 3.0f});
    const TextureData r11g11b10{Format::R11G11B10_FLOAT, 1, 1,
                                packed(15u << 6 | (14u << 6) << 11 | 1u << 22)};
    CHECK(toRGBA32F(r11g11b10).at(0, 0) == std::array<float, 4>{1.0f, 0.5f, std::ldexp(1.0f, -19), 1.0f});
    TextureData wrongSize{Format::RGBA8_UNORM, 2, 2, std::vector<std::byte>(3)};
    CHECK_THROWS_AS(toRGBA32F(wrongSize), Error);
}

TEST_CASE("vertex formats and sample-count masks", "[formats]") {
    CHECK(vertexFormatInfo(VertexFormat::Half4).bytes == 8);
    CHECK(vertexFormatInfo(VertexFormat::UInt2).shaderKind == VertexFormatInfo::Kind::UInt);
    Capabilities caps;
    caps.formats[static_cast<size_t>(Format::RGBA8_UNORM)].sampleCountMask = 1 | 4;
    CHECK(caps.sampleCounts(Format::RGBA8_UNORM) == std::vector<uint32_t>{1, 4});
    CHECK_FALSE(caps.supportsSampleCount(Format::RGBA8_UNORM, 2));
    CHECK_FALSE(caps.supportsSampleCount(Format::RGBA8_UNORM, 3));
}
