// HDR panoramas: the direction mapping, Radiance and OpenEXR files (the shared environments where present,
// files made here otherwise), and every kind of bad file as an error naming it.
#include "encoded_images.hpp"
#include "facet/error.hpp"
#include "facet/renderer/environment.hpp"
#include "temp_dir.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>

#if FACET_HAS_OPENEXR
#include <OpenEXR/ImfRgbaFile.h>
#endif

using namespace facet;
using namespace facet::renderer;

namespace {

std::filesystem::path sharedEnvironments() {
    if (const char* dir = std::getenv("FACET_SHARED_ASSETS"))
        return std::filesystem::path(dir) / "environments";
    return std::filesystem::path(FACET_SOURCE_DIR).parent_path() / "shared" / "assets" / "environments";
}

void writeBytes(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<uint8_t> readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// RGBE of a linear value, as Radiance writes it (a shared exponent, 8 mantissa bits per channel).
std::array<uint8_t, 4> rgbe(const glm::vec3& c) {
    const float largest = std::max(c.r, std::max(c.g, c.b));
    if (largest < 1e-32f) return {0, 0, 0, 0};
    int exponent = 0;
    const float scale = std::frexp(largest, &exponent) * 256.0f / largest;
    return {uint8_t(c.r * scale), uint8_t(c.g * scale), uint8_t(c.b * scale), uint8_t(exponent + 128)};
}

// A flat (not run-length encoded) Radiance file of width x height texels of `texel(x, y)`.
std::vector<uint8_t> radianceFile(uint32_t width, uint32_t height,
                                  const std::function<glm::vec3(uint32_t, uint32_t)>& texel) {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " +
                               std::to_string(width) + "\n";
    std::vector<uint8_t> bytes(header.begin(), header.end());
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (uint8_t b : rgbe(texel(x, y))) bytes.push_back(b);
    return bytes;
}

// A run-length encoded Radiance file (each channel of each scanline as literal dumps, as encoders do for
// noisy data), width >= 8.
std::vector<uint8_t> runLengthRadianceFile(uint32_t width, uint32_t height,
                                           const std::function<glm::vec3(uint32_t, uint32_t)>& texel) {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " +
                               std::to_string(width) + "\n";
    std::vector<uint8_t> bytes(header.begin(), header.end());
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t b : {2u, 2u, width >> 8, width & 255u}) bytes.push_back(uint8_t(b));
        for (int channel = 0; channel < 4; ++channel)
            for (uint32_t x = 0; x < width; x += 128) {
                const uint32_t count = std::min(width - x, 128u);
                bytes.push_back(uint8_t(count));
                for (uint32_t i = 0; i < count; ++i) bytes.push_back(rgbe(texel(x + i, y))[size_t(channel)]);
            }
    }
    return bytes;
}

#if FACET_HAS_OPENEXR
std::vector<uint8_t> openExrFile(const std::filesystem::path& file, Imf::Compression compression) {
    std::vector<Imf::Rgba> texels(16 * 8);
    for (size_t i = 0; i < texels.size(); ++i)
        texels[i] = Imf::Rgba(float(i % 16) * 0.3f, float(i / 16) * 0.2f, 0.5f, 1.0f);
    {
        Imf::RgbaOutputFile out(file.c_str(), 16, 8, Imf::WRITE_RGB, 1, Imath::V2f(0, 0), 1,
                                Imf::INCREASING_Y, compression);
        out.setFrameBuffer(texels.data(), 1, 16);
        out.writePixels(8);
    }
    return readBytes(file);
}
#endif

// Loading must fail with `code`, and the message name the file and say `problem`.
void requireRejected(const std::filesystem::path& file, ErrorCode code, const std::string& problem) {
    INFO(file.filename().string());
    try {
        loadPanorama(file);
        FAIL("loaded");
    } catch (const Error& e) {
        INFO(e.what());
        CHECK(e.code() == code);
        CHECK(std::string(e.what()).find(file.string()) != std::string::npos);
        CHECK(std::string(e.what()).find(problem) != std::string::npos);
    }
}

} // namespace

