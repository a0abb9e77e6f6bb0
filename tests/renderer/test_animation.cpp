// glTF animation: import with its checks, and the Animator's interpolation against values worked out here
// from the specification's formulas, on small files each test writes itself.
#include "facet/error.hpp"
#include "facet/renderer/animator.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "gltf_test_files.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <iterator>
#include <limits>

using namespace facet;
using namespace facet::renderer;

namespace {

// Keyframe data, all floats, in one buffer: times at 0, values after them.
struct Keys {
    std::vector<float> floats;
    size_t add(std::initializer_list<float> values) {
        const size_t offset = floats.size() * sizeof(float);
        floats.insert(floats.end(), values);
        return offset;
    }
};

// A file with node 0 (a triangle mesh with two morph targets, so weights can be animated) and node 1 (no
// mesh); `animations` is the JSON array, its accessors numbered from 3 (0-2: the triangle and its targets)
// and listed in `accessors`, each pointing into buffer 1 at the given byte offset.
std::filesystem::path writeAnimated(const test::TempDir& dir, const std::string& name, const Keys& keys,
                                    const std::string& accessors, const std::string& animations,
                                    const std::string& nodeExtra = "") {
    const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    {
        std::ofstream out(dir.path / (name + "-mesh.bin"), std::ios::binary);
        out.write(reinterpret_cast<const char*>(triangle), sizeof triangle);
        std::ofstream k(dir.path / (name + "-keys.bin"), std::ios::binary);
        k.write(reinterpret_cast<const char*>(keys.floats.data()),
                std::streamsize(keys.floats.size() * sizeof(float)));
    }
    const std::string json = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": ")" + name +
                             R"(-mesh.bin", "byteLength": 36},
              {"uri": ")" + name +
                             R"(-keys.bin", "byteLength": )" +
                             std::to_string(keys.floats.size() * sizeof(float)) + R"(}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 1, "byteLength": )" +
                             std::to_string(keys.floats.size() * sizeof(float)) + R"(}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]})" +
                             accessors + R"(],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}, {"POSITION": 2}]}],
              "weights": [0.25, 0.5]}],
  "nodes": [{"mesh": 0)" + nodeExtra +
                             R"(}, {"name": "empty"}],
  "scenes": [{"nodes": [0, 1]}],
  "animations": )" + animations +
                             R"(
})";
    const std::filesystem::path file = dir.path / (name + ".gltf");
    std::ofstream(file) << json;
    return file;
}

// An accessor of `count` floats of `type` at byte `offset` of the keyframe buffer.
std::string accessor(size_t offset, size_t count, const std::string& type) {
    return R"(, {"bufferView": 1, "byteOffset": )" + std::to_string(offset) +
           R"(, "componentType": 5126, "count": )" + std::to_string(count) + R"(, "type": ")" + type +
           R"("})";
}

std::string oneChannel(const std::string& interpolation, const std::string& path, int node = 0) {
    return R"([{"samplers": [{"input": 3, "output": 4, "interpolation": ")" + interpolation +
           R"("}], "channels": [{"sampler": 0, "target": {"node": )" + std::to_string(node) +
           R"(, "path": ")" + path + R"("}}]}])";
}

// A translation sampler of keys at 1, 2 and 4 s.
Scene translated(const test::TempDir& dir, const std::string& interpolation) {
    Keys keys;
    const size_t times = keys.add({1, 2, 4});
    size_t values = 0;
    if (interpolation == "CUBICSPLINE")
        values = keys.add({0,  0, 0, /**/ 0, 0, 0, /**/ 1, 2, 0, //
                           -1, 0, 0, /**/ 2, 0, 0, /**/ 3, 0, 0, //
                           0,  1, 0, /**/ 4, 4, 4, /**/ 9, 9, 9});
    else
        values = keys.add({0, 0, 0, 2, 0, 0, 4, 4, 4});
    const std::string accessors =
        accessor(times, 3, "SCALAR") + accessor(values, interpolation == "CUBICSPLINE" ? 9 : 3, "VEC3");
    return loadGltf(
               writeAnimated(dir, interpolation, keys, accessors, oneChannel(interpolation, "translation")))
        .scene;
}

glm::vec3 translationAt(Scene& scene, float seconds) {
    Animator animator(scene);
    animator.apply(scene, 0, seconds);
    return scene.nodes[0].translation;
}

void checkNear(const glm::vec3& got, const glm::vec3& expected) {
    INFO("got (" << got.x << ", " << got.y << ", " << got.z << "), expected (" << expected.x << ", "
                 << expected.y << ", " << expected.z << ")");
    CHECK(glm::length(got - expected) < 1e-5f);
}

} // namespace

