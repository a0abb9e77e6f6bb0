// EXT_meshopt_compression: files compressed here by Debian's meshoptimizer encoder load to the data they were
// made from, whatever the mode and filter; compressed bytes that do not decode, or views that cannot hold
// what they claim, are errors naming the buffer view.
#include "facet/renderer/gltf_loader.hpp"
#include "gltf_test_files.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <glm/glm.hpp>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

// A 10 x 10 grid of vertices on a bumpy surface: positions, unit normals, two index lists over it.
struct Grid {
    std::vector<glm::vec3> positions, normals;
    std::vector<uint32_t> triangles;
    std::vector<uint16_t> sequence; // the same triangles, 16-bit, for INDICES
    Grid() {
        constexpr uint32_t n = 10;
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const float u = float(x) / (n - 1), v = float(y) / (n - 1);
                positions.push_back({u, 0.2f * std::sin(6 * u) * std::cos(5 * v), v});
                normals.push_back(glm::normalize(glm::vec3(-1.2f * std::cos(6 * u) * std::cos(5 * v), 1.0f,
                                                           std::sin(6 * u) * std::sin(5 * v))));
            }
        for (uint32_t y = 0; y + 1 < n; ++y)
            for (uint32_t x = 0; x + 1 < n; ++x) {
                const uint32_t i = y * n + x;
                for (uint32_t k : {i, i + n, i + 1, i + 1, i + n, i + n + 1}) {
                    triangles.push_back(k);
                    sequence.push_back(uint16_t(k));
                }
            }
    }
};

struct Encoded {
    std::vector<unsigned char> bytes;
    size_t offset;
};

// The file: buffer 0 the compressed streams (compressed.bin), buffer 1 the fallback without data; bufferViews
// 0 positions (ATTRIBUTES), 1 normals as octahedral snorm8 (ATTRIBUTES + OCTAHEDRAL, KHR_mesh_quantization),
// 2 uint32 TRIANGLES, 3 uint16 INDICES. `edit` changes the JSON before it is written, `compressed` its bytes.
std::filesystem::path writeMeshoptFile(const test::TempDir& dir, const Grid& g,
                                       const std::function<void(nlohmann::json&)>& edit = {},
                                       const std::function<void(std::vector<unsigned char>&)>& corrupt = {}) {
    std::vector<unsigned char> compressed;
    auto append = [&](std::vector<unsigned char> bytes) {
        const size_t offset = compressed.size();
        compressed.insert(compressed.end(), bytes.begin(), bytes.end());
        compressed.resize((compressed.size() + 3) / 4 * 4);
        return std::pair{offset, bytes.size()};
    };
    const size_t count = g.positions.size(), indices = g.triangles.size();
    std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(count, 12));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), g.positions.data(), count, 12));
    const auto positions = append(out);
    std::vector<int8_t> octahedral(count * 4);
    // meshopt_encodeFilterOct reads 4 floats per vector: the normals padded to that.
    std::vector<float> padded;
    for (const glm::vec3& n : g.normals) padded.insert(padded.end(), {n.x, n.y, n.z, 0.0f});
    meshopt_encodeFilterOct(octahedral.data(), count, 4, 8, padded.data());
    out.assign(meshopt_encodeVertexBufferBound(count, 4), 0);
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), octahedral.data(), count, 4));
    const auto normals = append(out);
    out.assign(meshopt_encodeIndexBufferBound(indices, count), 0);
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), g.triangles.data(), indices));
    const auto triangles = append(out);
    out.assign(meshopt_encodeIndexSequenceBound(indices, count), 0);
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), g.triangles.data(), indices));
    const auto sequence = append(out);
    if (corrupt) corrupt(compressed);
    std::ofstream(dir.path / "compressed.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(compressed.data()), std::streamsize(compressed.size()));

    const size_t positionsAt = 0, normalsAt = count * 12, trianglesAt = normalsAt + count * 4,
                 sequenceAt = trianglesAt + indices * 4, fallbackLength = sequenceAt + indices * 2;
    auto view = [](size_t at, size_t length, size_t stride, std::pair<size_t, size_t> source, size_t elements,
                   const char* mode, const char* filter) {
        nlohmann::json extension = {
            {"buffer", 0},          {"byteOffset", source.first}, {"byteLength", source.second},
            {"byteStride", stride}, {"count", elements},          {"mode", mode}};
        if (filter) extension["filter"] = filter;
        nlohmann::json v = {{"buffer", 1},
                            {"byteOffset", at},
                            {"byteLength", length},
                            {"extensions", {{"EXT_meshopt_compression", extension}}}};
        if (std::string(mode) == "ATTRIBUTES") v["byteStride"] = stride;
        return v;
    };
    glm::vec3 low(1e9f), high(-1e9f);
    for (const glm::vec3& p : g.positions) low = glm::min(low, p), high = glm::max(high, p);
    nlohmann::json file = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"extensionsRequired", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"buffers",
         {{{"uri", "compressed.bin"}, {"byteLength", compressed.size()}},
          {{"byteLength", fallbackLength},
           {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}},
        {"bufferViews",
         {view(positionsAt, count * 12, 12, positions, count, "ATTRIBUTES", nullptr),
          view(normalsAt, count * 4, 4, normals, count, "ATTRIBUTES", "OCTAHEDRAL"),
          view(trianglesAt, indices * 4, 4, triangles, indices, "TRIANGLES", nullptr),
          view(sequenceAt, indices * 2, 2, sequence, indices, "INDICES", nullptr)}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", count},
           {"type", "VEC3"},
           {"min", {low.x, low.y, low.z}},
           {"max", {high.x, high.y, high.z}}},
          {{"bufferView", 1},
           {"componentType", 5120},
           {"normalized", true},
           {"count", count},
           {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5125}, {"count", indices}, {"type", "SCALAR"}},
          {{"bufferView", 3}, {"componentType", 5123}, {"count", indices}, {"type", "SCALAR"}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}},
             {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 3}}}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
    if (edit) edit(file);
    const std::filesystem::path path = dir.path / "grid.gltf";
    std::ofstream(path) << file.dump();
    return path;
}

} // namespace

