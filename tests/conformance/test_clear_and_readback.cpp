// Clears, multiple render targets, and reading every format back.
#include "conformance_helpers.hpp"

#include <cmath>
#include <cstring>

using namespace facet;
using namespace facet::test;

namespace {

constexpr Format kColorFormats[] = {Format::R8_UNORM,     Format::RG8_UNORM,   Format::RGBA8_UNORM,
                                    Format::RGBA8_SRGB,   Format::BGRA8_UNORM, Format::R32_FLOAT,
                                    Format::RGBA16_FLOAT, Format::RGBA32_FLOAT};

float srgbEncode(float linear) {
    return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

} // namespace

CONFORMANCE_CASE("clear colour is exact", "[clear]") {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 16, 8);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target, rgba(0.2f, 0.4f, 0.6f, 0.8f)));
        cmd.endRenderPass();
    });
    // Unorm conversion rounds to nearest: 0.2 * 255 = 51, 102, 153, 204.
    const TextureData data = target.read();
    REQUIRE(data.bytes.size() == 16 * 8 * 4);
    for (size_t i = 0; i < data.bytes.size(); i += 4) {
        REQUIRE(std::to_integer<int>(data.bytes[i + 0]) == 51);
        REQUIRE(std::to_integer<int>(data.bytes[i + 1]) == 102);
        REQUIRE(std::to_integer<int>(data.bytes[i + 2]) == 153);
        REQUIRE(std::to_integer<int>(data.bytes[i + 3]) == 204);
    }
}

CONFORMANCE_CASE("clear and draw into two colour attachments", "[clear][mrt]") {
    Texture first = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, 1, "first");
    Texture second = ctx.renderTarget(Format::RGBA16_FLOAT, 8, 8, 1, "second");
    Shader shader = ctx.shader("mrt.glsl");
    GraphicsPipeline pipeline = ctx.device.createGraphicsPipeline(
        pipelineDesc(shader, {Format::RGBA8_UNORM, Format::RGBA16_FLOAT}, positions2D()));
    const std::vector<Vec2> left = pixelRect(0, 0, 4, 8, 8, 8);
    Buffer vertices = ctx.vertexBuffer(left.data(), left.size() * sizeof(Vec2));
    ctx.run([&](CommandList& cmd) {
        RenderPassDesc pass;
        pass.colors.push_back({.texture = &first, .clearColor = {0, 1, 0, 1}});
        pass.colors.push_back({.texture = &second, .clearColor = {0.25f, 0.25f, 0.25f, 1}});
        cmd.beginRenderPass(pass);
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vertices);
        cmd.draw(6);
        cmd.endRenderPass();
    });
    requireImage(
        first.read(), [](uint32_t x, uint32_t) { return x < 4 ? rgba(1, 0, 0) : rgba(0, 1, 0); }, 0.0f);
    requireImage(
        second.read(), [](uint32_t x, uint32_t) { return x < 4 ? rgba(0, 0, 1) : rgba(0.25f, 0.25f, 0.25f); },
        0.0f);
}

CONFORMANCE_CASE("every colour format clears and reads back", "[readback]") {
    const Pixel clear = rgba(0.2f, 0.4f, 0.6f, 0.8f);
    for (Format format : kColorFormats) {
        INFO("format " << toString(format));
        Texture target = ctx.renderTarget(format, 4, 4, 1, std::string(toString(format)));
        ctx.run([&](CommandList& cmd) {
            cmd.beginRenderPass(colorPass(target, clear));
            cmd.endRenderPass();
        });
        const TextureData data = target.read();
        REQUIRE(data.format == format);
        REQUIRE(data.bytes.size() == 16 * formatInfo(format).bytesPerTexel);
        Pixel expected = clear;
        float tolerance = 0.0f;
        if (format == Format::RGBA8_SRGB) {
            // An sRGB attachment stores the encoded value of the linear clear colour; alpha stays linear.
            for (int c = 0; c < 3; ++c) expected[c] = std::round(srgbEncode(clear[c]) * 255.0f) / 255.0f;
            tolerance = 1.0f / 255.0f;
        } else if (!formatInfo(format).isFloat) {
            for (float& v : expected) v = std::round(v * 255.0f) / 255.0f;
        } else if (format == Format::RGBA16_FLOAT) {
            tolerance = 1e-3f; // half precision: 11 significant bits
        }
        requireImage(data, everywhere(expected), tolerance);
    }
}

CONFORMANCE_CASE("upload and read back round-trip every format", "[readback][upload]") {
    constexpr Format formats[] = {
        Format::R8_UNORM,     Format::RG8_UNORM,     Format::RGBA8_UNORM,     Format::RGBA8_SRGB,
        Format::BGRA8_UNORM,  Format::R32_FLOAT,     Format::RGBA16_FLOAT,    Format::RGBA32_FLOAT,
        Format::D32_FLOAT,    Format::R32_UINT,      Format::R16_FLOAT,       Format::RG16_FLOAT,
        Format::RGBA16_UNORM, Format::RGB10A2_UNORM, Format::R11G11B10_FLOAT, Format::RG32_UINT};
    for (Format format : formats) {
        INFO("format " << toString(format));
        const uint32_t bpp = formatInfo(format).bytesPerTexel;
        std::vector<std::byte> bytes(5 * 3 * bpp);
        if (formatInfo(format).isFloat && bpp / formatInfo(format).channels == 4) {
            for (size_t i = 0; i < bytes.size() / 4; ++i) {
                const float v = float(i) / float(bytes.size() / 4); // in [0,1): valid depth too
                std::memcpy(&bytes[i * 4], &v, 4);
            }
        } else if (formatInfo(format).isFloat && bpp / formatInfo(format).channels == 2) {
            for (size_t i = 0; i < bytes.size() / 2; ++i) {
                const uint16_t half = uint16_t(0x3000 + i * 17); // finite halves between 0.125 and 1
                std::memcpy(&bytes[i * 2], &half, 2);
            }
        } else {
            for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = std::byte(uint8_t(i * 37 + 11));
        }
        TextureDesc desc{.format = format, .width = 5, .height = 3, .name = "round trip"};
        Texture texture = ctx.device.createTexture(desc);
        texture.upload(bytes.data(), bytes.size());
        const TextureData back = texture.read();
        REQUIRE(back.width == 5);
        REQUIRE(back.height == 3);
        REQUIRE(back.bytes == bytes);
    }
}

CONFORMANCE_CASE("depth clears read back exactly", "[readback][depth]") {
    for (Format format : {Format::D32_FLOAT, Format::D24_UNORM_S8_UINT}) {
        INFO("format " << toString(format));
        Texture depth = ctx.renderTarget(format, 4, 4, 1, "depth");
        ctx.run([&](CommandList& cmd) {
            RenderPassDesc pass;
            pass.depth = {.texture = &depth, .clearDepth = 0.25f, .clearStencil = 7};
            cmd.beginRenderPass(pass);
            cmd.endRenderPass();
        });
        const TextureData data = depth.read();
        for (size_t i = 0; i < data.bytes.size(); i += 4) {
            uint32_t v;
            std::memcpy(&v, &data.bytes[i], 4);
            if (format == Format::D32_FLOAT) {
                float d;
                std::memcpy(&d, &v, 4);
                REQUIRE(d == 0.25f);
            } else {
                // Depth in the low 24 bits (0.25 of 2^24-1, rounded), stencil in the high 8.
                REQUIRE(std::abs(int64_t(v & 0xffffff) - int64_t(std::lround(0.25 * 0xffffff))) <= 1);
                REQUIRE((v >> 24) == 7u);
            }
        }
    }
}