TEST_CASE("an animation's samplers, channels and duration are imported", "[gltf][animation]") {
    test::TempDir dir("animation");
    const Scene scene = translated(dir, "LINEAR");
    REQUIRE(scene.animations.size() == 1);
    const Animation& a = scene.animations[0];
    CHECK(a.duration == 4.0f);
    REQUIRE(a.channels.size() == 1);
    CHECK(a.channels[0].node == 0);
    CHECK(a.channels[0].property == AnimatedProperty::Translation);
    CHECK(a.samplers[0].times == std::vector<float>{1, 2, 4});
    CHECK(a.samplers[0].components == 3);
    // Mesh weights are the node's defaults.
    CHECK(scene.nodes[0].weights == std::vector<float>{0.25f, 0.5f});
    CHECK(scene.nodes[1].weights.empty());
}

TEST_CASE("STEP holds each key until the next, and times outside the keys clamp to the ends", "[animation]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "STEP");
    checkNear(translationAt(scene, 0.0f), {0, 0, 0});
    checkNear(translationAt(scene, 1.99f), {0, 0, 0});
    checkNear(translationAt(scene, 2.0f), {2, 0, 0});
    checkNear(translationAt(scene, 3.9f), {2, 0, 0});
    checkNear(translationAt(scene, 4.0f), {4, 4, 4});
    checkNear(translationAt(scene, 100.0f), {4, 4, 4});
}

TEST_CASE("LINEAR interpolates within each key interval", "[animation]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "LINEAR");
    checkNear(translationAt(scene, 1.5f), {1, 0, 0});
    // A quarter of the way from 2 s to 4 s: (2,0,0) + 0.25 * ((4,4,4) - (2,0,0)).
    checkNear(translationAt(scene, 2.5f), {2.5f, 1, 1});
    checkNear(translationAt(scene, -3.0f), {0, 0, 0});
}

TEST_CASE("CUBICSPLINE follows the Hermite formula with tangents scaled by the key interval", "[animation]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "CUBICSPLINE");
    // Keys (in-tangent, value, out-tangent): 1 s (0, 0, (1,2,0)); 2 s ((-1,0,0), (2,0,0), (3,0,0));
    // 4 s ((0,1,0), (4,4,4), (9,9,9)). At 3 s: s = 0.5 in [2, 4], interval 2:
    //   p = (2s^3 - 3s^2 + 1) p0 + (s^3 - 2s^2 + s) 2 b0 + (-2s^3 + 3s^2) p1 + (s^3 - s^2) 2 a1
    //     = 0.5 (2,0,0) + 0.125 (6,0,0) + 0.5 (4,4,4) - 0.125 (0,2,0) = (3.75, 1.75, 2).
    checkNear(translationAt(scene, 3.0f), {3.75f, 1.75f, 2.0f});
    // At 1.5 s: s = 0.5 in [1, 2], interval 1: 0.125 (1,2,0) + 0.5 (2,0,0) - 0.125 (-1,0,0) = (1.25, 0.25,
    // 0).
    checkNear(translationAt(scene, 1.5f), {1.25f, 0.25f, 0.0f});
    // On the keys and beyond them: the values, never a tangent.
    checkNear(translationAt(scene, 2.0f), {2, 0, 0});
    checkNear(translationAt(scene, 0.5f), {0, 0, 0});
    checkNear(translationAt(scene, 5.0f), {4, 4, 4});
}

