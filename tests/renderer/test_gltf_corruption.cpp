// Generated corruptions of a small .glb and .gltf. Every damaged file is an error that names the file and
// the problem or, where the damage can leave a valid file, a load whose scene is safe to upload; never a
// crash, a hang, or memory beyond what the file could justify. The counts go to docs/reliability.md.
#include "encoded_images.hpp"
#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "scene_invariants.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sys/resource.h>

using namespace facet;
using namespace facet::renderer;

namespace {

// The whole run stays far below this: a corruption that makes the importer allocate what a file declares
// rather than what it holds would pass it at once (the declared sizes below reach terabytes).
constexpr long kPeakResidentBound = 1L << 30;

long peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss * 1024L;
}

enum class Expect { Rejected, RejectedOrLoaded };

struct Corruption {
    std::string name;
    std::vector<uint8_t> bytes;
    Expect expect = Expect::Rejected;
    std::string problem; // what the message must say, beyond the file's name
    std::string extension = ".glb";
};

void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

void set32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = uint8_t(v >> (8 * i));
}

std::vector<uint8_t> glb(std::string json, std::vector<uint8_t> bin) {
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin.push_back(0);
    std::vector<uint8_t> out;
    put32(out, 0x46546C67); // "glTF"
    put32(out, 2);
    put32(out, uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    put32(out, uint32_t(json.size()));
    put32(out, 0x4E4F534A); // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
        put32(out, uint32_t(bin.size()));
        put32(out, 0x004E4942); // "BIN\0"
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

// One textured triangle. BIN: positions at 0, normals at 36, UVs at 72, 16-bit indices at 96, the image
// at 104.
struct Triangle {
    static constexpr size_t kIndices = 96, kImage = 104;
    std::vector<uint8_t> image;
    std::string mimeType;
    std::vector<uint8_t> bin;
    std::string json;

    Triangle(std::vector<uint8_t> encodedImage, const std::string& imageMimeType)
        : image(std::move(encodedImage)), mimeType(imageMimeType) {
        const float data[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, // POSITION
                              0, 0, 1, 0, 0, 1, 0, 0, 1, // NORMAL
                              0, 0, 1, 0, 0, 1};         // TEXCOORD_0
        bin.resize(sizeof data);
        std::memcpy(bin.data(), data, sizeof data);
        for (const uint8_t i : {uint8_t(0), uint8_t(1), uint8_t(2)}) bin.insert(bin.end(), {i, uint8_t(0)});
        bin.resize(kImage);
        bin.insert(bin.end(), image.begin(), image.end());
        const std::string n = std::to_string(image.size());
        json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(bin.size()) +
               R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},)"
               R"({"buffer":0,"byteOffset":96,"byteLength":6},{"buffer":0,"byteOffset":104,"byteLength":)" +
               n +
               R"(}],"accessors":[)"
               R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
               R"({"bufferView":0,"byteOffset":36,"componentType":5126,"count":3,"type":"VEC3"},)"
               R"({"bufferView":0,"byteOffset":72,"componentType":5126,"count":3,"type":"VEC2"},)"
               R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],)"
               R"("images":[{"bufferView":2,"mimeType":")" +
               mimeType +
               R"("}],"textures":[{"source":0}],)"
               R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
               R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},)"
               R"("indices":3,"material":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
    }

    std::vector<uint8_t> file() const { return glb(json, bin); }
    std::vector<uint8_t> withJson(const std::string& from, const std::string& to) const {
        return glb(replaced(json, from, to), bin);
    }
    std::vector<uint8_t> withBin(size_t at, const void* bytes, size_t size) const {
        std::vector<uint8_t> b = bin;
        std::memcpy(b.data() + at, bytes, size);
        return glb(json, b);
    }
    std::vector<uint8_t> withImage(const std::vector<uint8_t>& other) const {
        Triangle t(other, mimeType);
        return t.file();
    }
};

std::vector<uint8_t> bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

struct Tally {
    size_t rejected = 0, loaded = 0;
};

