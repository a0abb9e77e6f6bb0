// Skinning and morph targets on the GPU (renderer/src/mesh_deformer.cpp, shaders/deform_vertices.glsl)
// against the same vertices deformed here in double, from the glTF definitions: morph in bind space by the
// weighted displacements, then move by the weighted joint matrices, normals by their inverse transpose.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "mesh_deformer.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

using namespace facet;
using namespace facet::renderer;

namespace {

constexpr uint32_t kVertices = 300, kTargets = 10, kJoints = 3;

Device makeDevice(Backend backend) {
    DeviceDesc d = test::testDeviceDesc();
    d.backend = backend;
    return Device::create(d);
}

std::filesystem::path shaderDir() {
    return std::filesystem::path(FACET_SOURCE_DIR) / "shaders";
}

// A primitive with random vertices, both joint sets (weights normalised over them) and kTargets targets, the
// last of which displaces positions only.
Primitive deformable(std::mt19937& random) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    auto vec3 = [&] { return glm::vec3(u(random), u(random), u(random)); };
    Primitive p;
    for (uint32_t v = 0; v < kVertices; ++v) {
        p.positions.push_back(vec3());
        p.normals.push_back(glm::normalize(vec3() + glm::vec3(0, 0, 2)));
        p.tangents.push_back(glm::vec4(glm::normalize(vec3() + glm::vec3(2, 0, 0)), v % 2 ? 1.0f : -1.0f));
        p.joints0.push_back(
            glm::uvec4(random() % kJoints, random() % kJoints, random() % kJoints, v % kJoints));
        p.joints1.push_back(glm::uvec4(random() % kJoints, 0, 1, 2));
        glm::vec4 w0(u(random) + 1, u(random) + 1, u(random) + 1, u(random) + 1), w1(u(random) + 1, 0, 0, 0);
        const float sum = w0.x + w0.y + w0.z + w0.w + w1.x;
        p.weights0.push_back(w0 / sum);
        p.weights1.push_back(w1 / sum);
        p.indices.push_back(v);
        p.bounds.add(p.positions.back());
    }
    for (uint32_t t = 0; t < kTargets; ++t) {
        MorphTarget target;
        for (uint32_t v = 0; v < kVertices; ++v) {
            target.positions.push_back(0.3f * vec3());
            if (t + 1 < kTargets) target.normals.push_back(0.3f * vec3());
            if (t + 1 < kTargets) target.tangents.push_back(0.3f * vec3());
            target.positionBounds.add(target.positions.back());
        }
        p.targets.push_back(std::move(target));
    }
    return p;
}

// Node 0 skinned (joints 1, 2, 3: a chain), node 4 the same mesh morphed only (no skin), node 5 a plain
// sphere.
Scene deformableScene(std::mt19937& random) {
    Scene s;
    s.meshes.push_back({"deformable", {deformable(random)}});
    s.meshes.push_back({"sphere", {makeSphere(0.5f, 8, 4)}});
    s.nodes.resize(6);
    s.nodes[0].mesh = 0;
    s.nodes[0].skin = 0;
    s.nodes[0].translation = {5, 5, 5}; // not used: the joints place a skinned mesh
    s.nodes[1].children = {2};
    s.nodes[2].parent = 1;
    s.nodes[2].children = {3};
    s.nodes[3].parent = 2;
    s.nodes[1].translation = {0.5f, 0, 0};
    s.nodes[2].rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 1, 0)));
    s.nodes[2].translation = {0, 1, 0};
    s.nodes[3].scale = {1.5f, 0.7f, 1.0f}; // non-uniform: normals need the inverse transpose
    s.nodes[3].translation = {0, 1, 0};
    s.nodes[4].mesh = 0;
    s.nodes[4].translation = {-2, 0, 0};
    s.nodes[5].mesh = 1;
    // Nine of ten targets active (one at zero, one negative).
    const std::vector<float> weights{0.5f, -0.25f, 0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.15f, 0.6f, 0.35f};
    s.nodes[0].weights = weights;
    s.nodes[4].weights = weights;
    Skin skin;
    skin.joints = {1, 2, 3};
    for (int j = 0; j < 3; ++j)
        skin.inverseBindMatrices.push_back(
            glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(0, float(j), 0.2f * float(j)))));
    s.skins.push_back(skin);
    s.roots = {0, 1, 4, 5};
    s.touch();
    return s;
}

struct Expected {
    std::vector<glm::dvec3> positions, normals;
    std::vector<glm::dvec4> tangents;
};

