// glTF skins: import with its checks, joint matrices and the bounds of a skinned instance, on small files
// each test writes itself.
#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "gltf_test_files.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

struct SkinFile {
    std::vector<float> weights = {1, 0, 0, 0, 0.5f, 0.25f, 0, 0, 0, 1, 0, 0};
    std::vector<uint8_t> joints = {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
    int jointsType = 5121;            // unsigned byte
    std::string weightsAccessor = ""; // replaces the WEIGHTS_0 accessor's JSON when set
    int inverseBindCount = 2;
    std::string attributes = R"("POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2)";
};

// Node 0 draws a three-vertex mesh with skin 0, whose joints are nodes 1 (at the origin) and 2 (at x = 1, its
// inverse bind matrix translating by -1 along x).
std::filesystem::path writeSkinned(const test::TempDir& dir, const std::string& name, const SkinFile& f) {
    test::Bytes b;
    const size_t positions = b.data.size();
    for (float c : std::initializer_list<float>{0, 0, 0, 1, 0, 0, 2, 0, 0}) b.put(c);
    const size_t joints = b.data.size();
    for (uint8_t j : f.joints) b.put(j);
    while (b.data.size() % 4) b.put(uint8_t(0));
    const size_t weights = b.data.size();
    for (float w : f.weights) b.put(w);
    const size_t inverseBind = b.data.size();
    for (float m : std::initializer_list<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1, //
                                                1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1})
        b.put(m);
    {
        std::ofstream out(dir.path / (name + ".bin"), std::ios::binary);
        out.write(reinterpret_cast<const char*>(b.data.data()), std::streamsize(b.data.size()));
    }
    auto view = [&](size_t offset, size_t length) {
        return R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) + R"(, "byteLength": )" +
               std::to_string(length) + "}";
    };
    const std::string weightsAccessor =
        f.weightsAccessor.empty() ? R"({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"})"
                                  : f.weightsAccessor;
    const std::string json = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": ")" + name +
                             R"(.bin", "byteLength": )" + std::to_string(b.data.size()) + R"(}],
  "bufferViews": [)" + view(positions, 36) +
                             ", " + view(joints, f.joints.size()) + ", " +
                             view(weights, f.weights.size() * 4) + ", " + view(inverseBind, 128) + R"(],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [2,0,0]},
    {"bufferView": 1, "componentType": )" +
                             std::to_string(f.jointsType) + R"(, "count": 3, "type": "VEC4"},
    )" + weightsAccessor + R"(,
    {"bufferView": 3, "componentType": 5126, "count": )" +
                             std::to_string(f.inverseBindCount) + R"(, "type": "MAT4"}],
  "meshes": [{"primitives": [{"attributes": {)" +
                             f.attributes + R"(}}]}],
  "skins": [{"joints": [1, 2], "inverseBindMatrices": 3}],
  "nodes": [{"mesh": 0, "skin": 0}, {"children": [2]}, {"translation": [1, 0, 0]}],
  "scenes": [{"nodes": [0, 1]}]
})";
    const std::filesystem::path file = dir.path / (name + ".gltf");
    std::ofstream(file) << json;
    return file;
}

} // namespace

TEST_CASE("a skin's joints, inverse bind matrices and normalised weights are imported", "[gltf][skin]") {
    test::TempDir dir("skin");
    const GltfLoadResult r = loadGltf(writeSkinned(dir, "skinned", {}));
    CHECK(r.warnings.empty());
    const Scene& scene = r.scene;
    REQUIRE(scene.skins.size() == 1);
    CHECK(scene.skins[0].joints == std::vector<int>{1, 2});
    CHECK(scene.skins[0].inverseBindMatrices[1] == glm::translate(glm::mat4(1.0f), glm::vec3(-1, 0, 0)));
    CHECK(scene.nodes[0].skin == 0);
    const Primitive& p = scene.meshes[0].primitives[0];
    REQUIRE(p.joints0.size() == 3);
    CHECK(p.joints0[1] == glm::uvec4(0, 1, 0, 0));
    // (0.5, 0.25) sums to 0.75: normalised to (2/3, 1/3).
    CHECK(p.weights0[1].x == Approx(2.0f / 3.0f));
    CHECK(p.weights0[1].y == Approx(1.0f / 3.0f));
    CHECK(p.joints1.empty());
}

TEST_CASE("joint matrices follow the joints, and a skinned instance's bounds follow them too",
          "[gltf][skin]") {
    test::TempDir dir("skin");
    Scene scene = loadGltf(writeSkinned(dir, "skinned", {})).scene;
    std::vector<glm::mat4> joints;
    scene.jointMatrices(0, joints);
    // In the bind pose every joint matrix is the identity: the mesh's bind space is the world.
    REQUIRE(joints.size() == 2);
    CHECK(joints[0] == glm::mat4(1.0f));
    CHECK(joints[1] == glm::mat4(1.0f));
    CHECK(scene.worldBounds().max == glm::vec3(2, 0, 0));
    // Joint 1 (node 2) moves up by 3: vertex 2 follows it alone, to (2, 3, 0); the skinned node's own
    // transform does not count.
    scene.nodes[2].translation = {1, 3, 0};
    scene.nodes[0].translation = {100, 0, 0};
    scene.touch();
    scene.jointMatrices(0, joints);
    CHECK(glm::vec3(joints[1] * glm::vec4(2, 0, 0, 1)) == glm::vec3(2, 3, 0));
    const Bounds bounds = scene.worldBounds();
    CHECK(bounds.max.y >= 3.0f);
    CHECK(bounds.max.x < 100.0f);
}

TEST_CASE("weights summing to zero follow the first joint, with a warning", "[gltf][skin]") {
    test::TempDir dir("skin");
    SkinFile f;
    f.weights = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0};
    const GltfLoadResult r = loadGltf(writeSkinned(dir, "unweighted", f));
    REQUIRE(r.warnings.size() == 1);
    CHECK(r.warnings[0].find(
              "mesh 0 primitive 0: 2 vertices have joint weights summing to zero; each follows its "
              "first joint") != std::string::npos);
    CHECK(r.scene.meshes[0].primitives[0].weights0[0] == glm::vec4(1, 0, 0, 0));
}