TEST_CASE("EXT_meshopt_compression files load to the data they were compressed from, in every mode",
          "[gltf][meshopt]") {
    test::TempDir dir("gltf-test");
    const Grid grid;
    const Scene scene = loadGltf(writeMeshoptFile(dir, grid)).scene;
    REQUIRE(scene.meshes.size() == 1);
    REQUIRE(scene.meshes[0].primitives.size() == 2);
    for (const Primitive& p : scene.meshes[0].primitives) {
        // ATTRIBUTES: lossless; TRIANGLES and INDICES: the same triangles (INDICES in the same order).
        CHECK(p.positions == grid.positions);
        REQUIRE(p.normals.size() == grid.normals.size());
        float worst = 0;
        for (size_t i = 0; i < p.normals.size(); ++i)
            worst = std::max(worst, glm::length(p.normals[i] - grid.normals[i]));
        // 8-bit octahedral: within a couple of its steps of the unit normal it was made from.
        CHECK(worst < 0.03f);
    }
    CHECK(scene.meshes[0].primitives[0].indices == grid.triangles);
    CHECK(scene.meshes[0].primitives[1].indices == grid.triangles);
}

TEST_CASE("EXT_meshopt_compression data that does not decode, or cannot hold what its view claims, is an "
          "error naming the buffer view",
          "[gltf][meshopt][errors]") {
    test::TempDir dir("gltf-test");
    const Grid grid;
    using Json = nlohmann::json;
    auto extensionOf = [](Json& file, int view) -> Json& {
        return file["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
    };
    const std::pair<std::function<void(Json&)>, const char*> cases[] = {
        {[&](Json& f) { extensionOf(f, 0)["count"] = 1000; },
         "bufferView 0 EXT_meshopt_compression: 1000 elements"},
        {[&](Json& f) { extensionOf(f, 1)["mode"] = "STRIPS"; },
         "bufferView 1 EXT_meshopt_compression.mode is 'STRIPS'"},
        {[&](Json& f) { extensionOf(f, 2)["byteStride"] = 8; },
         "byteStride 8 of TRIANGLES is neither 2 nor 4"},
        {[&](Json& f) { extensionOf(f, 3)["filter"] = "OCTAHEDRAL"; }, "filters apply to ATTRIBUTES only"},
        {[&](Json& f) { extensionOf(f, 0)["byteLength"] = 1 << 20; }, "reach beyond buffer 0"},
        {[&](Json& f) { f["bufferViews"][3].erase("extensions"); }, "bufferView 3 lies in buffer 1"},
        {[&](Json& f) { extensionOf(f, 2)["byteLength"] = 4; },
         "bufferView 2 EXT_meshopt_compression: its 4 bytes do not decode"},
    };
    for (const auto& [edit, expected] : cases) {
        INFO(expected);
        const std::filesystem::path file = writeMeshoptFile(dir, grid, edit);
        const std::string message = test::gltfError(file);
        CHECK_THAT(message, Catch::Matchers::StartsWith(file.string() + ": "));
        CHECK_THAT(message, Catch::Matchers::Contains(expected));
    }
    // A corrupt stream: the vertex codec's header byte of the positions changed.
    const std::filesystem::path corrupt =
        writeMeshoptFile(dir, grid, {}, [](std::vector<unsigned char>& bytes) { bytes[0] ^= 0x5a; });
    CHECK_THAT(test::gltfError(corrupt),
               Catch::Matchers::Contains("bufferView 0 EXT_meshopt_compression: its"));
}
