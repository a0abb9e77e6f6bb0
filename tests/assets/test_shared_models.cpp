// Every real model loads, renders on both backends without a validation message or a NaN, and the two
// backends' images agree; malformed files are rejected with their name, and valid odd files load.
#include "facet/facet.hpp"
#include "facet/renderer/animator.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "shared_assets.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

const char* kEntryFiles[] = {
    "Cube/Cube.gltf",
    "NormalTangentMirrorTest/NormalTangentMirrorTest.gltf",
    "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf",
    "AlphaBlendModeTest/AlphaBlendModeTest.gltf",
    "BoxVertexColors/glTF/BoxVertexColors.gltf",
    "BoxVertexColors/glTF-Binary/BoxVertexColors.glb",
    "BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf",
    "TextureTransformTest/TextureTransformTest.gltf",
    "TextureSettingsTest/TextureSettingsTest.gltf",
    "OrientationTest/glTF/OrientationTest.gltf",
    "OrientationTest/glTF-Binary/OrientationTest.glb",
    "OrientationTest/glTF-Embedded/OrientationTest.gltf",
    "Cameras/glTF/Cameras.gltf",
    "Cameras/glTF-Embedded/Cameras.gltf",
    "CesiumMilkTruck/CesiumMilkTruck.gltf",
    "SpecularTest/glTF/SpecularTest.gltf",         // KHR_materials_specular
    "ClearCoatTest/glTF/ClearCoatTest.gltf",       // KHR_materials_clearcoat; normal maps without TANGENT
    "SheenCloth/glTF/SheenCloth.gltf",             // KHR_materials_sheen
    "TransmissionTest/glTF/TransmissionTest.gltf", // KHR_materials_transmission, masked and textured
};

std::filesystem::path model(const std::string& entry) {
    return test::sharedAssets() / "gltf" / entry;
}

// As the viewer draws a model by default: lit by the built-in sky, its punctual lights casting shadows.
test::RenderedScene render(Backend backend, const Scene& scene) {
    static const Panorama sky = defaultSky();
    return test::renderScene(backend, scene, frameBounds(scene.worldBounds(), 160.0f / 120.0f),
                             RenderSettings{}, 160, 120, &sky);
}

size_t jsonCount(const nlohmann::json& j, const char* key) {
    return j.contains(key) ? j[key].size() : 0;
}

// Every .gltf and .glb below `folder`.
std::vector<std::filesystem::path> entryFiles(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".gltf" || ext == ".glb") files.push_back(e.path());
    }
    return files;
}

} // namespace

TEST_CASE("every shared model loads with the counts its JSON declares", "[assets][gltf]") {
    for (const char* entry : kEntryFiles) {
        INFO(entry);
        const GltfLoadResult r = loadGltf(model(entry));
        CHECK_FALSE(r.scene.nodes.empty());
        if (model(entry).extension() == ".gltf") {
            const nlohmann::json j = nlohmann::json::parse(std::ifstream(model(entry)));
            CHECK(r.scene.nodes.size() == jsonCount(j, "nodes"));
            CHECK(r.scene.meshes.size() == jsonCount(j, "meshes"));
            CHECK(r.scene.materials.size() == jsonCount(j, "materials"));
            CHECK(r.scene.textures.size() == jsonCount(j, "textures"));
            CHECK(r.scene.cameras.size() == jsonCount(j, "cameras"));
        }
    }
}

TEST_CASE("the .gltf, .glb and embedded forms of a model load to equal scenes", "[assets][gltf]") {
    for (const char* name : {"BoxVertexColors", "OrientationTest"}) {
        INFO(name);
        const std::string base = std::string(name) + "/";
        const Scene a = loadGltf(model(base + "glTF/" + name + ".gltf")).scene;
        const Scene b = loadGltf(model(base + "glTF-Binary/" + name + ".glb")).scene;
        const Scene c = loadGltf(model(base + "glTF-Embedded/" + name + ".gltf")).scene;
        for (const Scene* other : {&b, &c}) {
            REQUIRE(other->nodes.size() == a.nodes.size());
            REQUIRE(other->meshes.size() == a.meshes.size());
            for (size_t n = 0; n < a.nodes.size(); ++n) CHECK(other->world(int(n)) == a.world(int(n)));
            for (size_t m = 0; m < a.meshes.size(); ++m)
                for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
                    CHECK(other->meshes[m].primitives[p].positions == a.meshes[m].primitives[p].positions);
                    CHECK(other->meshes[m].primitives[p].indices == a.meshes[m].primitives[p].indices);
                    CHECK(other->meshes[m].primitives[p].colors == a.meshes[m].primitives[p].colors);
                }
            REQUIRE(other->materials.size() == a.materials.size());
            for (size_t m = 0; m < a.materials.size(); ++m)
                CHECK(other->materials[m].baseColorFactor == a.materials[m].baseColorFactor);
        }
    }
}

