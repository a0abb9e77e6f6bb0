// The KHR_materials_* extensions Debian's tinygltf leaves as raw JSON, read by the loader with its own
// checks, and the shader variants they select.
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/material_variant.hpp"
#include "gltf_test_files.hpp"
#include "temp_dir.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

using namespace facet;
using namespace facet::renderer;

namespace {

// A file of materials only, with one 1x1 texture they may name.
std::filesystem::path materialsFile(const test::TempDir& dir, const std::string& name,
                                    const std::string& materials) {
    test::writePixelPng(dir.path / "pixel.png");
    const std::filesystem::path file = dir.path / (name + ".gltf");
    std::ofstream(file) << R"({"asset": {"version": "2.0"}, "materials": [)" << materials
                        << R"(], "textures": [{"source": 0}], "images": [{"uri": "pixel.png"}],
                              "scenes": [{"nodes": []}]})";
    return file;
}

bool hasDefine(const MaterialVariant& v, const std::string& name) {
    return std::any_of(v.defines.begin(), v.defines.end(),
                       [&](const ShaderDefine& d) { return d.name == name; });
}

} // namespace

TEST_CASE("KHR_materials_ior and KHR_materials_specular are read, maps and transforms included",
          "[gltf][materials]") {
    test::TempDir dir("gltf-test");
    const Scene s = loadGltf(materialsFile(dir, "dielectric", R"(
        {"extensions": {"KHR_materials_ior": {"ior": 2.4}}},
        {"extensions": {"KHR_materials_specular": {"specularFactor": 0.25, "specularColorFactor": [2, 1, 0.5],
            "specularTexture": {"index": 0, "texCoord": 1},
            "specularColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0]}}}}}},
        {"extensions": {"KHR_materials_ior": {"ior": 0}}},
        {"extensions": {"KHR_materials_ior": {}, "KHR_materials_specular": {}}},
        {})"))
                        .scene;
    REQUIRE(s.materials.size() == 5);
    const Material &diamond = s.materials[0], &tinted = s.materials[1], &mirror = s.materials[2],
                   &defaults = s.materials[3], &core = s.materials[4];
    CHECK(diamond.ior == Approx(2.4f));
    // ((2.4 - 1) / (2.4 + 1))^2
    CHECK(diamond.dielectricF0Factor().x == Approx(0.16955f).epsilon(1e-4));
    CHECK(tinted.specularFactor == 0.25f);
    CHECK(tinted.specularColorFactor == glm::vec3(2, 1, 0.5f));
    CHECK(tinted.specular.present());
    CHECK(tinted.specular.texCoord == 1);
    CHECK(tinted.specularColor.transform.offset == glm::vec2(0.5f, 0));
    CHECK(mirror.dielectricF0Factor() == glm::vec3(1.0f)); // ior 0: F0 = 1
    // An extension at its defaults changes nothing, and selects no variant of its own.
    CHECK(!defaults.customDielectric());
    CHECK(!core.customDielectric());
    CHECK(core.dielectricF0Factor().x == Approx(0.04f));
    const MaterialVariant plain = selectVariant(defaults, {}), custom = selectVariant(tinted, {});
    CHECK(!hasDefine(plain, "CUSTOM_DIELECTRIC"));
    CHECK(hasDefine(custom, "CUSTOM_DIELECTRIC"));
    CHECK(hasDefine(custom, "HAS_SPECULAR_MAP"));
    CHECK(hasDefine(custom, "HAS_SPECULAR_COLOR_MAP"));
    CHECK(hasDefine(selectVariant(diamond, {}), "CUSTOM_DIELECTRIC"));
    CHECK(!hasDefine(selectVariant(diamond, {}), "HAS_SPECULAR_MAP"));
}

TEST_CASE(
    "KHR_materials_clearcoat is read with its maps, and selects its variant only when the coat is there",
    "[gltf][materials]") {
    test::TempDir dir("gltf-test");
    const Scene s = loadGltf(materialsFile(dir, "coat", R"(
        {"extensions": {"KHR_materials_clearcoat": {"clearcoatFactor": 0.75, "clearcoatRoughnessFactor": 0.25,
            "clearcoatTexture": {"index": 0}, "clearcoatRoughnessTexture": {"index": 0, "texCoord": 1},
            "clearcoatNormalTexture": {"index": 0, "scale": 0.5}}}},
        {"extensions": {"KHR_materials_clearcoat": {"clearcoatRoughnessFactor": 0.5,
            "clearcoatNormalTexture": {"index": 0}}}})"))
                        .scene;
    REQUIRE(s.materials.size() == 2);
    const Material &coated = s.materials[0], &uncoated = s.materials[1];
    CHECK(coated.clearcoatFactor == 0.75f);
    CHECK(coated.clearcoatRoughnessFactor == 0.25f);
    CHECK(coated.clearcoat.present());
    CHECK(coated.clearcoatRoughness.texCoord == 1);
    CHECK(coated.clearcoatNormal.present());
    CHECK(coated.clearcoatNormalScale == 0.5f);
    const MaterialVariant v = selectVariant(coated, {.tangents = true, .uv1 = true});
    for (const char* d : {"CLEARCOAT", "HAS_CLEARCOAT_MAP", "HAS_CLEARCOAT_ROUGHNESS_MAP",
                          "HAS_CLEARCOAT_NORMAL_MAP", "HAS_TANGENTS", "HAS_UV1"})
        CHECK(hasDefine(v, d));
    CHECK(!hasDefine(v, "HAS_NORMAL_MAP"));
    // A coat of strength 0 (the default) draws nothing: no variant, no maps, no tangents for its normal map.
    const MaterialVariant none = selectVariant(uncoated, {.tangents = true});
    CHECK(!hasDefine(none, "CLEARCOAT"));
    CHECK(!hasDefine(none, "HAS_TANGENTS"));
}

TEST_CASE("KHR_materials_sheen is read with its maps, and a black sheen selects nothing",
          "[gltf][materials]") {
    test::TempDir dir("gltf-test");
    const Scene s = loadGltf(materialsFile(dir, "sheen", R"(
        {"extensions": {"KHR_materials_sheen": {"sheenColorFactor": [1, 0.5, 0.25], "sheenRoughnessFactor": 0.6,
            "sheenColorTexture": {"index": 0}, "sheenRoughnessTexture": {"index": 0, "texCoord": 1}}}},
        {"extensions": {"KHR_materials_sheen": {"sheenRoughnessFactor": 0.3}}})"))
                        .scene;
    REQUIRE(s.materials.size() == 2);
    const Material& cloth = s.materials[0];
    CHECK(cloth.sheenColorFactor == glm::vec3(1, 0.5f, 0.25f));
    CHECK(cloth.sheenRoughnessFactor == 0.6f);
    CHECK(cloth.sheenColor.present());
    CHECK(cloth.sheenRoughness.texCoord == 1);
    const MaterialVariant v = selectVariant(cloth, {.uv1 = true});
    for (const char* d : {"SHEEN", "HAS_SHEEN_COLOR_MAP", "HAS_SHEEN_ROUGHNESS_MAP", "HAS_UV1"})
        CHECK(hasDefine(v, d));
    CHECK(!hasDefine(selectVariant(s.materials[1], {}), "SHEEN"));
}

TEST_CASE("KHR_materials_transmission and KHR_materials_volume are read with their maps, and a volume "
          "without transmission selects nothing",
          "[gltf][materials]") {
    test::TempDir dir("gltf-test");
    const Scene s = loadGltf(materialsFile(dir, "glass", R"(
        {"extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.75,
                                                       "transmissionTexture": {"index": 0}},
                        "KHR_materials_volume": {"thicknessFactor": 2.5, "thicknessTexture": {"index": 0, "texCoord": 1},
                                                 "attenuationDistance": 0.5, "attenuationColor": [1, 0.5, 0]}}},
        {"extensions": {"KHR_materials_transmission": {}}},
        {"extensions": {"KHR_materials_volume": {"thicknessFactor": 1}}})"))
                        .scene;
    REQUIRE(s.materials.size() == 3);
    const Material& glass = s.materials[0];
    CHECK(glass.transmissionFactor == 0.75f);
    CHECK(glass.transmission.present());
    CHECK(glass.thicknessFactor == 2.5f);
    CHECK(glass.thickness.texCoord == 1);
    CHECK(glass.attenuationDistance == 0.5f);
    // -ln(colour) / distance per channel; a black channel absorbs as if its colour were 1e-6.
    CHECK(glass.absorption().r == 0.0f);
    CHECK(glass.absorption().g == Approx(std::log(2.0) / 0.5));
    CHECK(glass.absorption().b == Approx(-std::log(1e-6) / 0.5).epsilon(1e-5));
    const MaterialVariant v = selectVariant(glass, {.uv1 = true});
    for (const char* d : {"TRANSMISSION", "HAS_TRANSMISSION_MAP", "VOLUME", "HAS_THICKNESS_MAP", "HAS_UV1"})
        CHECK(hasDefine(v, d));
    // The defaults: no transmission, and a volume absorbs nothing over an infinite distance.
    CHECK(s.materials[1].transmissionFactor == 0.0f);
    CHECK(std::isinf(s.materials[1].attenuationDistance));
    CHECK(s.materials[1].absorption() == glm::vec3(0.0f));
    CHECK(!hasDefine(selectVariant(s.materials[1], {}), "TRANSMISSION"));
    CHECK(!hasDefine(selectVariant(s.materials[2], {}), "VOLUME"));
}

TEST_CASE(
    "KHR_materials_pbrSpecularGlossiness is read into the specular colour, with glossiness and no metal",
    "[gltf][materials]") {
    test::TempDir dir("gltf-test");
    const Scene s = loadGltf(materialsFile(dir, "gloss", R"(
        {"pbrMetallicRoughness": {"metallicFactor": 1, "metallicRoughnessTexture": {"index": 0}},
         "extensions": {"KHR_materials_pbrSpecularGlossiness": {"diffuseFactor": [0.8, 0.5, 0.2, 0.75],
            "specularFactor": [0.5, 0.3, 0.1], "glossinessFactor": 0.4, "diffuseTexture": {"index": 0},
            "specularGlossinessTexture": {"index": 0, "texCoord": 1}}}},
        {"extensions": {"KHR_materials_pbrSpecularGlossiness": {}}})"))
                        .scene;
    REQUIRE(s.materials.size() == 2);
    const Material& m = s.materials[0];
    CHECK(m.specularGlossiness);
    CHECK(m.baseColorFactor == glm::vec4(0.8f, 0.5f, 0.2f, 0.75f));
    CHECK(m.baseColor.present());
    CHECK(m.metallicFactor == 0.0f);
    CHECK(!m.metallicRoughness.present());
    CHECK(m.glossinessFactor == 0.4f);
    CHECK(m.dielectricF0Factor().r == Approx(0.5f));
    CHECK(m.dielectricF0Factor().b == Approx(0.1f));
    CHECK(m.specularColor.texCoord == 1);
    const MaterialVariant v = selectVariant(m, {.uv1 = true});
    for (const char* d :
         {"CUSTOM_DIELECTRIC", "SPECULAR_GLOSSINESS", "HAS_SPECULAR_COLOR_MAP", "HAS_BASE_COLOR_MAP"})
        CHECK(hasDefine(v, d));
    CHECK(!hasDefine(v, "HAS_METALLIC_ROUGHNESS_MAP"));
    // The extension's defaults: white diffuse, white specular (F0 1), glossiness 1.
    CHECK(s.materials[1].dielectricF0Factor().g == Approx(1.0f));
    CHECK(s.materials[1].glossinessFactor == 1.0f);
}

TEST_CASE("out-of-range dielectric parameters are errors naming the material and the field",
          "[gltf][materials][errors]") {
    test::TempDir dir("gltf-test");
    const std::pair<const char*, const char*> cases[] = {
        {R"({"name": "slow", "extensions": {"KHR_materials_ior": {"ior": 0.5}}})", "KHR_materials_ior.ior"},
        {R"({"name": "neg", "extensions": {"KHR_materials_ior": {"ior": -1}}})", "KHR_materials_ior.ior"},
        {R"({"name": "text", "extensions": {"KHR_materials_ior": {"ior": "high"}}})", "is not a number"},
        {R"({"name": "strong", "extensions": {"KHR_materials_specular": {"specularFactor": 1.5}}})",
         "specularFactor"},
        {R"({"name": "dark", "extensions": {"KHR_materials_specular": {"specularColorFactor": [1, -1, 1]}}})",
         "specularColorFactor[1]"},
        {R"({"name": "short", "extensions": {"KHR_materials_specular": {"specularColorFactor": [1, 1]}}})",
         "specularColorFactor is not three numbers"},
        {R"({"name": "lost", "extensions": {"KHR_materials_specular": {"specularTexture": {"index": 7}}}})",
         "uses texture 7, which does not exist"},
        {R"({"name": "thick", "extensions": {"KHR_materials_clearcoat": {"clearcoatFactor": 2}}})",
         "KHR_materials_clearcoat.clearcoatFactor"},
        {R"({"name": "rough", "extensions": {"KHR_materials_clearcoat": {"clearcoatRoughnessFactor": -0.5}}})",
         "clearcoatRoughnessFactor"},
        {R"({"name": "bright", "extensions": {"KHR_materials_sheen": {"sheenColorFactor": [1, 2, 1]}}})",
         "sheenColorFactor[1] is not a number in [0, 1]"},
        {R"({"name": "smooth", "extensions": {"KHR_materials_sheen": {"sheenRoughnessFactor": 1.5}}})",
         "KHR_materials_sheen.sheenRoughnessFactor"},
        {R"({"name": "opaque", "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.5}}})",
         "KHR_materials_transmission.transmissionFactor"},
        {R"({"name": "thin", "extensions": {"KHR_materials_volume": {"thicknessFactor": -1}}})",
         "KHR_materials_volume.thicknessFactor"},
        {R"({"name": "dense", "extensions": {"KHR_materials_volume": {"attenuationDistance": 0}}})",
         "attenuationDistance is 0: it must be positive"},
        {R"({"name": "glow", "extensions": {"KHR_materials_volume": {"attenuationColor": [1, 1, 3]}}})",
         "attenuationColor[2] is not a number in [0, 1]"},
        {R"({"name": "glossy", "extensions": {"KHR_materials_pbrSpecularGlossiness": {"glossinessFactor": 2}}})",
         "KHR_materials_pbrSpecularGlossiness.glossinessFactor"},
        {R"({"name": "short", "extensions": {"KHR_materials_pbrSpecularGlossiness": {"diffuseFactor": [1, 1, 1]}}})",
         "diffuseFactor is not four numbers"},
        {R"({"name": "unindexed", "extensions": {"KHR_materials_specular": {"specularColorTexture": {"texCoord": 1}}}})",
         "specularColorTexture has no texture index"},
    };
    for (const auto& [material, expected] : cases) {
        INFO(material);
        const std::filesystem::path file = materialsFile(dir, "bad", material);
        const std::string message = test::gltfError(file);
        CHECK_THAT(message, Catch::Matchers::StartsWith(file.string() + ": "));
        CHECK_THAT(message, Catch::Matchers::Contains("material 0"));
        CHECK_THAT(message, Catch::Matchers::Contains(expected));
    }
}