TEST_CASE("malformed skins are errors that name the file, the object and the problem",
          "[gltf][skin][errors]") {
    test::TempDir dir("skin");
    struct Case {
        const char* name;
        SkinFile file;
        const char* problem;
    };
    std::vector<Case> cases;
    {
        SkinFile f;
        f.joints[5] = 7;
        cases.push_back({"joint-range", f,
                         "node 0 (skin 0, 2 joints) draws mesh 0 primitive 0, whose vertex 1 names joint 7"});
    }
    {
        SkinFile f;
        f.inverseBindCount = 1;
        cases.push_back({"short-matrices", f, "skin 0 has 1 inverse bind matrices for 2 joints"});
    }
    {
        SkinFile f;
        f.attributes = R"("POSITION": 0, "JOINTS_0": 1)";
        cases.push_back({"no-weights", f, "mesh 0 primitive 0 has JOINTS_0 without WEIGHTS_0"});
    }
    {
        SkinFile f;
        f.weights[4] = -0.5f;
        cases.push_back({"negative", f, "WEIGHTS_0: vertex 1 has a negative weight"});
    }
    {
        SkinFile f;
        f.weightsAccessor = R"({"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"})";
        cases.push_back({"integer-weights", f, "WEIGHTS_0 must be floats or normalised integers"});
    }
    {
        SkinFile f;
        f.weights[5] = std::numeric_limits<float>::quiet_NaN();
        cases.push_back({"nan-weight", f, "WEIGHTS_0: contains NaN or infinity"});
    }
    for (const Case& c : cases) {
        INFO(c.name);
        const std::filesystem::path file = writeSkinned(dir, c.name, c.file);
        const std::string message = test::gltfError(file);
        INFO(message);
        CHECK(message.rfind(file.string() + ": ", 0) == 0);
        CHECK(message.find(c.problem) != std::string::npos);
    }
}
