// The shared animated models played by the Animator, checked against values worked out here: by hand where
// the keyframes make that easy, otherwise from keyframes this file reads itself (JSON and binary buffer,
// without the importer) through the specification's formulas.
#include "facet/renderer/animator.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "shared_assets.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <iterator>
#include <nlohmann/json.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

std::filesystem::path model(const std::string& entry) {
    return test::sharedAssets() / "gltf" / entry;
}

// Tightly packed float accessors of a .gltf with external buffers: all these models' keyframes are.
class RawGltf {
public:
    explicit RawGltf(const std::filesystem::path& file)
        : json_(nlohmann::json::parse(std::ifstream(file))), folder_(file.parent_path()) {}

    const nlohmann::json& json() const { return json_; }

    std::vector<float> floats(int accessor) const {
        const nlohmann::json& a = json_["accessors"][size_t(accessor)];
        REQUIRE(a["componentType"] == 5126);
        const nlohmann::json& view = json_["bufferViews"][a["bufferView"].get<size_t>()];
        REQUIRE(!view.contains("byteStride"));
        const std::string uri = json_["buffers"][view["buffer"].get<size_t>()]["uri"];
        std::ifstream in(folder_ / uri, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::map<std::string, size_t> widths = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
        const size_t count = a["count"].get<size_t>() * widths.at(a["type"]);
        const size_t offset = view.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
        REQUIRE(offset + count * sizeof(float) <= bytes.size());
        std::vector<float> out(count);
        std::memcpy(out.data(), bytes.data() + offset, count * sizeof(float));
        return out;
    }

private:
    nlohmann::json json_;
    std::filesystem::path folder_;
};

// The specification's interpolations, written out for n components of key arrays read above.
std::vector<float> expected(const std::string& interpolation, const std::vector<float>& times,
                            const std::vector<float>& values, size_t n, float t, bool rotation) {
    const bool cubic = interpolation == "CUBICSPLINE";
    auto value = [&](size_t key, size_t part) {
        const size_t at = (cubic ? key * 3 + part : key) * n;
        return std::vector<float>(values.begin() + std::ptrdiff_t(at),
                                  values.begin() + std::ptrdiff_t(at + n));
    };
    if (t <= times.front()) return value(0, 1);
    if (t >= times.back()) return value(times.size() - 1, 1);
    size_t k = 0;
    while (times[k + 1] <= t) ++k;
    if (interpolation == "STEP") return value(k, 1);
    const float dt = times[k + 1] - times[k], s = (t - times[k]) / dt;
    std::vector<float> out(n);
    if (interpolation == "LINEAR" && rotation) {
        const std::vector<float> a = value(k, 1), b = value(k + 1, 1);
        const glm::quat q =
            glm::slerp(glm::quat(a[3], a[0], a[1], a[2]), glm::quat(b[3], b[0], b[1], b[2]), s);
        return {q.x, q.y, q.z, q.w};
    }
    for (size_t c = 0; c < n; ++c) {
        if (interpolation == "LINEAR") {
            out[c] = value(k, 1)[c] + s * (value(k + 1, 1)[c] - value(k, 1)[c]);
        } else {
            const float p0 = value(k, 1)[c], m0 = dt * value(k, 2)[c];
            const float p1 = value(k + 1, 1)[c], m1 = dt * value(k + 1, 0)[c];
            out[c] = (2 * s * s * s - 3 * s * s + 1) * p0 + (s * s * s - 2 * s * s + s) * m0 +
                     (-2 * s * s * s + 3 * s * s) * p1 + (s * s * s - s * s) * m1;
        }
    }
    if (rotation) {
        float length = 0;
        for (float v : out) length += v * v;
        for (float& v : out) v /= std::sqrt(length);
    }
    return out;
}

} // namespace

TEST_CASE("AnimatedTriangle turns once about +Z a second", "[assets][animation]") {
    Scene scene = loadGltf(model("AnimatedTriangle/glTF/AnimatedTriangle.gltf")).scene;
    REQUIRE(scene.animations.size() == 1);
    Animator animator(scene);
    // Its keys are 0, 90, 180, 270 and 360 degrees at 0, 0.25, 0.5, 0.75 and 1 s: slerp turns at constant
    // speed.
    for (float t : {0.0f, 0.1f, 0.125f, 0.3f, 0.5f, 0.625f, 0.9f, 1.0f}) {
        INFO("t = " << t);
        animator.apply(scene, 0, t);
        const glm::vec3 x = scene.nodes[0].rotation * glm::vec3(1, 0, 0);
        const float angle = glm::radians(360.0f * t);
        CHECK(x.x == Approx(std::cos(angle)).margin(2e-3));
        CHECK(x.y == Approx(std::sin(angle)).margin(2e-3));
        CHECK(x.z == Approx(0.0f).margin(1e-6));
    }
}

