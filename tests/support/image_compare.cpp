#include "image_compare.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace facet::test {
namespace {

std::filesystem::path outputFolder() {
    const char* root = std::getenv("FACET_TEST_OUTPUT");
    std::string name = Catch::getResultCapture().getCurrentTestName();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return std::filesystem::path(root ? root : "test-output") / toString(backendUnderTest()) / name;
}

} // namespace

Pixel pixelAt(const TextureData& data, uint32_t x, uint32_t y) {
    return toRGBA32F(data).at(x, y);
}

double psnr(const TextureData& a, const TextureData& b) {
    const ImageRGBA32F x = toRGBA32F(a), y = toRGBA32F(b);
    if (x.width != y.width || x.height != y.height)
        fail(ErrorCode::InvalidArgument, "psnr of images of different sizes");
    double squared = 0;
    for (size_t i = 0; i < x.pixels.size(); ++i)
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(x.pixels[i][c]) - double(y.pixels[i][c]);
            squared += d * d;
        }
    if (squared == 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(double(x.pixels.size() * 3) / squared);
}

Mismatch compareImage(const TextureData& actual, const ExpectedPixel& expected, float tolerance,
                      bool checkAlpha) {
    const ImageRGBA32F image = toRGBA32F(actual);
    const uint32_t channels = isDepthFormat(actual.format) ? 1 : formatInfo(actual.format).channels;
    ImageRGBA32F want{image.width, image.height, {}}, diff{image.width, image.height, {}};
    Mismatch result;
    std::ostringstream report;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const Pixel e = expected(x, y);
            const Pixel& a = image.at(x, y);
            want.pixels.push_back(e);
            Pixel d{0, 0, 0, 1};
            bool bad = false;
            for (uint32_t c = 0; c < 4; ++c) {
                if (c >= channels || (c == 3 && !checkAlpha)) continue;
                const float delta = std::fabs(a[c] - e[c]);
                if (c < 3) d[c] = std::min(1.0f, delta * 8.0f);
                if (!(delta <= tolerance)) bad = true;
            }
            diff.pixels.push_back(d);
            if (bad && result.count++ < 8)
                report << "  pixel (" << x << ", " << y << "): got (" << a[0] << ", " << a[1] << ", " << a[2]
                       << ", " << a[3] << "), expected (" << e[0] << ", " << e[1] << ", " << e[2] << ", "
                       << e[3] << ")\n";
        }
    if (result.count) {
        const std::filesystem::path folder = outputFolder();
        writePng(folder / "actual.png", image);
        writePng(folder / "expected.png", want);
        writePng(folder / "diff.png", diff);
        report << "  " << result.count << " of " << image.width * image.height
               << " pixels differ by more than " << tolerance << "; images in " << folder.string();
    }
    result.report = report.str();
    return result;
}

void requireImage(const TextureData& actual, const ExpectedPixel& expected, float tolerance,
                  bool checkAlpha) {
    const Mismatch m = compareImage(actual, expected, tolerance, checkAlpha);
    INFO(m.report);
    REQUIRE(m.count == 0);
}

} // namespace facet::test