TEST_CASE("the panorama mapping is the Khronos sample renderer's, and its inverse", "[environment]") {
    // The centre column faces +Z, a quarter across faces +X, the top row is +Y.
    CHECK(panoramaUv({0, 0, 1}).x == Approx(0.5f));
    CHECK(panoramaUv({1, 0, 0}).x == Approx(0.25f));
    CHECK(panoramaUv({-1, 0, 0}).x == Approx(0.75f));
    CHECK(panoramaUv({0, 1, 0}).y == Approx(0.0f).margin(1e-6));
    CHECK(panoramaUv({0, -1, 0}).y == Approx(1.0f));
    CHECK(panoramaUv({0, 0, 1}).y == Approx(0.5f));
    for (float u = 0.02f; u < 1.0f; u += 0.07f)
        for (float v = 0.03f; v < 1.0f; v += 0.09f) {
            const glm::vec2 back = panoramaUv(panoramaDirection({u, v}));
            CHECK(back.x == Approx(u).margin(1e-5));
            CHECK(back.y == Approx(v).margin(1e-5));
            CHECK(glm::length(panoramaDirection({u, v})) == Approx(1.0f));
        }
}

TEST_CASE("a Radiance file loads its texels, top row first", "[environment]") {
    test::TempDir dir("environment");
    const auto texel = [](uint32_t x, uint32_t y) {
        return glm::vec3(float(x + 1), float(y + 1) * 0.5f, 0.25f);
    };
    const std::filesystem::path file = dir.path / "gradient.hdr";
    writeBytes(file, radianceFile(8, 4, texel));
    const PanoramaLoad load = loadPanorama(file);
    CHECK(load.warnings.empty());
    REQUIRE(load.panorama.width == 8);
    REQUIRE(load.panorama.height == 4);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
            const glm::vec3 expected = texel(x, y), got = load.panorama.at(x, y);
            for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(expected[c]).epsilon(0.01));
        }
}

TEST_CASE("the shared environments load in both formats, alike", "[environment][shared]") {
    const std::filesystem::path dir = sharedEnvironments();
    if (!std::filesystem::exists(dir / "studio.hdr")) {
        WARN("the shared environments are not here (" << dir << "); skipped");
        return;
    }
    // The largest values the environments' README gives, read with OpenEXR 3.1.5.
    const std::pair<const char*, float> largest[] = {
        {"studio", 118.4f}, {"courtyard", 55.6f}, {"sunset", 6520.0f}, {"city", 33952.0f}};
    for (const auto& [name, peak] : largest) {
        INFO(name);
        const PanoramaLoad hdr = loadPanorama(dir / (std::string(name) + ".hdr"));
        CHECK(hdr.warnings.empty());
        CHECK(hdr.panorama.width == 1024);
        CHECK(hdr.panorama.height == 512);
        float hdrPeak = 0;
        for (const glm::vec4& t : hdr.panorama.texels) hdrPeak = std::max({hdrPeak, t.r, t.g, t.b});
        CHECK(hdrPeak == Approx(peak).epsilon(0.005));
        if (!openExrSupported()) continue;
        const PanoramaLoad exr = loadPanorama(dir / (std::string(name) + ".exr"));
        CHECK(exr.warnings.empty());
        REQUIRE(exr.panorama.texels.size() == hdr.panorama.texels.size());
        float exrPeak = 0;
        double relative = 0;
        for (size_t i = 0; i < exr.panorama.texels.size(); ++i) {
            const glm::vec3 a = exr.panorama.texels[i], b = hdr.panorama.texels[i];
            exrPeak = std::max({exrPeak, a.r, a.g, a.b});
            relative += glm::length(a - b) / std::max(glm::length(a), 1e-3f);
        }
        CHECK(exrPeak == Approx(peak).epsilon(0.001));
        // RGBE keeps 8 mantissa bits: the two agree to within its rounding.
        CHECK(relative / double(exr.panorama.texels.size()) < 0.01);
    }
}

