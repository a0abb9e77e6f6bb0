// KHR_draco_mesh_compression: the shared Draco-compressed models against their uncompressed forms, and a
// compressed buffer that does not decode.
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "shared_assets.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace facet;
using namespace facet::renderer;

namespace {

std::filesystem::path model(const std::string& entry) {
    return test::sharedAssets() / "gltf" / entry;
}

size_t triangles(const Scene& s) {
    size_t n = 0;
    for (const Mesh& m : s.meshes)
        for (const Primitive& p : m.primitives) n += p.indices.size() / 3;
    return n;
}

} // namespace

#if FACET_HAS_DRACO
TEST_CASE("Draco-compressed shared models decode to their uncompressed geometry and picture",
          "[assets][draco]") {
    for (const char* name : {"Avocado", "RiggedSimple", "MorphPrimitivesTest"}) {
        INFO(name);
        const Scene draco = loadGltf(model(std::string(name) + "/glTF-Draco/" + name + ".gltf")).scene;
        const Scene plain = loadGltf(model(std::string(name) + "/glTF/" + name + ".gltf")).scene;
        REQUIRE(draco.meshes.size() == plain.meshes.size());
        CHECK(triangles(draco) == triangles(plain));
        // Draco quantises positions: the bounds agree to a small part of the model's size.
        const Bounds a = draco.worldBounds(), b = plain.worldBounds();
        const float tolerance = 0.01f * glm::length(b.extent());
        CHECK(glm::length(a.min - b.min) < tolerance);
        CHECK(glm::length(a.max - b.max) < tolerance);
        for (size_t m = 0; m < draco.meshes.size(); ++m)
            for (size_t p = 0; p < draco.meshes[m].primitives.size(); ++p) {
                const Primitive &x = draco.meshes[m].primitives[p], &y = plain.meshes[m].primitives[p];
                CHECK(x.positions.size() == y.positions.size());
                CHECK(x.uv0.size() == y.uv0.size());
                CHECK(x.joints0.size() == y.joints0.size());
                CHECK(x.targets.size() == y.targets.size());
            }
        const View view = frameBounds(b, 160.0f / 120.0f);
        const test::RenderedScene d =
            test::renderScene(Backend::OpenGL, draco, view, RenderSettings{}, 160, 120);
        const test::RenderedScene u =
            test::renderScene(Backend::OpenGL, plain, view, RenderSettings{}, 160, 120);
        const double db = test::psnr(d.output, u.output);
        std::printf("%-20s Draco against uncompressed: %zu triangles, PSNR %.1f dB\n", name, triangles(draco),
                    db);
        CHECK(db >= 35.0);
    }
}

TEST_CASE(
    "a Draco buffer that does not decode is an error naming the file, the primitive and the buffer view",
    "[assets][draco][invalid]") {
    test::TempDir dir("draco");
    const std::filesystem::path source = model("Box/glTF-Draco");
    std::filesystem::copy_file(source / "Box.gltf", dir.path / "Box.gltf");
    std::ifstream in(source / "Box.bin", std::ios::binary);
    std::vector<char> bin((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(bin.size() > 16);
    for (size_t i = 8; i < bin.size(); i += 3) bin[i] = char(bin[i] ^ 0x5a);
    std::ofstream(dir.path / "Box.bin", std::ios::binary).write(bin.data(), std::streamsize(bin.size()));
    std::string message = "loaded";
    try {
        loadGltf(dir.path / "Box.gltf");
    } catch (const Error& e) {
        message = e.what();
    }
    INFO(message);
    CHECK_THAT(message, Catch::Matchers::StartsWith((dir.path / "Box.gltf").string() + ": "));
    CHECK_THAT(message, Catch::Matchers::Contains("mesh 0 primitive 0 KHR_draco_mesh_compression"));
    CHECK_THAT(message, Catch::Matchers::Contains("bufferView 0"));
}
#else
TEST_CASE("without libdraco, a file that requires KHR_draco_mesh_compression is an error naming it",
          "[assets][draco][invalid]") {
    std::string message = "loaded";
    try {
        loadGltf(model("Box/glTF-Draco/Box.gltf"));
    } catch (const Error& e) {
        message = e.what();
    }
    CHECK_THAT(message, Catch::Matchers::Contains("KHR_draco_mesh_compression"));
}
#endif