Expected deformOnCpu(const Scene& scene, int node) {
    const Node& n = scene.nodes[size_t(node)];
    const Primitive& p = scene.meshes[size_t(n.mesh)].primitives[0];
    std::vector<glm::mat4> joints;
    if (n.skin >= 0) scene.jointMatrices(n.skin, joints);
    Expected e;
    for (size_t v = 0; v < p.positions.size(); ++v) {
        glm::dvec3 position(p.positions[v]), normal(p.normals[v]), tangent(p.tangents[v]);
        for (size_t t = 0; t < p.targets.size(); ++t) {
            const double w = n.weights[t];
            const MorphTarget& target = p.targets[t];
            position += w * glm::dvec3(target.positions[v]);
            if (!target.normals.empty()) normal += w * glm::dvec3(target.normals[v]);
            if (!target.tangents.empty()) tangent += w * glm::dvec3(target.tangents[v]);
        }
        if (n.skin >= 0) {
            glm::dmat4 m(0.0);
            for (int c = 0; c < 4; ++c) {
                m += double(p.weights0[v][c]) * glm::dmat4(joints[p.joints0[v][c]]);
                m += double(p.weights1[v][c]) * glm::dmat4(joints[p.joints1[v][c]]);
            }
            position = glm::dvec3(m * glm::dvec4(position, 1.0));
            normal = glm::inverseTranspose(glm::dmat3(m)) * normal;
            tangent = glm::dmat3(m) * tangent;
        }
        e.positions.push_back(position);
        e.normals.push_back(glm::normalize(normal));
        e.tangents.push_back(glm::dvec4(glm::normalize(tangent), p.tangents[v].w));
    }
    return e;
}

// The largest distance between the GPU's vertices and the expected ones, over positions, normals and
// tangents (each a unit vector, or positions of about unit size).
double largestError(const renderer::detail::DeformedInstance& d, const Expected& e) {
    const std::vector<std::byte> bytes = d.vertices->read();
    REQUIRE(bytes.size() >= d.firstByte + kVertices * 40);
    std::vector<float> f(kVertices * 10);
    std::memcpy(f.data(), bytes.data() + d.firstByte, f.size() * 4);
    double largest = 0;
    for (uint32_t v = 0; v < kVertices; ++v) {
        const glm::dvec3 position(f[3 * v], f[3 * v + 1], f[3 * v + 2]);
        const glm::dvec3 normal(f[3 * (kVertices + v)], f[3 * (kVertices + v) + 1],
                                f[3 * (kVertices + v) + 2]);
        const float* t = &f[6 * kVertices + 4 * v];
        largest =
            std::max({largest, glm::length(position - e.positions[v]), glm::length(normal - e.normals[v]),
                      glm::length(glm::dvec3(t[0], t[1], t[2]) - glm::dvec3(e.tangents[v]))});
        CHECK(double(t[3]) == e.tangents[v].w);
    }
    return largest;
}

} // namespace

TEST_CASE("GPU skinning and morphing match the vertices deformed on the CPU in double",
          "[renderer-gpu][deformation]") {
    std::mt19937 random(20261220);
    Scene scene = deformableScene(random);
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Device device = makeDevice(backend);
        renderer::detail::MeshDeformer deformer(device, shaderDir());
        deformer.upload(scene);
        REQUIRE(deformer.instances().size() == 2);
        CHECK(deformer.instance(5, 0) == nullptr);
        const auto* skinned = deformer.instance(0, 0);
        const auto* morphed = deformer.instance(4, 0);
        REQUIRE(skinned);
        REQUIRE(morphed);
        CHECK(skinned->skinned);
        CHECK(!morphed->skinned);
        CHECK(skinned->targetCount == kTargets - 1);
        auto deform = [&] {
            CommandList commands = device.createCommandList("deformation");
            const uint32_t count = deformer.record(commands);
            // The skinned and the morphed instance of one primitive: one dispatch.
            CHECK(commands.stats().dispatches == (count ? 1u : 0u));
            device.submit(commands);
            device.waitIdle();
            return count;
        };
        REQUIRE(deform() == 2);
        const double skinError = largestError(*skinned, deformOnCpu(scene, 0));
        const double morphError = largestError(*morphed, deformOnCpu(scene, 4));
        // A pose recorded once is not dispatched again.
        CHECK(deform() == 0);

        // A new pose: a joint turned, weights changed (and a joint's scale mirrored).
        scene.nodes[2].rotation = glm::angleAxis(-1.2f, glm::normalize(glm::vec3(0, 1, 1)));
        scene.nodes[3].scale = {-1.0f, 1.2f, 0.8f};
        scene.nodes[0].weights[2] = 0.8f;
        scene.nodes[0].weights[0] = 0.0f;
        scene.touch();
        deformer.pose(scene);
        REQUIRE(deform() == 2);
        const double posedError = largestError(*skinned, deformOnCpu(scene, 0));
        std::printf(
            "%s: GPU deformation against double, worst %.2g skinned, %.2g morphed, %.2g posed again\n",
            toString(backend), skinError, morphError, posedError);
        CHECK(skinError < 2e-5);
        CHECK(morphError < 2e-5);
        CHECK(posedError < 2e-5);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}