TEST_CASE("LINEAR rotation is spherical along the shorter arc", "[animation]") {
    test::TempDir dir("animation");
    const float h = std::sqrt(0.5f);
    Keys keys;
    const size_t times = keys.add({0, 1});
    // Identity, then 90 degrees about +Z written with a negative w (the same rotation as its negation).
    const size_t values = keys.add({0, 0, 0, 1, 0, 0, -h, -h});
    Scene scene = loadGltf(writeAnimated(dir, "rotation", keys,
                                         accessor(times, 2, "SCALAR") + accessor(values, 2, "VEC4"),
                                         oneChannel("LINEAR", "rotation")))
                      .scene;
    Animator animator(scene);
    animator.apply(scene, 0, 0.5f);
    // Halfway: 45 degrees about +Z (sign free), not the normalised chord through the longer arc.
    const glm::quat q = scene.nodes[0].rotation;
    const glm::quat expected(std::cos(glm::radians(22.5f)), 0, 0, std::sin(glm::radians(22.5f)));
    CHECK(std::abs(glm::dot(q, expected)) == Approx(1.0f).margin(1e-6));
    CHECK(glm::length(q) == Approx(1.0f).margin(1e-6));
    // A third of the way: 30 degrees (slerp's constant angular speed; a normalised lerp gives 26.6).
    animator.apply(scene, 0, 1.0f / 3.0f);
    const float angle = 2.0f * std::acos(std::abs(scene.nodes[0].rotation.w));
    CHECK(glm::degrees(angle) == Approx(30.0f).margin(1e-3));
}

TEST_CASE("morph weights are animated, one value per target a key", "[animation]") {
    test::TempDir dir("animation");
    Keys keys;
    const size_t times = keys.add({0, 2});
    const size_t values = keys.add({1, 0, 0, 1});
    Scene scene = loadGltf(writeAnimated(dir, "weights", keys,
                                         accessor(times, 2, "SCALAR") + accessor(values, 4, "SCALAR"),
                                         oneChannel("LINEAR", "weights")))
                      .scene;
    Animator animator(scene);
    animator.apply(scene, 0, 0.5f);
    CHECK(scene.nodes[0].weights == std::vector<float>{0.75f, 0.25f});
}

TEST_CASE("playing forward, backward and jumping gives what a fresh Animator gives", "[animation]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "LINEAR");
    Scene fresh = scene;
    Animator played(scene);
    for (float t : {0.0f, 1.1f, 1.2f, 2.5f, 3.9f, 1.3f, 3.0f, 1.01f, 4.5f, 2.0f}) {
        INFO(t);
        played.apply(scene, 0, t);
        checkNear(scene.nodes[0].translation, translationAt(fresh, t));
    }
}

TEST_CASE("applying an animation touches the scene, so that world transforms follow", "[animation]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "LINEAR");
    Animator animator(scene);
    const uint64_t revision = scene.revision();
    animator.apply(scene, 0, 4.0f);
    CHECK(scene.revision() > revision);
    CHECK(glm::vec3(scene.world(0)[3]) == glm::vec3(4, 4, 4));
    // applyAll wraps each animation by its duration: 5 s into a 4 s animation is 1 s into it.
    animator.applyAll(scene, 5.0f);
    checkNear(scene.nodes[0].translation, {0, 0, 0});
}