TEST_CASE("bad environment files are errors that name the file and the problem", "[environment][errors]") {
    test::TempDir dir("environment");
    const auto gray = [](uint32_t, uint32_t) { return glm::vec3(0.5f); };
    requireRejected(dir.path / "missing.hdr", ErrorCode::Io, "cannot open the file");

    const std::vector<uint8_t> good = radianceFile(8, 4, gray);
    std::vector<uint8_t> truncated(good.begin(), good.end() - 10);
    writeBytes(dir.path / "truncated.hdr", truncated);
    requireRejected(dir.path / "truncated.hdr", ErrorCode::InvalidArgument, "is truncated: scanline 3 of 4");

    writeBytes(dir.path / "header-only.hdr", {good.begin(), good.begin() + 20});
    requireRejected(dir.path / "header-only.hdr", ErrorCode::InvalidArgument, "ends inside its header");

    writeBytes(dir.path / "square.hdr", radianceFile(4, 4, gray));
    requireRejected(dir.path / "square.hdr", ErrorCode::InvalidArgument, "not an equirectangular panorama");

    writeBytes(dir.path / "photo.png", test::encodedPng(8, 4));
    requireRejected(dir.path / "photo.png", ErrorCode::InvalidArgument, "is a low-dynamic-range image");

    writeBytes(dir.path / "noise.hdr", {0x13, 0x37, 0x00, 0xff, 0x42});
    requireRejected(dir.path / "noise.hdr", ErrorCode::InvalidArgument, "is not an image");

    std::string huge = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1000000 +X 2000000\n";
    writeBytes(dir.path / "huge.hdr", {huge.begin(), huge.end()});
    requireRejected(dir.path / "huge.hdr", ErrorCode::InvalidArgument,
                    "declares 2000000x1000000 texels; Facet reads panoramas up to 8192");

    // A run-length encoded scanline whose run overshoots the width.
    std::string rle = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\n";
    std::vector<uint8_t> overrun(rle.begin(), rle.end());
    for (int b : {2, 2, 0, 8, 128 + 9, 7}) overrun.push_back(uint8_t(b));
    writeBytes(dir.path / "overrun.hdr", overrun);
    requireRejected(dir.path / "overrun.hdr", ErrorCode::InvalidArgument, "a run reaching beyond its width");

    const std::filesystem::path shared = sharedEnvironments() / "courtyard.exr";
    if (openExrSupported() && std::filesystem::exists(shared)) {
        const std::vector<uint8_t> exr = readBytes(shared);
        writeBytes(dir.path / "truncated.exr", {exr.begin(), exr.begin() + std::ptrdiff_t(exr.size() / 2)});
        requireRejected(dir.path / "truncated.exr", ErrorCode::InvalidArgument,
                        "cannot be decoded as OpenEXR");
        writeBytes(dir.path / "header.exr", {exr.begin(), exr.begin() + 64});
        requireRejected(dir.path / "header.exr", ErrorCode::InvalidArgument, "beyond the end of the file");
    }
}

TEST_CASE("texels too bright for a half float are clamped with a warning naming the file", "[environment]") {
    test::TempDir dir("environment");
    const std::filesystem::path file = dir.path / "sun.hdr";
    writeBytes(file, radianceFile(8, 4, [](uint32_t x, uint32_t y) {
                   return x == 3 && y == 1 ? glm::vec3(1e5f) : glm::vec3(1.0f);
               }));
    const PanoramaLoad load = loadPanorama(file);
    REQUIRE(load.warnings.size() == 1);
    CHECK(load.warnings[0].find(file.string()) != std::string::npos);
    CHECK(load.warnings[0].find("3 texel channel(s) above 65504") != std::string::npos);
    CHECK(load.panorama.at(3, 1).r == kMaxRadiance);
    CHECK(load.panorama.at(2, 1).r == Approx(1.0f));
}

#if FACET_HAS_OPENEXR
// The original's header with the four bytes after `attribute`'s name, type and size (its value) replaced
// by `values`, or its size by `size`.
std::vector<uint8_t> patchedHeader(std::vector<uint8_t> bytes, const std::string& attribute,
                                   const std::vector<int32_t>& values, std::optional<int32_t> size = {}) {
    const auto at = std::search(bytes.begin(), bytes.end(), attribute.begin(), attribute.end());
    REQUIRE(at != bytes.end());
    auto field = at + std::ptrdiff_t(attribute.size()) + 1;
    field = std::find(field, bytes.end(), uint8_t(0)) + 1; // past the type name
    if (size) std::memcpy(&*field, &*size, 4);
    field += 4;
    for (int32_t v : values) std::memcpy(&*field, &v, 4), field += 4;
    return bytes;
}

