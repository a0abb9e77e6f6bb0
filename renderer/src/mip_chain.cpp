#include "mip_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace facet::renderer::detail {
namespace {

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l) {
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

// Decoding is exact by table; encoding goes through 65,536 linear steps, finer than the sRGB curve's steepest
// 8-bit step (near black, one 8-bit step spans 12 of them), then rounds as the GPU's encoder does.
struct SrgbTables {
    std::array<float, 256> decode{};
    std::vector<uint8_t> encode = std::vector<uint8_t>(65536);
    SrgbTables() {
        for (int i = 0; i < 256; ++i) decode[size_t(i)] = srgbToLinear(float(i) / 255.0f);
        for (size_t i = 0; i < encode.size(); ++i)
            encode[i] = uint8_t(std::lround(linearToSrgb(float(i) / 65535.0f) * 255.0f));
    }
};

const SrgbTables& tables() {
    static const SrgbTables t;
    return t;
}

} // namespace

std::vector<uint8_t> halveRgba8(const std::vector<uint8_t>& level, uint32_t width, uint32_t height,
                                bool srgb) {
    const uint32_t w = std::max(width / 2, 1u), h = std::max(height / 2, 1u);
    std::vector<uint8_t> out(size_t(w) * h * 4);
    const SrgbTables& t = tables();
    for (uint32_t y = 0; y < h; ++y) {
        const uint32_t y0 = std::min(2 * y, height - 1), y1 = std::min(2 * y + 1, height - 1);
        for (uint32_t x = 0; x < w; ++x) {
            const uint32_t x0 = std::min(2 * x, width - 1), x1 = std::min(2 * x + 1, width - 1);
            const uint8_t* texels[4] = {
                &level[(size_t(y0) * width + x0) * 4], &level[(size_t(y0) * width + x1) * 4],
                &level[(size_t(y1) * width + x0) * 4], &level[(size_t(y1) * width + x1) * 4]};
            uint8_t* target = &out[(size_t(y) * w + x) * 4];
            for (int c = 0; c < 4; ++c) {
                if (srgb && c < 3) {
                    float sum = 0;
                    for (const uint8_t* p : texels) sum += t.decode[p[c]];
                    target[c] = t.encode[size_t(std::lround(sum * 0.25f * 65535.0f))];
                } else {
                    uint32_t sum = 0;
                    for (const uint8_t* p : texels) sum += p[c];
                    target[c] = uint8_t((sum + 2) / 4);
                }
            }
        }
    }
    return out;
}

} // namespace facet::renderer::detail
