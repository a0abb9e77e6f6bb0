// Tangents generated at load time (renderer/src/tangent_generation.cpp) against the ones the shared models'
// exporters wrote, which are MikkTSpace's: the same frames from the same definition, written independently.
#include "facet/renderer/gltf_loader.hpp"
#include "shared_assets.hpp"
#include "tangent_generation.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

using namespace facet;
using namespace facet::renderer;

TEST_CASE("generated tangents match the MikkTSpace tangents the shared models carry", "[assets][tangents]") {
    for (const char* entry :
         {"NormalTangentMirrorTest/NormalTangentMirrorTest.gltf", "Avocado/glTF/Avocado.gltf",
          "SheenCloth/glTF/SheenCloth.gltf", "AlphaBlendModeTest/AlphaBlendModeTest.gltf"}) {
        INFO(entry);
        const Scene scene = loadGltf(test::sharedAssets() / "gltf" / entry).scene;
        size_t vertices = 0, sameHandedness = 0, within2 = 0, within10 = 0;
        double worstDegrees = 0;
        for (const Mesh& mesh : scene.meshes)
            for (const Primitive& original : mesh.primitives) {
                if (original.material < 0 || original.tangents.empty()) continue;
                const Material& m = scene.materials[size_t(original.material)];
                if (!m.normal.present()) continue;
                Primitive p = original;
                p.tangents.clear();
                REQUIRE(detail::generateTangents(p, m.normal.texCoord).generated);
                // The file's vertices are split where its frames disagree already: little to split again.
                CHECK(double(p.positions.size()) <= 1.01 * double(original.positions.size()));
                for (size_t v = 0; v < original.positions.size(); ++v) {
                    const glm::vec4 a = p.tangents[v], b = original.tangents[v];
                    ++vertices;
                    sameHandedness += a.w == b.w;
                    const double degrees =
                        std::acos(std::clamp(
                            double(glm::dot(glm::normalize(glm::vec3(a)), glm::normalize(glm::vec3(b)))),
                            -1.0, 1.0)) *
                        180.0 / 3.14159265358979;
                    worstDegrees = std::max(worstDegrees, degrees);
                    within2 += degrees <= 2.0;
                    within10 += degrees <= 10.0;
                }
            }
        REQUIRE(vertices > 0);
        const double n = double(vertices);
        std::printf("%-56s %6zu vertices: handedness %.2f%% the same, %.2f%% within 2 deg, %.2f%% within 10, "
                    "worst %.1f deg\n",
                    entry, vertices, 100.0 * double(sameHandedness) / n, 100.0 * double(within2) / n,
                    100.0 * double(within10) / n, worstDegrees);
        // Measured: NormalTangentMirrorTest (made to test exactly this) and AlphaBlendModeTest identical,
        // SheenCloth within 0.8 degrees; Avocado 95.6% within 2 degrees, worst 8.5, and one vertex of 406
        // where the file keeps the other side of a fold in the mapping than the one kept here.
        CHECK(double(sameHandedness) >= 0.995 * n);
        CHECK(double(within10) >= 0.99 * n);
        if (std::string(entry).starts_with("NormalTangentMirrorTest")) CHECK(worstDegrees < 0.1);
    }
}

TEST_CASE("normal-mapped shared models without TANGENT load with generated tangents", "[assets][tangents]") {
    for (const char* entry : {"ClearCoatTest/glTF/ClearCoatTest.gltf",
                              "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf"}) {
        INFO(entry);
        const Scene scene = loadGltf(test::sharedAssets() / "gltf" / entry).scene;
        size_t normalMapped = 0;
        for (const Mesh& mesh : scene.meshes)
            for (const Primitive& p : mesh.primitives) {
                if (p.material < 0 || !scene.materials[size_t(p.material)].normal.present()) continue;
                ++normalMapped;
                CHECK(p.tangents.size() == p.positions.size());
                for (const glm::vec4& t : p.tangents) {
                    CHECK(std::abs(glm::length(glm::vec3(t)) - 1.0f) < 1e-4f);
                    CHECK(std::abs(t.w) == 1.0f);
                }
            }
        CHECK(normalMapped > 0);
    }
}