// Writes each corruption, loads it and checks the outcome; returns what happened.
Tally loadAll(const std::vector<Corruption>& corruptions) {
    test::TempDir dir("gltf-corruption");
    Tally tally;
    for (size_t i = 0; i < corruptions.size(); ++i) {
        const Corruption& c = corruptions[i];
        INFO("corruption: " << c.name);
        const std::filesystem::path file = dir.path / ("case-" + std::to_string(i) + c.extension);
        {
            std::ofstream out(file, std::ios::binary);
            out.write(reinterpret_cast<const char*>(c.bytes.data()), std::streamsize(c.bytes.size()));
        }
        try {
            const GltfLoadResult result = loadGltf(file);
            INFO("it loaded");
            REQUIRE(c.expect == Expect::RejectedOrLoaded);
            REQUIRE(test::sceneInvariantViolation(result.scene).empty());
            ++tally.loaded;
        } catch (const Error& e) {
            const std::string message = e.what();
            INFO("message: " << message);
            REQUIRE(message.rfind(file.string() + ": ", 0) == 0);
            REQUIRE(message.size() > file.string().size() + 2);
            if (!c.problem.empty()) REQUIRE_THAT(message, Catch::Matchers::Contains(c.problem));
            ++tally.rejected;
        }
        REQUIRE(peakResidentBytes() < kPeakResidentBound);
    }
    return tally;
}

void report(const std::string& what, size_t count, const Tally& tally) {
    WARN(what << ": " << count << " files, " << tally.rejected << " rejected, " << tally.loaded << " loaded");
}

// A fixed seed: a failure names the corruption, and a rerun makes the same one.
std::mt19937 randomSource() {
    return std::mt19937(20261213u);
}

} // namespace

TEST_CASE("the undamaged files load, so that every rejection below is the damage's doing",
          "[gltf][corruption]") {
    const std::vector<Corruption> good = {
        {"png triangle", Triangle(test::encodedPng(8, 8), "image/png").file(), Expect::RejectedOrLoaded},
        {"jpeg triangle", Triangle(test::encodedJpeg(8, 8), "image/jpeg").file(), Expect::RejectedOrLoaded}};
    CHECK(loadAll(good).loaded == good.size());
}

