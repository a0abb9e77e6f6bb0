// The JSON rewrite that lets tinygltf 2.7 parse KHR_draco_mesh_compression files
// (renderer/src/gltf_draco_json.cpp): only compressed primitives lose their indices, and a GLB keeps its
// binary chunk.
#include "gltf_draco_json.hpp"
#include "gltf_prechecks.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <nlohmann/json.hpp>

using namespace facet::renderer::detail;

TEST_CASE("the indices of Draco-compressed primitives, and only theirs, are taken out of the JSON",
          "[gltf][draco]") {
    const std::string json = R"({"asset": {"version": "2.0"}, "meshes": [
        {"primitives": [{"attributes": {"POSITION": 1}, "indices": 0},
                        {"attributes": {"POSITION": 3}, "indices": 2,
                         "extensions": {"KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}}}]},
        {"primitives": [{"attributes": {"POSITION": 5}, "indices": 4,
                         "extensions": {"KHR_draco_mesh_compression": {"bufferView": 1, "attributes": {"POSITION": 0}}}}]}]})";
    DetachedIndices detached;
    const std::optional<std::string> out = detachDracoIndices(json, detached);
    REQUIRE(out);
    CHECK(detached == DetachedIndices{{{0, 1}, 2}, {{1, 0}, 4}});
    const nlohmann::json parsed = nlohmann::json::parse(*out);
    CHECK(parsed["meshes"][0]["primitives"][0]["indices"] == 0);
    CHECK(!parsed["meshes"][0]["primitives"][1].contains("indices"));
    CHECK(!parsed["meshes"][1]["primitives"][0].contains("indices"));
    // Files without the extension, or whose JSON does not parse, are left to tinygltf as they are.
    DetachedIndices none;
    CHECK(!detachDracoIndices(R"({"asset": {"version": "2.0"}})", none));
    CHECK(!detachDracoIndices(R"({"KHR_draco_mesh_compression": [)", none));
    CHECK(none.empty());
}

TEST_CASE("a GLB's JSON chunk is replaced, padded, and its binary chunk kept", "[gltf][draco]") {
    auto word = [](std::vector<uint8_t>& out, uint32_t w) {
        const auto* p = reinterpret_cast<const uint8_t*>(&w);
        out.insert(out.end(), p, p + 4);
    };
    const std::string json = R"({"asset":{"version":"2.0"}})"; // 28 bytes
    std::vector<uint8_t> glb;
    word(glb, 0x46546C67), word(glb, 2), word(glb, uint32_t(12 + 8 + json.size() + 8 + 4));
    word(glb, uint32_t(json.size())), word(glb, 0x4E4F534A);
    glb.insert(glb.end(), json.begin(), json.end());
    word(glb, 4), word(glb, 0x004E4942), word(glb, 0xdeadbeef);
    REQUIRE(glbContainerProblem(glb).empty());
    const std::string longer = R"({"asset":{"version":"2.0","generator":"x"}})"; // 43 bytes: padded to 44
    const std::vector<uint8_t> out = withGlbJson(glb, longer);
    CHECK(glbContainerProblem(out).empty());
    CHECK(glbLength(out) == out.size());
    CHECK(glbJson(out).size() == 44);
    CHECK(glbJson(out).substr(0, longer.size()) == longer);
    uint32_t tail;
    std::memcpy(&tail, out.data() + out.size() - 4, 4);
    CHECK(tail == 0xdeadbeef);
}
