#include "facet/image.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stb/stb_image_write.h>

namespace facet {
namespace {

float halfToFloat(uint16_t h) {
    const uint32_t sign = (h >> 15) & 1, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
    float magnitude;
    if (exponent == 0)
        magnitude = std::ldexp(float(mantissa), -24);
    else if (exponent == 31)
        magnitude = mantissa ? NAN : INFINITY;
    else
        magnitude = std::ldexp(float(mantissa | 0x400), int(exponent) - 25);
    return sign ? -magnitude : magnitude;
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