TEST_CASE("every shared model renders alike on OpenGL and Vulkan, with no NaN and no validation message",
          "[assets][render]") {
    for (const char* entry : kEntryFiles) {
        INFO(entry);
        const Scene scene = loadGltf(model(entry)).scene;
        const test::RenderedScene gl = render(Backend::OpenGL, scene);
        const test::RenderedScene vk = render(Backend::Vulkan, scene);
        for (const test::RenderedScene* r : {&gl, &vk}) {
            CHECK(r->stats.validationErrors == 0);
            CHECK(r->stats.validationWarnings == 0);
            CHECK(r->stats.totalLiveObjects() == 0);
            CHECK(test::nonFiniteCount(r->hdr) == 0);
        }
        const double db = test::psnr(gl.output, vk.output);
        std::printf("%-62s OpenGL vs Vulkan PSNR %s dB\n", entry,
                    std::isinf(db) ? "inf" : std::to_string(db).c_str());
        CHECK(db >= 45.0);
        const std::filesystem::path out = std::filesystem::path(std::getenv("FACET_TEST_OUTPUT")) / "models";
        std::string name = entry;
        for (char& ch : name)
            if (ch == '/') ch = '_';
        writePng(out / (name + "-opengl.png"), gl.output);
        writePng(out / (name + "-vulkan.png"), vk.output);
    }
}

TEST_CASE("every shared animated model renders alike on OpenGL and Vulkan at three times of its animation",
          "[assets][render][animation]") {
    // Rigid, skinned (deformed on the GPU) and morphed.
    const char* animated[] = {"AnimatedTriangle/glTF/AnimatedTriangle.gltf",
                              "AnimatedCube/glTF/AnimatedCube.gltf",
                              "BoxAnimated/glTF/BoxAnimated.gltf",
                              "InterpolationTest/glTF/InterpolationTest.gltf",
                              "RiggedSimple/glTF/RiggedSimple.gltf",
                              "SimpleSkin/glTF/SimpleSkin.gltf",
                              "AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
                              "SimpleMorph/glTF/SimpleMorph.gltf"};
    for (const char* entry : animated) {
        Scene scene = loadGltf(model(entry)).scene;
        REQUIRE(!scene.animations.empty());
        Animator animator(scene);
        float longest = 0;
        for (const Animation& a : scene.animations) longest = std::max(longest, a.duration);
        for (const float t : {0.0f, longest / 3, longest * 2 / 3}) {
            INFO(entry << " at " << t << " s");
            animator.applyAll(scene, t);
            const test::RenderedScene gl = render(Backend::OpenGL, scene);
            const test::RenderedScene vk = render(Backend::Vulkan, scene);
            for (const test::RenderedScene* r : {&gl, &vk}) {
                CHECK(r->stats.validationErrors == 0);
                CHECK(r->stats.validationWarnings == 0);
                CHECK(test::nonFiniteCount(r->hdr) == 0);
            }
            const double db = test::psnr(gl.output, vk.output);
            std::printf("%-50s at %5.2f s: OpenGL vs Vulkan PSNR %s dB\n", entry, t,
                        std::isinf(db) ? "inf" : std::to_string(db).c_str());
            CHECK(db >= 45.0);
        }
    }
}

TEST_CASE("malformed files are rejected with their name, or load safely", "[assets][invalid]") {
    size_t files = 0, rejected = 0;
    for (const std::filesystem::path& file : entryFiles(test::sharedAssets() / "invalid")) {
        ++files;
        try {
            loadGltf(file);
        } catch (const Error& error) {
            ++rejected;
            INFO(error.what());
            CHECK_THAT(std::string(error.what()), Catch::Matchers::StartsWith(file.string() + ": "));
        }
    }
    std::printf("invalid corpus: %zu files, %zu rejected with an error naming the file, %zu loaded safely\n",
                files, rejected, files - rejected);
    CHECK(files >= 150);
}

