// Image expectations for conformance cases. A failed comparison writes actual.png, expected.png and diff.png
// into $FACET_TEST_OUTPUT/<backend>/<case>/ and says where.
#pragma once

#include "facet/facet.hpp"
#include "test_context.hpp"

#include <array>
#include <functional>
#include <string>

namespace facet::test {

using Pixel = std::array<float, 4>;
using ExpectedPixel = std::function<Pixel(uint32_t x, uint32_t y)>;

struct Mismatch {
    uint32_t count = 0;
    std::string report; // the first mismatches and where the images went
};

// Compares the channels the format has (R8: red only) within `tolerance`; alpha only where `checkAlpha`.
Mismatch compareImage(const TextureData& actual, const ExpectedPixel& expected, float tolerance,
                      bool checkAlpha = true);

// Catch assertion around compareImage.
void requireImage(const TextureData& actual, const ExpectedPixel& expected, float tolerance,
                  bool checkAlpha = true);

Pixel pixelAt(const TextureData& data, uint32_t x, uint32_t y);

// Peak signal-to-noise ratio of the colour channels (not alpha) of two images of one size, in dB, with the
// peak at 1 (8-bit images: 255); infinite for identical images.
double psnr(const TextureData& a, const TextureData& b);

// Pixel-centre coordinates to NDC for a target of the given size (row 0 at the top, NDC +y up).
inline float ndcX(float px, uint32_t width) {
    return 2.0f * px / float(width) - 1.0f;
}
inline float ndcY(float py, uint32_t height) {
    return 1.0f - 2.0f * py / float(height);
}

} // namespace facet::test