TEST_CASE("malformed animations are errors that name the file, the animation and the problem",
          "[gltf][animation][errors]") {
    test::TempDir dir("animation");
    struct Case {
        const char* name;
        std::initializer_list<float> times, values;
        std::string interpolation, path, problem, nodeExtra;
        int node = 0;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Case cases[] = {
        {"unordered",
         {0, 2, 1},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "LINEAR",
         "translation",
         "animation 0 sampler 0: keyframe times decrease (key 2 at 1.000000 s follows 2.000000 s)"},
        {"nan-time",
         {0, nan, 2},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "LINEAR",
         "scale",
         "input: contains NaN or infinity"},
        {"nan-value",
         {0, 1, 2},
         {0, 0, 0, nan, 1, 1, 2, 2, 2},
         "LINEAR",
         "scale",
         "output: contains NaN or infinity"},
        {"short",
         {0, 1, 2},
         {0, 0, 0, 1, 1, 1},
         "LINEAR",
         "translation",
         "has 2 output values for 3 keyframes"},
        {"cubic-short",
         {0, 1, 2},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "CUBICSPLINE",
         "translation",
         "has 3 output values for 3 keyframes (CUBICSPLINE needs three a key)"},
        {"cubic-single",
         {0},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "CUBICSPLINE",
         "translation",
         "CUBICSPLINE needs at least two keyframes"},
        {"interpolation",
         {0, 1, 2},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "SMOOTH",
         "translation",
         "unknown interpolation 'SMOOTH'"},
        {"path",
         {0, 1, 2},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "LINEAR",
         "colour",
         "animates 'colour', which is not a node property"},
        {"no-targets", {0, 1, 2}, {0, 1, 2}, "LINEAR", "weights", "whose mesh has no morph targets", "", 1},
        {"weights-count",
         {0, 1},
         {0, 1, 1},
         "LINEAR",
         "weights",
         "has 1 output values for 2 keyframes of 2 morph targets"},
        {"matrix",
         {0, 1, 2},
         {0, 0, 0, 1, 1, 1, 2, 2, 2},
         "LINEAR",
         "translation",
         "which has a matrix",
         R"(, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1])"},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        Keys keys;
        const size_t times = keys.add(c.times);
        const size_t values = keys.add(c.values);
        const size_t components = c.path == "weights" ? 1 : 3;
        const std::string accessors =
            accessor(times, c.times.size(), "SCALAR") +
            accessor(values, c.values.size() / components, components == 1 ? "SCALAR" : "VEC3");
        const std::filesystem::path file = writeAnimated(
            dir, c.name, keys, accessors, oneChannel(c.interpolation, c.path, c.node), c.nodeExtra);
        const std::string message = test::gltfError(file);
        INFO(message);
        CHECK(message.rfind(file.string() + ": ", 0) == 0);
        CHECK(message.find(c.problem) != std::string::npos);
    }
}

TEST_CASE("a repeated keyframe time is a jump, with a warning", "[gltf][animation]") {
    test::TempDir dir("animation");
    Keys keys;
    const size_t times = keys.add({0, 1, 1, 2});
    const size_t values = keys.add({0, 0, 0, 1, 1, 1, 5, 5, 5, 6, 6, 6});
    const GltfLoadResult r =
        loadGltf(writeAnimated(dir, "jump", keys, accessor(times, 4, "SCALAR") + accessor(values, 4, "VEC3"),
                               oneChannel("LINEAR", "translation")));
    REQUIRE(r.warnings.size() == 1);
    CHECK(
        r.warnings[0].find("animation 0 sampler 0: 1 keyframe time(s) repeat the one before; the value jumps "
                           "there") != std::string::npos);
    Scene scene = r.scene;
    checkNear(translationAt(scene, 0.5f), {0.5f, 0.5f, 0.5f});
    checkNear(translationAt(scene, 0.999f), {0.999f, 0.999f, 0.999f});
    checkNear(translationAt(scene, 1.0f), {5, 5, 5});
    checkNear(translationAt(scene, 1.5f), {5.5f, 5.5f, 5.5f});
}

TEST_CASE(
    "times that are not floats, a sampler shared by values of two sizes and wrong default weights are errors",
    "[gltf][animation][errors]") {
    test::TempDir dir("animation");
    Keys keys;
    const size_t times = keys.add({0, 1});
    const size_t values = keys.add({0, 0, 0, 1, 1, 1});
    const std::string accessors = accessor(times, 2, "SCALAR") + accessor(values, 2, "VEC3");
    std::string integerTimes = accessors;
    integerTimes.replace(integerTimes.find("5126"), 4, "5125");
    const std::filesystem::path integers =
        writeAnimated(dir, "integer-times", keys, integerTimes, oneChannel("LINEAR", "translation"));
    CHECK(test::gltfError(integers) ==
          integers.string() + ": animation 0 sampler 0: keyframe times must be floats");
    const std::string shared = R"([{"samplers": [{"input": 3, "output": 4}],
      "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                   {"sampler": 0, "target": {"node": 1, "path": "rotation"}}]}])";
    const std::filesystem::path twoSizes = writeAnimated(dir, "two-sizes", keys, accessors, shared);
    CHECK(test::gltfError(twoSizes).find(
              "animation 0 channel 1 uses sampler 0 for rotation, and another channel uses it "
              "for values of another size") != std::string::npos);
    const std::filesystem::path weights = writeAnimated(
        dir, "weights", keys, accessors, oneChannel("LINEAR", "translation"), R"(, "weights": [1])");
    CHECK(test::gltfError(weights) == weights.string() + ": node 0 has 1 morph weights for 2 morph targets");
}

TEST_CASE("a channel whose target names no node is ignored, as the specification says", "[gltf][animation]") {
    test::TempDir dir("animation");
    Keys keys;
    const size_t times = keys.add({0, 1});
    const size_t values = keys.add({0, 0, 0, 1, 1, 1});
    const std::string accessors = accessor(times, 2, "SCALAR") + accessor(values, 2, "VEC3");
    const std::string targetless = R"([{"samplers": [{"input": 3, "output": 4}],
      "channels": [{"sampler": 0, "target": {"path": "translation"}},
                   {"sampler": 0, "target": {"node": 1, "path": "translation"}}]}])";
    const Scene scene = loadGltf(writeAnimated(dir, "targetless", keys, accessors, targetless)).scene;
    REQUIRE(scene.animations.size() == 1);
    REQUIRE(scene.animations[0].channels.size() == 1);
    CHECK(scene.animations[0].channels[0].node == 1);
    const std::string noTarget =
        R"([{"samplers": [{"input": 3, "output": 4}], "channels": [{"sampler": 0}]}])";
    const std::filesystem::path file = writeAnimated(dir, "no-target", keys, accessors, noTarget);
    CHECK(test::gltfError(file) == file.string() + ": animation 0 channel 0 has no target");
}