TEST_CASE("valid edge cases load, except the documented ones", "[assets][valid]") {
    // The assets' README lists these as beyond stock tinygltf: buffers without a URI, a data URI in a .glb, a
    // remote URI (never fetched), an oversized placeholder buffer, an unknown accessor type, undecodable
    // images, and (found here) index accessors without a bufferView, which tinygltf refuses although they are
    // valid zeros.
    const std::vector<std::string> expected = {"accessor/valid.gltf",
                                               "buffer/custom_property.gltf",
                                               "json/integer_written_as_float.gltf",
                                               "root/named_objects.gltf",
                                               "root/unused_objects.gltf",
                                               "buffer/data_uri.glb",
                                               "buffer/non_relative_uri.gltf",
                                               "buffer/valid_placeholder.glb",
                                               "accessor/unknown_type.gltf",
                                               "image/unrecognized_format.gltf",
                                               "EXT_texture_webp/data/image/valid.gltf",
                                               "mesh/valid.gltf"};
    size_t files = 0, failed = 0, unexpected = 0;
    for (const std::filesystem::path& file : entryFiles(test::sharedAssets() / "valid-edge-cases")) {
        ++files;
        try {
            loadGltf(file);
        } catch (const Error& error) {
            ++failed;
            const std::string path = file.generic_string();
            const bool known = std::any_of(expected.begin(), expected.end(), [&](const std::string& s) {
                return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
            });
            if (!known) {
                ++unexpected;
                std::printf("unexpected failure: %s\n", error.what());
            }
        }
    }
    std::printf(
        "valid edge cases: %zu files, %zu loaded, %zu failed (%zu of them not in the documented list)\n",
        files, files - failed, failed, unexpected);
    CHECK(files >= 129);
    CHECK(unexpected == 0);
}

TEST_CASE("a normal-mapped model without its tangents falls back to a screen-space frame on both backends",
          "[assets][render]") {
    // NormalTangentMirrorTest's tangents are dropped, so the shader's derivative-based frame is what renders.
    Scene scene = loadGltf(model("NormalTangentMirrorTest/NormalTangentMirrorTest.gltf")).scene;
    size_t stripped = 0;
    for (Mesh& mesh : scene.meshes)
        for (Primitive& p : mesh.primitives) stripped += !p.tangents.empty(), p.tangents.clear();
    REQUIRE(stripped > 0);
    const test::RenderedScene gl = render(Backend::OpenGL, scene);
    const test::RenderedScene vk = render(Backend::Vulkan, scene);
    for (const test::RenderedScene* r : {&gl, &vk}) {
        CHECK(r->stats.validationErrors + r->stats.validationWarnings == 0);
        CHECK(test::nonFiniteCount(r->hdr) == 0);
    }
    const double db = test::psnr(gl.output, vk.output);
    std::printf("NormalTangentMirrorTest without tangents: OpenGL vs Vulkan PSNR %s dB\n",
                std::isinf(db) ? "inf" : std::to_string(db).c_str());
    CHECK(db >= 45.0);
}

TEST_CASE("the scene's perspective and orthographic cameras both show the square", "[assets][render]") {
    const Scene scene = loadGltf(model("Cameras/glTF/Cameras.gltf")).scene;
    REQUIRE(scene.cameras.size() == 2);
    DeviceDesc desc = test::testDeviceDesc();
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        desc.backend = backend;
        Device device = Device::create(desc);
        SceneRenderer renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
        renderer.setScene(scene);
        Texture output =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = 64,
                                  .height = 64,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "output"});
        for (int camera = 0; camera < 2; ++camera) {
            INFO(toString(backend) << " camera " << camera);
            CommandList commands = device.createCommandList();
            renderer.render(commands, output, sceneCameraView(scene, camera, 1.0f), RenderSettings{});
            device.submit(commands);
            const TextureData image = output.read();
            // The background is nearly black: the pixels clearly brighter are the square's.
            size_t lit = 0;
            for (size_t i = 0; i < image.bytes.size(); i += 4)
                lit += std::to_integer<int>(image.bytes[i]) > 80;
            CHECK(lit > 64 * 64 / 20);
        }
    }
}