TEST_CASE("truncated .glb files are rejected at every chunk boundary and at random points",
          "[gltf][corruption]") {
    const std::vector<uint8_t> file = Triangle(test::encodedPng(8, 8), "image/png").file();
    const size_t jsonEnd = 20 + (file[12] | size_t(file[13]) << 8 | size_t(file[14]) << 16);
    std::vector<size_t> cuts = {0,
                                4,
                                8,
                                11,
                                12,
                                16,
                                19,
                                20,
                                jsonEnd - 1,
                                jsonEnd,
                                jsonEnd + 4,
                                jsonEnd + 8,
                                jsonEnd + 8 + Triangle::kImage,
                                file.size() - 1};
    std::mt19937 random = randomSource();
    for (int i = 0; i < 64; ++i)
        cuts.push_back(std::uniform_int_distribution<size_t>(1, file.size() - 1)(random));
    std::vector<Corruption> corruptions;
    for (size_t cut : cuts)
        corruptions.push_back(
            {"cut at byte " + std::to_string(cut), {file.begin(), file.begin() + long(cut)}});
    report("truncations", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("random byte flips are rejected or load a safe scene", "[gltf][corruption]") {
    const std::vector<uint8_t> file = Triangle(test::encodedPng(8, 8), "image/png").file();
    std::mt19937 random = randomSource();
    std::vector<Corruption> corruptions;
    for (int i = 0; i < 400; ++i) {
        std::vector<uint8_t> bytes = file;
        std::string name = "flipped";
        const int flips = std::uniform_int_distribution<int>(1, 4)(random);
        for (int f = 0; f < flips; ++f) {
            const size_t at = std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(random);
            bytes[at] ^= uint8_t(std::uniform_int_distribution<int>(1, 255)(random));
            name += " " + std::to_string(at);
        }
        corruptions.push_back({name, bytes, Expect::RejectedOrLoaded});
    }
    report("byte flips", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("wrong magic, version and chunk lengths are rejected", "[gltf][corruption]") {
    const std::vector<uint8_t> file = Triangle(test::encodedPng(8, 8), "image/png").file();
    const uint32_t jsonLength = file[12] | uint32_t(file[13]) << 8 | uint32_t(file[14]) << 16;
    const size_t bin = 20 + jsonLength;
    auto with = [&](size_t at, uint32_t value) {
        std::vector<uint8_t> bytes = file;
        set32(bytes, at, value);
        return bytes;
    };
    const std::vector<Corruption> corruptions = {
        {"magic glTX", with(0, 0x58546C67)},
        {"version 1", with(4, 1)},
        {"version 3", with(4, 3)},
        {"total length beyond the file", with(8, uint32_t(file.size() + 4))},
        {"total length 0", with(8, 0)},
        {"total length short of the chunks", with(8, uint32_t(file.size() - 8))},
        {"JSON chunk length 0", with(12, 0)},
        {"JSON chunk length beyond the file", with(12, 0xFFFFFFF0u)},
        {"JSON chunk length into the BIN chunk", with(12, jsonLength + 8)},
        {"JSON chunk type wrong", with(16, 0x4E4F534B)},
        {"BIN chunk length beyond the file", with(bin, 0xFFFFFFF0u)},
        {"BIN chunk shorter than its buffer", with(bin, 8)},
        {"0 bytes", {}},
        {"0 bytes .gltf", {}, Expect::Rejected, "", ".gltf"},
    };
    report("header and chunk damage", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("accessors, views and indices beyond their data, and NaN or infinite positions, are rejected",
          "[gltf][corruption]") {
    const Triangle t(test::encodedPng(8, 8), "image/png");
    const std::string position = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3")";
    const uint16_t badIndex = 7;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const std::vector<Corruption> corruptions = {
        {"POSITION count 9", t.withJson(position, replaced(position, "3", "9")), Expect::Rejected,
         "reaches beyond bufferView 0"},
        {"POSITION count 10^12", t.withJson(position, replaced(position, "3", "1000000000000")),
         Expect::Rejected},
        {"POSITION count 10^9 without a bufferView",
         t.withJson(position, R"({"componentType":5126,"count":1000000000,"type":"VEC3")"), Expect::Rejected,
         "1000000000 elements"},
        {"NORMAL offset past its view", t.withJson(R"("byteOffset":36,)", R"("byteOffset":90,)"),
         Expect::Rejected, "reaches beyond bufferView 0"},
        {"view length past its buffer", t.withJson(R"("byteLength":96})", R"("byteLength":96000})"),
         Expect::Rejected},
        {"image view past its buffer",
         t.withJson(R"("byteOffset":104,"byteLength":)", R"("byteOffset":104000,"byteLength":)"),
         Expect::Rejected, "image 0 (bufferView 2) reaches beyond its buffer"},
        {"view offset 2^32", t.withJson(R"("byteOffset":96,)", R"("byteOffset":4294967296,)"),
         Expect::Rejected},
        {"buffer length 10^12",
         t.withJson(R"("buffers":[{"byteLength":)", R"("buffers":[{"byteLength":1000000000000,"x":)"),
         Expect::Rejected},
        {"index 7 of 3 vertices", t.withBin(Triangle::kIndices + 2, &badIndex, 2), Expect::Rejected,
         "index 7 is out of range for 3 vertices"},
        {"NaN position", t.withBin(4, &nan, 4), Expect::Rejected, "NaN or infinity"},
        {"infinite position", t.withBin(32, &inf, 4), Expect::Rejected, "NaN or infinity"},
        {"accessor index 9", t.withJson(R"("POSITION":0)", R"("POSITION":9)"), Expect::Rejected},
        {"component type 5127", t.withJson(R"("componentType":5123)", R"("componentType":5127)"),
         Expect::Rejected},
    };
    report("accessor and index damage", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("images of 0 or 65536 x 65536 pixels and corrupt PNG or JPEG data are rejected",
          "[gltf][corruption]") {
    const std::vector<uint8_t> png = test::encodedPng(8, 8), jpeg = test::encodedJpeg(16, 16);
    const Triangle pngTriangle(png, "image/png"), jpegTriangle(jpeg, "image/jpeg");
    auto pngWithSize = [&](uint32_t width, uint32_t height) {
        std::vector<uint8_t> bytes = png; // IHDR: width and height, big-endian, at 16 and 20
        for (int i = 0; i < 4; ++i) {
            bytes[16 + size_t(i)] = uint8_t(width >> (24 - 8 * i));
            bytes[20 + size_t(i)] = uint8_t(height >> (24 - 8 * i));
        }
        return pngTriangle.withImage(bytes);
    };
    auto prefix = [](const std::vector<uint8_t>& bytes, size_t n) {
        return std::vector<uint8_t>(bytes.begin(), bytes.begin() + long(n));
    };
    // A chunk (IHDR, the first, at byte 8) declaring far more bytes than follow it: stb would grow a buffer
    // to that length before reading it.
    std::vector<uint8_t> longChunk = png;
    longChunk[8] = 0x7f;
    std::vector<uint8_t> garbledJpeg = jpeg;
    for (size_t i = 2; i < 64; ++i) garbledJpeg[i] = uint8_t(i * 37);
    std::vector<Corruption> corruptions = {
        {"PNG 0 x 8", pngWithSize(0, 8), Expect::Rejected, "image 0"},
        {"PNG 65536 x 65536", pngWithSize(65536, 65536), Expect::Rejected, "65536x65536"},
        {"PNG 16384 x 16384", pngWithSize(16384, 16384), Expect::Rejected, "16384x16384"},
        {"PNG chunk longer than the file", pngTriangle.withImage(longChunk), Expect::Rejected,
         "PNG chunk at byte 8"},
        {"PNG cut in half", pngTriangle.withImage(prefix(png, png.size() / 2)), Expect::Rejected, "image 0"},
        {"PNG signature only", pngTriangle.withImage(prefix(png, 8)), Expect::Rejected, "image 0"},
        {"JPEG header garbled", jpegTriangle.withImage(garbledJpeg), Expect::Rejected, "image 0"},
        {"JPEG start of image only", jpegTriangle.withImage(prefix(jpeg, 2)), Expect::Rejected, "image 0"},
    };
    // Damage inside compressed pixel data may still decode (to other pixels): it must not crash.
    std::mt19937 random = randomSource();
    for (const auto* image : {&png, &jpeg})
        for (int i = 0; i < 32; ++i) {
            std::vector<uint8_t> bytes = *image;
            const size_t at =
                std::uniform_int_distribution<size_t>(bytes.size() / 4, bytes.size() - 1)(random);
            bytes[at] ^= 0x5A;
            if (i % 2) bytes.resize(at);
            const Triangle& t = image == &png ? pngTriangle : jpegTriangle;
            corruptions.push_back({(image == &png ? "PNG data" : "JPEG data") +
                                       std::string(i % 2 ? " cut at " : " flipped at ") + std::to_string(at),
                                   t.withImage(bytes), Expect::RejectedOrLoaded});
        }
    report("image damage", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("missing external files, cyclic node graphs and absurd nesting are rejected",
          "[gltf][corruption]") {
    const std::string head = R"({"asset":{"version":"2.0"},)";
    std::string deepExtras = head + R"("extras":)";
    deepExtras += std::string(100000, '[') + std::string(100000, ']') + "}";
    const std::vector<Corruption> corruptions = {
        {"missing buffer file", bytesOf(head + R"("buffers":[{"uri":"absent.bin","byteLength":4}]})"),
         Expect::Rejected, "absent.bin", ".gltf"},
        {"missing image file",
         bytesOf(head + R"("images":[{"uri":"absent.png"}],"textures":[{"source":0}]})"), Expect::Rejected,
         "absent.png", ".gltf"},
        {"two-node cycle",
         bytesOf(head + R"("nodes":[{"children":[1]},{"children":[0]}],"scenes":[{"nodes":[0]}]})"),
         Expect::Rejected, "cycle", ".gltf"},
        {"own child", bytesOf(head + R"("nodes":[{"children":[0]}]})"), Expect::Rejected, "own child",
         ".gltf"},
        {"two parents", bytesOf(head + R"("nodes":[{"children":[2]},{"children":[2]},{}]})"),
         Expect::Rejected, "more than one parent", ".gltf"},
        {"JSON nested 100000 deep", bytesOf(deepExtras), Expect::Rejected, "nested", ".gltf"},
    };
    report("references and nesting", corruptions.size(), loadAll(corruptions));
}

TEST_CASE("a node hierarchy 100000 deep loads and places its deepest node", "[gltf][corruption]") {
    constexpr int kDepth = 100000;
    std::string json = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[)";
    for (int i = 0; i < kDepth; ++i)
        json += (i ? "," : "") + std::string(R"({"translation":[0,0,1])") +
                (i + 1 < kDepth ? R"(,"children":[)" + std::to_string(i + 1) + "]}" : "}");
    json += "]}";
    test::TempDir dir("gltf-deep");
    const std::filesystem::path file = dir.path / "deep.gltf";
    std::ofstream(file) << json;
    const GltfLoadResult result = loadGltf(file);
    REQUIRE(result.scene.nodes.size() == size_t(kDepth));
    CHECK(result.scene.world(kDepth - 1)[3].z == float(kDepth));
    CHECK(peakResidentBytes() < kPeakResidentBound);
}