TEST_CASE("InterpolationTest's STEP, LINEAR and CUBICSPLINE channels match the specification's formulas",
          "[assets][animation]") {
    const std::filesystem::path file = model("InterpolationTest/glTF/InterpolationTest.gltf");
    const RawGltf raw(file);
    Scene scene = loadGltf(file).scene;
    const nlohmann::json& animations = raw.json()["animations"];
    REQUIRE(scene.animations.size() == animations.size());
    Animator animator(scene);
    size_t checked = 0;
    for (size_t a = 0; a < animations.size(); ++a) {
        const nlohmann::json& channel = animations[a]["channels"][0];
        const nlohmann::json& sampler = animations[a]["samplers"][channel["sampler"].get<size_t>()];
        const std::string path = channel["target"]["path"],
                          interpolation = sampler.value("interpolation", "LINEAR");
        const size_t node = channel["target"]["node"];
        const std::vector<float> times = raw.floats(sampler["input"]), values = raw.floats(sampler["output"]);
        const size_t n = path == "rotation" ? 4 : 3;
        for (float t = -0.5f; t < times.back() + 0.5f; t += 0.0625f * 1.37f) {
            INFO(animations[a].value("name", "") << " at t = " << t);
            animator.apply(scene, a, t);
            const std::vector<float> want = expected(interpolation, times, values, n, t, path == "rotation");
            const Node& target = scene.nodes[node];
            if (path == "rotation") {
                const glm::quat got = target.rotation;
                CHECK(std::abs(glm::dot(got, glm::quat(want[3], want[0], want[1], want[2]))) ==
                      Approx(1.0f).margin(1e-5));
            } else {
                const glm::vec3 got = path == "translation" ? target.translation : target.scale;
                for (size_t c = 0; c < 3; ++c) CHECK(got[int(c)] == Approx(want[c]).margin(1e-5));
            }
            ++checked;
        }
    }
    CHECK(checked > 9 * 20);
}

TEST_CASE("BoxAnimated's two channels, with keys that start after zero, hold their ends",
          "[assets][animation]") {
    Scene scene = loadGltf(model("BoxAnimated/glTF/BoxAnimated.gltf")).scene;
    REQUIRE(scene.animations.size() == 1);
    const Animation& a = scene.animations[0];
    CHECK(a.duration == Approx(3.708329916f));
    Animator animator(scene);
    // The rotation's keys are at 1.25 and 2.5 s: before the first, node 2 holds the first key.
    animator.apply(scene, 0, 0.5f);
    const glm::quat first = scene.nodes[2].rotation;
    animator.apply(scene, 0, 1.25f);
    CHECK(std::abs(glm::dot(first, scene.nodes[2].rotation)) == Approx(1.0f).margin(1e-6));
    // The translation's last key: node 0 at y = 0 after it, with the scene's world transform following.
    animator.apply(scene, 0, 10.0f);
    CHECK(scene.nodes[0].translation.y == Approx(0.0f).margin(1e-6));
    CHECK(scene.world(0)[3].y == Approx(0.0f).margin(1e-6));
}

TEST_CASE("SimpleSkin's joint matrices bend its upper half about the second joint", "[assets][skin]") {
    Scene scene = loadGltf(model("SimpleSkin/glTF/SimpleSkin.gltf")).scene;
    REQUIRE(scene.skins.size() == 1);
    REQUIRE(scene.skins[0].joints == std::vector<int>{1, 2});
    // Node 2, the second joint, sits at y = 1; turned 90 degrees about +Z, it takes the top corner (0.5, 2)
    // to
    // (-1, 1.5) by hand: (0.5, 1) from the joint, turned, is (-1, 0.5).
    scene.nodes[2].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    scene.touch();
    std::vector<glm::mat4> joints;
    scene.jointMatrices(0, joints);
    const glm::vec3 corner = glm::vec3(joints[1] * glm::vec4(0.5f, 2.0f, 0.0f, 1.0f));
    CHECK(glm::length(corner - glm::vec3(-1.0f, 1.5f, 0.0f)) < 1e-5f);
    // Every skinned vertex, weighted here from the imported joints and weights, lies within the scene's
    // bounds.
    const Primitive& p = scene.meshes[0].primitives[0];
    const Bounds bounds = scene.worldBounds();
    for (size_t v = 0; v < p.positions.size(); ++v) {
        glm::vec4 skinned(0.0f);
        for (int c = 0; c < 4; ++c)
            skinned += p.weights0[v][c] * (joints[p.joints0[v][c]] * glm::vec4(p.positions[v], 1.0f));
        INFO("vertex " << v);
        for (int c = 0; c < 3; ++c) {
            CHECK(skinned[c] >= bounds.min[c] - 1e-5f);
            CHECK(skinned[c] <= bounds.max[c] + 1e-5f);
        }
    }
    CHECK(bounds.min.x <= -1.0f + 1e-5f);
}

TEST_CASE("SimpleMorph's two targets are imported and its animation drives their weights",
          "[assets][morph]") {
    Scene scene = loadGltf(model("SimpleMorph/glTF/SimpleMorph.gltf")).scene;
    const Primitive& p = scene.meshes.at(0).primitives.at(0);
    REQUIRE(p.targets.size() == 2);
    for (const MorphTarget& t : p.targets) CHECK(t.positions.size() == p.positions.size());
    const int node = [&] {
        for (size_t n = 0; n < scene.nodes.size(); ++n)
            if (scene.nodes[n].mesh == 0) return int(n);
        return -1;
    }();
    REQUIRE(node >= 0);
    REQUIRE(scene.nodes[size_t(node)].weights.size() == 2);
    REQUIRE(scene.animations.size() == 1);
    Animator animator(scene);
    const Bounds rest = scene.worldBounds();
    // Somewhere along the animation a target is fully on: the bounds grow by its displacement then.
    bool grew = false;
    for (float t = 0; t <= scene.animations[0].duration; t += 0.1f) {
        animator.apply(scene, 0, t);
        const Bounds b = scene.worldBounds();
        grew = grew || glm::length(b.extent() - rest.extent()) > 0.1f;
    }
    CHECK(grew);
}