TEST_CASE("OpenEXR headers that declare more than the file holds are refused before anything is allocated",
          "[environment][errors]") {
    test::TempDir dir("environment");
    const std::vector<uint8_t> good = openExrFile(dir.path / "good.exr", Imf::ZIP_COMPRESSION);
    // A corrupt attribute size once made OpenEXR allocate 1.7 GB; a square data window of 8192 texels, 1 GiB.
    writeBytes(dir.path / "attribute.exr", patchedHeader(good, "compression", {}, 1701734764));
    requireRejected(dir.path / "attribute.exr", ErrorCode::InvalidArgument,
                    "its attribute 'compression' declares 1701734764 bytes, beyond the end of the file");
    writeBytes(dir.path / "square.exr", patchedHeader(good, "dataWindow", {0, 0, 8191, 8191}));
    requireRejected(dir.path / "square.exr", ErrorCode::InvalidArgument,
                    "its data window is 8192x8192, not an equirectangular panorama");
    writeBytes(dir.path / "wide.exr", patchedHeader(good, "dataWindow", {0, 0, 16383, 8191}));
    requireRejected(
        dir.path / "wide.exr", ErrorCode::InvalidArgument,
        "its data window declares 16384x8192 texels; Facet reads panoramas up to 8192 texels wide");
    // OpenEXR reads a box2i as 16 bytes and a channel list up to its empty name, whatever sizes they declare.
    writeBytes(dir.path / "box.exr", patchedHeader(good, "displayWindow", {}, 6));
    requireRejected(dir.path / "box.exr", ErrorCode::InvalidArgument,
                    "its attribute 'displayWindow' of type box2i declares 6 bytes, not 16");
    writeBytes(dir.path / "channels.exr", patchedHeader(good, "channels", {}, 30));
    requireRejected(dir.path / "channels.exr", ErrorCode::InvalidArgument,
                    "its channel list does not fill the 30 bytes it declares");
    std::vector<uint8_t> multiPart = good;
    multiPart[5] |= 0x10; // bit 12 of the version field
    writeBytes(dir.path / "multi-part.exr", multiPart);
    requireRejected(dir.path / "multi-part.exr", ErrorCode::InvalidArgument,
                    "is a multi-part or deep OpenEXR file");
    std::vector<uint8_t> renamed = good;
    const std::string window = "dataWindow";
    *std::search(renamed.begin(), renamed.end(), window.begin(), window.end()) = 'D';
    writeBytes(dir.path / "no-window.exr", renamed);
    requireRejected(dir.path / "no-window.exr", ErrorCode::InvalidArgument, "has no data window");
}

TEST_CASE("NaN, infinite and negative OpenEXR texels are replaced, with a warning naming the file",
          "[environment]") {
    test::TempDir dir("environment");
    const std::filesystem::path file = dir.path / "broken.exr";
    {
        std::vector<Imf::Rgba> texels(8 * 4, Imf::Rgba(0.5f, 0.5f, 0.5f, 1.0f));
        texels[1].r = std::numeric_limits<float>::quiet_NaN();
        texels[2].g = std::numeric_limits<float>::infinity();
        texels[3].b = -std::numeric_limits<float>::infinity();
        texels[4].r = -2.0f;
        texels[5].g = -0.001f; // ringing: zeroed, not reported
        Imf::RgbaOutputFile out(file.c_str(), 8, 4, Imf::WRITE_RGB);
        out.setFrameBuffer(texels.data(), 1, 8);
        out.writePixels(4);
    }
    const PanoramaLoad load = loadPanorama(file);
    REQUIRE(load.warnings.size() == 2);
    CHECK(load.warnings[0].find(file.string() + ": 3 texel channel(s) not finite") != std::string::npos);
    CHECK(load.warnings[1].find("1 texel channel(s) below -0.01") != std::string::npos);
    CHECK(load.panorama.at(1, 0).r == 0.0f);
    CHECK(load.panorama.at(2, 0).g == kMaxRadiance);
    CHECK(load.panorama.at(3, 0).b == 0.0f);
    CHECK(load.panorama.at(4, 0).r == 0.0f);
    CHECK(load.panorama.at(5, 0).g == 0.0f);
    CHECK(load.panorama.at(6, 0).r == Approx(0.5f));
    for (const glm::vec4& t : load.panorama.texels)
        for (int c = 0; c < 3; ++c) CHECK(std::isfinite(t[c]));
}
#endif