TEST_CASE("morphing with weights (1, 0, ...) reproduces the target exactly", "[renderer-gpu][deformation]") {
    std::mt19937 random(7);
    Scene scene = deformableScene(random);
    for (uint32_t chosen : {0u, kTargets - 1}) {
        for (float& w : scene.nodes[4].weights) w = 0.0f;
        scene.nodes[4].weights[chosen] = 1.0f;
        scene.touch();
        const Primitive& p = scene.meshes[0].primitives[0];
        for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
            INFO(toString(backend) << ", target " << chosen);
            Device device = makeDevice(backend);
            renderer::detail::MeshDeformer deformer(device, shaderDir());
            deformer.upload(scene);
            CommandList commands = device.createCommandList("deformation");
            deformer.record(commands);
            device.submit(commands);
            device.waitIdle();
            const auto* morphed = deformer.instance(4, 0);
            const std::vector<std::byte> bytes = morphed->vertices->read();
            std::vector<glm::vec3> positions(kVertices);
            std::memcpy(positions.data(), bytes.data() + morphed->firstByte, kVertices * sizeof(glm::vec3));
            uint32_t exact = 0;
            for (uint32_t v = 0; v < kVertices; ++v)
                exact += positions[v] == p.positions[v] + p.targets[chosen].positions[v];
            CHECK(exact == kVertices);
        }
    }
}

// A character walked far from where its bind pose stands: drawn where its joints put it on both backends,
// never culled there, and deformed only in frames whose pose changed.
TEST_CASE("a skinned mesh is drawn where its joints put it, not culled by its bind pose",
          "[renderer-gpu][deformation]") {
    Scene scene;
    Primitive body = makeSphere(0.6f, 16, 8);
    body.joints0.assign(body.positions.size(), glm::uvec4(0));
    body.weights0.assign(body.positions.size(), glm::vec4(1, 0, 0, 0));
    scene.meshes.push_back({"body", {body}});
    scene.nodes.resize(2);
    scene.nodes[0].mesh = 0;
    scene.nodes[0].skin = 0;
    scene.nodes[1].translation = {12, 0, 0};
    scene.skins.push_back({"walker", {1}, {glm::mat4(1.0f)}});
    scene.roots = {0, 1};
    scene.touch();
    View view;
    view.position = {12, 0, 4};
    view.view = glm::lookAt(view.position, glm::vec3(12, 0, 0), glm::vec3(0, 1, 0));
    view.projection = glm::perspectiveRH_ZO(0.8f, 1.0f, 0.1f, 20.0f);
    std::vector<TextureData> images;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Device device = makeDevice(backend);
        SceneRenderer renderer(device, shaderDir());
        Texture output =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = 64,
                                  .height = 64,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "output"});
        renderer.setScene(scene);
        RenderSettings settings;
        settings.gpuCulling = false; // the CPU's culling counts what it cut
        settings.clearColor = {0, 0, 0};
        auto frame = [&] {
            CommandList commands = device.createCommandList("frame");
            const FrameStats stats = renderer.render(commands, output, view, settings);
            device.submit(commands);
            return stats;
        };
        const FrameStats first = frame();
        CHECK(first.deformed == 1);
        CHECK(first.culled == 0);
        CHECK(first.instances == 1);
        CHECK(frame().deformed == 0);
        images.push_back(output.read());
        // The middle of the image is the sphere, lit; its corners the clear colour.
        const TextureData& image = images.back();
        auto pixel = [&](uint32_t x, uint32_t y) {
            return std::to_integer<int>(image.bytes[(size_t(y) * 64 + x) * 4]) +
                   std::to_integer<int>(image.bytes[(size_t(y) * 64 + x) * 4 + 1]);
        };
        CHECK(pixel(32, 32) > 40);
        CHECK(pixel(1, 1) == 0);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
    const double db = test::psnr(images[0], images[1]);
    std::printf("skinned walker: OpenGL against Vulkan %.1f dB\n", db);
    CHECK(db >= 45.0);
}
