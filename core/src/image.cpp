#include "facet/image.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stb/stb_image_write.h>

namespace facet {
namespace {

// A float of a 5-bit exponent (bias 15) over `mantissaBits`: half floats' magnitude (10), and the unsigned
// 11- and 10-bit floats of R11G11B10_FLOAT (6 and 5).
float unsignedSmallFloat(uint32_t bits, int mantissaBits) {
    const uint32_t exponent = bits >> mantissaBits & 0x1f, mantissa = bits & ((1u << mantissaBits) - 1);
    if (exponent == 0) return std::ldexp(float(mantissa), -14 - mantissaBits);
    if (exponent == 31) return mantissa ? NAN : INFINITY;
    return std::ldexp(float(mantissa | 1u << mantissaBits), int(exponent) - 15 - mantissaBits);
}

float halfToFloat(uint16_t h) {
    const float magnitude = unsignedSmallFloat(h & 0x7fffu, 10);
    return h >> 15 ? -magnitude : magnitude;
}

template <class T>
T load(const std::byte* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

} // namespace

ImageRGBA32F toRGBA32F(const TextureData& data) {
    ImageRGBA32F image;
    image.width = data.width;
    image.height = data.height;
    const size_t count = size_t(data.width) * data.height;
    const uint32_t bpp = formatInfo(data.format).bytesPerTexel;
    if (data.bytes.size() != count * bpp)
        fail(ErrorCode::InvalidArgument, "toRGBA32F: texture data size does not match its format and extent");
    image.pixels.resize(count);
    for (size_t i = 0; i < count; ++i) {
        const std::byte* p = data.bytes.data() + i * bpp;
        auto unorm = [&](size_t c) { return float(std::to_integer<uint8_t>(p[c])) / 255.0f; };
        std::array<float, 4>& out = image.pixels[i];
        out = {0, 0, 0, 1};
        switch (data.format) {
        case Format::R8_UNORM:
            out[0] = unorm(0);
            break;
        case Format::RG8_UNORM:
            out[0] = unorm(0), out[1] = unorm(1);
            break;
        case Format::RGBA8_UNORM:
        case Format::RGBA8_SRGB:
            out = {unorm(0), unorm(1), unorm(2), unorm(3)};
            break;
        case Format::BGRA8_UNORM:
            out = {unorm(2), unorm(1), unorm(0), unorm(3)};
            break;
        case Format::R32_FLOAT:
        case Format::D32_FLOAT:
            out[0] = load<float>(p);
            break;
        case Format::RGBA16_FLOAT:
            for (size_t c = 0; c < 4; ++c) out[c] = halfToFloat(load<uint16_t>(p + 2 * c));
            break;
        case Format::RGBA32_FLOAT:
            for (size_t c = 0; c < 4; ++c) out[c] = load<float>(p + 4 * c);
            break;
        case Format::D24_UNORM_S8_UINT:
            out[0] = float(load<uint32_t>(p) & 0xffffff) / float(0xffffff);
            break;
        case Format::R32_UINT:
            out[0] = float(load<uint32_t>(p));
            break;
        case Format::RG32_UINT:
            out[0] = float(load<uint32_t>(p)), out[1] = float(load<uint32_t>(p + 4));
            break;
        case Format::R16_FLOAT:
            out[0] = halfToFloat(load<uint16_t>(p));
            break;
        case Format::RG16_FLOAT:
            out[0] = halfToFloat(load<uint16_t>(p)), out[1] = halfToFloat(load<uint16_t>(p + 2));
            break;
        case Format::RGBA16_UNORM:
            for (size_t c = 0; c < 4; ++c) out[c] = float(load<uint16_t>(p + 2 * c)) / 65535.0f;
            break;
        case Format::RGB10A2_UNORM: {
            const auto v = load<uint32_t>(p);
            for (uint32_t c = 0; c < 3; ++c) out[c] = float(v >> (10 * c) & 0x3ff) / 1023.0f;
            out[3] = float(v >> 30) / 3.0f;
            break;
        }
        case Format::R11G11B10_FLOAT: {
            const auto v = load<uint32_t>(p);
            out[0] = unsignedSmallFloat(v & 0x7ff, 6);
            out[1] = unsignedSmallFloat(v >> 11 & 0x7ff, 6);
            out[2] = unsignedSmallFloat(v >> 22 & 0x3ff, 5);
            break;
        }
        case Format::Undefined:
            break;
        }
    }
    return image;
}

void writePng(const std::filesystem::path& path, const ImageRGBA32F& image) {
    std::vector<uint8_t> bytes(size_t(image.width) * image.height * 4);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (size_t c = 0; c < 4; ++c) {
            const float v = image.pixels[i][c];
            bytes[i * 4 + c] =
                static_cast<uint8_t>(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f));
        }
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    if (!stbi_write_png(path.string().c_str(), int(image.width), int(image.height), 4, bytes.data(),
                        int(image.width * 4)))
        fail(ErrorCode::Io, path.string() + ": cannot write PNG");
}

void writePng(const std::filesystem::path& path, const TextureData& data) {
    writePng(path, toRGBA32F(data));
}

} // namespace facet