TEST_CASE("the built-in sky is bright above, darker below, finite and made without files", "[environment]") {
    const Panorama sky = defaultSky(128);
    REQUIRE(sky.width == 128);
    REQUIRE(sky.height == 64);
    REQUIRE(sky.texels.size() == 128u * 64u);
    float above = 0, below = 0;
    for (uint32_t y = 0; y < sky.height; ++y)
        for (uint32_t x = 0; x < sky.width; ++x) {
            const glm::vec3 t = sky.at(x, y);
            for (int c = 0; c < 3; ++c) REQUIRE((std::isfinite(t[c]) && t[c] >= 0.0f));
            (y < sky.height / 2 ? above : below) += t.g;
        }
    CHECK(above > 2.0f * below);
}

TEST_CASE("generated corruptions of Radiance and OpenEXR panoramas are rejected or load safely",
          "[environment][errors]") {
    test::TempDir dir("environment");
    struct Original {
        std::string name;
        std::vector<uint8_t> bytes;
    };
    std::vector<Original> originals = {
        {"run-length.hdr", runLengthRadianceFile(16, 8, [](uint32_t x, uint32_t y) {
             return glm::vec3(float(x) * 0.4f + 0.1f, float(y) * 0.3f, 2.0f);
         })}};
#if FACET_HAS_OPENEXR
    originals.push_back({"zip.exr", openExrFile(dir.path / "zip-original.exr", Imf::ZIP_COMPRESSION)});
    originals.push_back({"dwab.exr", openExrFile(dir.path / "dwab-original.exr", Imf::DWAB_COMPRESSION)});
#endif
    std::mt19937 random(20261217);
    size_t rejected = 0, loaded = 0;
    for (const Original& original : originals) {
        INFO(original.name);
        const std::filesystem::path file = dir.path / original.name;
        writeBytes(file, original.bytes);
        REQUIRE(loadPanorama(file).panorama.width == 16); // the undamaged file loads
        std::vector<std::vector<uint8_t>> damaged;
        for (int cut = 0; cut < 48; ++cut)
            damaged.emplace_back(original.bytes.begin(),
                                 original.bytes.begin() +
                                     std::ptrdiff_t(original.bytes.size() * size_t(cut) / 48));
        for (int flips = 0; flips < 200; ++flips) {
            std::vector<uint8_t> bytes = original.bytes;
            for (int f = 0; f <= flips % 4; ++f)
                bytes[random() % bytes.size()] ^= uint8_t(1u << (random() % 8));
            damaged.push_back(std::move(bytes));
        }
        for (const std::vector<uint8_t>& bytes : damaged) {
            writeBytes(file, bytes);
            try {
                const PanoramaLoad load = loadPanorama(file);
                const Panorama& p = load.panorama;
                REQUIRE(p.texels.size() == size_t(p.width) * p.height);
                REQUIRE((p.width == 2 * p.height || (p.width == 1 && p.height == 1)));
                for (const glm::vec4& t : p.texels)
                    for (int c = 0; c < 3; ++c)
                        REQUIRE((std::isfinite(t[c]) && t[c] >= 0 && t[c] <= kMaxRadiance));
                ++loaded;
            } catch (const Error& e) {
                INFO(e.what());
                REQUIRE(std::string(e.what()).rfind(file.string() + ": ", 0) == 0);
                ++rejected;
            }
        }
    }
    std::printf("environment corruptions: %zu files, %zu rejected naming the file, %zu loaded safely\n",
                rejected + loaded, rejected, loaded);
    // Every cut short of the whole file is an error (the cut at 0 bytes included).
    CHECK(rejected >= 48 * originals.size());
}
