// Material variants and the built-in scene.
#include "facet/error.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/material_variant.hpp"
#include "facet/renderer/scene_renderer.hpp"

#include <catch2/catch.hpp>

using namespace facet;
using namespace facet::renderer;

namespace {

bool has(const MaterialVariant& v, const std::string& name) {
    for (const ShaderDefine& d : v.defines)
        if (d.name == name) return true;
    return false;
}

} // namespace

TEST_CASE("a material's variant carries only the features it uses", "[materials]") {
    Material plain;
    const MaterialVariant none = selectVariant(plain, {true, false, false});
    // A lit type's only define without features is its light count, here none: the light loop is compiled
    // out.
    REQUIRE(none.defines.size() == 1);
    CHECK(none.defines[0].name == "LIGHT_COUNT");
    CHECK(none.defines[0].value == "0");
    CHECK_FALSE(none.blend);
    const MaterialVariant twoLights = selectVariant(plain, {true, false, false}, {}, 2);
    CHECK(twoLights.key() != none.key());

    Material mapped;
    mapped.baseColor.texture = 0;
    mapped.normal.texture = 1;
    mapped.alphaMode = AlphaMode::Mask;
    MaterialVariant v = selectVariant(mapped, {true, true, false});
    CHECK(has(v, "HAS_BASE_COLOR_MAP"));
    CHECK(has(v, "HAS_NORMAL_MAP"));
    CHECK(has(v, "HAS_TANGENTS"));
    CHECK(has(v, "HAS_VERTEX_COLOR"));
    CHECK(has(v, "ALPHA_MASK"));
    CHECK_FALSE(has(v, "HAS_OCCLUSION_MAP"));
    // Tangents only matter under a normal map; without supplied tangents the shader derives a frame.
    CHECK_FALSE(has(selectVariant(plain, {true, false, false}), "HAS_TANGENTS"));
    CHECK_FALSE(has(selectVariant(mapped, {false, false, false}), "HAS_TANGENTS"));
    // A second UV set is read only when a map uses it and the primitive has it.
    mapped.normal.texCoord = 1;
    CHECK(has(selectVariant(mapped, {true, false, true}), "HAS_UV1"));
    CHECK_FALSE(has(selectVariant(mapped, {true, false, false}), "HAS_UV1"));
    Material blended;
    blended.alphaMode = AlphaMode::Blend;
    blended.doubleSided = true;
    const MaterialVariant b = selectVariant(blended, {false, false, false});
    CHECK(b.blend);
    CHECK(b.doubleSided);
    CHECK(b.key() != none.key());
}

TEST_CASE("material types: unlit carries only what it reads, and new types register by name", "[materials]") {
    Material unlit;
    unlit.type = "unlit";
    unlit.baseColor.texture = 0;
    unlit.normal.texture = 1; // an unlit material ignores its normal map
    const MaterialVariant v = selectVariant(unlit, {true, false, false});
    CHECK(v.type->shader == "unlit.glsl");
    CHECK(has(v, "HAS_BASE_COLOR_MAP"));
    CHECK_FALSE(has(v, "HAS_NORMAL_MAP"));
    CHECK(v.key().rfind("unlit|", 0) == 0);
    registerMaterialType({"toon", "toon.glsl", [](const Material&, const PrimitiveTraits&) {
                              return std::vector<ShaderDefine>{{"BANDS", "4"}};
                          }});
    Material toon;
    toon.type = "toon";
    const MaterialVariant t = selectVariant(toon, {});
    CHECK(t.type->shader == "toon.glsl");
    CHECK(t.defines.at(0).value == "4");
    toon.type = "nonexistent";
    CHECK_THROWS_AS(selectVariant(toon, {}), Error);
}

TEST_CASE("the default scene: a 7x7 metallic-roughness grid, a floor, a normal-mapped ball, two lights",
          "[scene]") {
    const Scene s = makeDefaultScene();
    int spheres = 0;
    float minMetal = 1, maxMetal = 0, minRough = 1, maxRough = 0;
    for (const Material& m : s.materials)
        if (m.name.rfind("metallic", 0) == 0) {
            ++spheres;
            minMetal = std::min(minMetal, m.metallicFactor), maxMetal = std::max(maxMetal, m.metallicFactor);
            minRough = std::min(minRough, m.roughnessFactor),
            maxRough = std::max(maxRough, m.roughnessFactor);
        }
    CHECK(spheres == 49);
    CHECK(minMetal == 0.0f);
    CHECK(maxMetal == 1.0f);
    CHECK(minRough == 0.0f);
    CHECK(maxRough == 1.0f);
    bool normalMapped = false;
    for (const Material& m : s.materials)
        normalMapped = normalMapped || (m.normal.present() && m.baseColor.present());
    CHECK(normalMapped);
    CHECK(s.lights.size() == 2);
    CHECK_FALSE(s.worldBounds().empty());
    const Primitive sphere = makeSphere(1.0f, 16, 8);
    for (size_t i = 0; i < sphere.positions.size(); ++i) {
        CHECK(glm::length(sphere.normals[i]) == Approx(1.0f));
        CHECK(std::abs(glm::dot(glm::vec3(sphere.tangents[i]), sphere.normals[i])) < 1e-5f);
    }
}

TEST_CASE("world transforms are recomputed only after a change", "[scene]") {
    Scene s = makeDefaultScene();
    s.worldBounds();
    const uint64_t after = s.transformUpdates();
    s.world(0);
    s.worldBounds();
    CHECK(s.transformUpdates() == after);
    s.nodes[0].translation.x += 1.0f;
    s.touch();
    s.world(0);
    CHECK(s.transformUpdates() == after + 1);
}

TEST_CASE("the render settings' names are the ones their parsers take", "[renderer]") {
    for (ToneMapper t : {ToneMapper::None, ToneMapper::KhronosNeutral, ToneMapper::Aces})
        CHECK(parseToneMapper(toString(t)) == t);
    for (Background b : {Background::Environment, Background::Blurred, Background::Color})
        CHECK(parseBackground(toString(b)) == b);
    for (IblIntegration i : {IblIntegration::SplitSum, IblIntegration::BruteForce})
        CHECK(parseIblIntegration(toString(i)) == i);
    for (DiffuseIrradiance d : {DiffuseIrradiance::LambertCube, DiffuseIrradiance::SphericalHarmonics})
        CHECK(parseDiffuseIrradiance(toString(d)) == d);
}