TEST_CASE("morph targets are imported, and the bounds follow their weights", "[gltf][animation][morph]") {
    test::TempDir dir("animation");
    Scene scene = translated(dir, "LINEAR");
    const Primitive& p = scene.meshes[0].primitives[0];
    REQUIRE(p.targets.size() == 2);
    CHECK(p.targets[1].positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    CHECK(p.targets[1].normals.empty());
    CHECK(p.targets[0].positionBounds.max == glm::vec3(1, 1, 0));
    // The mesh's default weights (0.25, 0.5): (1, 1, 0) + 0.75 (1, 1, 0).
    scene.nodes[0].translation = {};
    scene.touch();
    CHECK(scene.worldBounds().max == glm::vec3(1.75f, 1.75f, 0));
    // A negative weight pulls the bounds the other way.
    scene.nodes[0].weights = {-1.0f, 0.0f};
    scene.touch();
    CHECK(scene.worldBounds().min == glm::vec3(-1, -1, 0));
    CHECK(scene.worldBounds().max == glm::vec3(1, 1, 0));
}

TEST_CASE("a morph target of the wrong size is an error naming the primitive and target",
          "[gltf][animation][morph][errors]") {
    test::TempDir dir("animation");
    Keys keys;
    const size_t times = keys.add({0, 1});
    const size_t values = keys.add({0, 0, 0, 1, 1, 1});
    const std::filesystem::path file =
        writeAnimated(dir, "short-target", keys, accessor(times, 2, "SCALAR") + accessor(values, 2, "VEC3"),
                      oneChannel("LINEAR", "translation"));
    std::string json;
    {
        std::ifstream in(file);
        json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string targets = R"("targets": [{"POSITION": 1}, {"POSITION": 2}])";
    REQUIRE(json.find(targets) != std::string::npos);
    json.replace(json.find(targets), targets.size(), R"("targets": [{"POSITION": 1}, {"POSITION": 4}])");
    std::ofstream(file) << json;
    CHECK(test::gltfError(file) ==
          file.string() + ": mesh 0 primitive 0 morph target 1 POSITION has 2 displacements for 3 vertices");
}
