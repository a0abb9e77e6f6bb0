// Shadow-map planning without a GPU: which lights get layers, cascades that cover the view and stay on whole
// texels as the camera moves, and the settings the renderer refuses.
#include "facet/capabilities.hpp"
#include "facet/error.hpp"
#include "shadow_maps.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;
using namespace facet::renderer::detail;

namespace {

WorldLight sun() {
    WorldLight l;
    l.type = Light::Type::Directional;
    l.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    return l;
}

View lookingFrom(glm::vec3 position, glm::vec3 target) {
    View v;
    v.position = position;
    v.view = glm::lookAt(position, target, glm::vec3(0, 1, 0));
    v.projection = glm::perspectiveRH_ZO(0.8f, 16.0f / 9.0f, 0.1f, 60.0f);
    return v;
}

const Bounds kScene{glm::vec3(-10, 0, -10), glm::vec3(10, 4, 10)};

// Where a fixed world point falls in a layer's map, in texels.
glm::vec2 texelOf(const ShadowLayer& layer, glm::vec3 p, uint32_t size) {
    const glm::vec4 c = layer.viewProjection * glm::vec4(p, 1.0f);
    return (glm::vec2(c) / c.w * 0.5f + 0.5f) * float(size);
}

} // namespace

TEST_CASE("cascades cover the receivers' depths in order and stay on whole texels as the camera moves",
          "[renderer][shadows]") {
    ShadowSettings settings;
    settings.mapSize = 1024;
    settings.cascades = 3;
    std::vector<ShadowLayer> layers, moved, turned;
    std::array<int, kMaxLights> first{}, firstMoved{}, firstTurned{};
    glm::vec4 splits, splitsMoved, splitsTurned;
    const glm::vec2 receivers{2.0f, 30.0f};
    const View view = lookingFrom({0, 5, 12}, {0, 1, 0});
    planShadowLayers({sun()}, view, kScene, receivers, settings, layers, first, splits);
    REQUIRE(layers.size() == 3);
    CHECK(first[0] == 0);
    CHECK(splits[0] < splits[1]);
    CHECK(splits[1] < splits[2]);
    CHECK(splits[2] == Approx(receivers.y));

    // A step sideways: the cascades keep their size and move by whole texels.
    planShadowLayers({sun()}, lookingFrom({0.0137f, 5.0071f, 12.0113f}, {0.0137f, 1.0071f, 0.0113f}), kScene,
                     receivers, settings, moved, firstMoved, splitsMoved);
    REQUIRE(moved.size() == 3);
    for (size_t c = 0; c < 3; ++c) {
        INFO("cascade " << c);
        CHECK(moved[c].texel.x == layers[c].texel.x);
        const glm::vec2 shift = texelOf(moved[c], {1, 0, 2}, 1024) - texelOf(layers[c], {1, 0, 2}, 1024);
        CHECK(std::abs(shift.x - std::round(shift.x)) < 0.02f);
        CHECK(std::abs(shift.y - std::round(shift.y)) < 0.02f);
    }
    // Turning the camera leaves every cascade's texel size as it was: each is fitted by a sphere.
    planShadowLayers({sun()}, lookingFrom({0, 5, 12}, {3, 0, 0}), kScene, receivers, settings, turned,
                     firstTurned, splitsTurned);
    for (size_t c = 0; c < 3; ++c) CHECK(turned[c].texel.x == layers[c].texel.x);

    // Every point of a cascade's slice of the view lies inside the cascade's map, and every point of the
    // scene (every caster) within its depth range.
    const glm::mat4 inverseView = glm::inverse(view.view);
    float sliceNear = receivers.x;
    for (size_t c = 0; c < 3; ++c) {
        for (float depth : {sliceNear, splits[int(c)]})
            for (float x : {-1.0f, 1.0f})
                for (float y : {-1.0f, 1.0f}) {
                    const float tx = x * depth * std::tan(0.4f) * 16.0f / 9.0f,
                                ty = y * depth * std::tan(0.4f);
                    const glm::vec4 p = inverseView * glm::vec4(tx, ty, -depth, 1.0f);
                    const glm::vec4 clip = layers[c].viewProjection * p;
                    CHECK(std::abs(clip.x) <= 1.0001f);
                    CHECK(std::abs(clip.y) <= 1.0001f);
                }
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner{i & 1 ? kScene.max.x : kScene.min.x, i & 2 ? kScene.max.y : kScene.min.y,
                                   i & 4 ? kScene.max.z : kScene.min.z};
            const float z = (layers[c].viewProjection * glm::vec4(corner, 1.0f)).z;
            CHECK(z >= 0.0f);
            CHECK(z <= 1.0f);
        }
        sliceNear = splits[int(c)];
    }
}

TEST_CASE("shadow layers go to lights in order while they last: cascades, one per spot, six per point light",
          "[renderer][shadows]") {
    WorldLight spot;
    spot.type = Light::Type::Spot;
    spot.position = {0, 3, 0};
    spot.direction = {0, -1, 0};
    spot.coneScale = 1.0f / (std::cos(0.3f) - std::cos(0.6f));
    spot.coneOffset = -std::cos(0.6f) * spot.coneScale;
    WorldLight point;
    point.type = Light::Type::Point;
    point.position = {1, 2, 1};
    ShadowSettings settings;
    std::vector<ShadowLayer> layers;
    std::array<int, kMaxLights> first{};
    glm::vec4 splits;
    const View view = lookingFrom({0, 5, 12}, {0, 1, 0});
    // 3 + 1 + 6 + 6 = 16 layers: the last point light finds none left, and a second sun gets no cascades.
    planShadowLayers({sun(), spot, point, point, point, sun()}, view, kScene, {2.0f, 30.0f}, settings, layers,
                     first, splits);
    CHECK(layers.size() == kMaxShadowLayers);
    CHECK(first[0] == 0);
    CHECK(first[1] == 3);
    CHECK(first[2] == 4);
    CHECK(first[3] == 10);
    CHECK(first[4] == -1);
    CHECK(first[5] == -1);
    // The spot light's map holds its whole cone: a point on the cone's edge, 2 m down, is inside it.
    const glm::vec3 edge = spot.position + 2.0f * glm::vec3(std::sin(0.6f), -std::cos(0.6f), 0.0f);
    const glm::vec4 clip = layers[3].viewProjection * glm::vec4(edge, 1.0f);
    CHECK(std::abs(clip.x / clip.w) < 1.0f);
    CHECK(std::abs(clip.y / clip.w) < 1.0f);
    // Each point-light face sees its axis straight ahead.
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec4 ahead =
            layers[size_t(4 + f)].viewProjection * glm::vec4(point.position + axes[f], 1.0f);
        CHECK(std::abs(ahead.x / ahead.w) < 1e-4f);
        CHECK(std::abs(ahead.y / ahead.w) < 1e-4f);
    }
    // Nothing visible: no cascades (a view of empty space casts no directional shadow).
    planShadowLayers({sun()}, view, kScene, {INFINITY, -INFINITY}, settings, layers, first, splits);
    CHECK(layers.empty());
    CHECK(first[0] == -1);
}

TEST_CASE("shadow settings the renderer cannot honour are refused naming them", "[renderer][shadows]") {
    Capabilities caps;
    caps.deviceName = "a test device";
    caps.limits.maxTextureSize2D = 8192;
    caps.limits.maxTextureArrayLayers = 256;
    CHECK_NOTHROW(checkShadowSettings(ShadowSettings{}, caps));
    auto refused = [&](auto change, const char* named) {
        ShadowSettings s;
        change(s);
        CHECK_THROWS_WITH(checkShadowSettings(s, caps), Catch::Contains(named));
    };
    refused([](ShadowSettings& s) { s.mapSize = 0; }, "ShadowSettings::mapSize 0");
    refused([](ShadowSettings& s) { s.mapSize = 16384; }, "maxTextureSize2D of a test device");
    refused([](ShadowSettings& s) { s.cascades = 0; }, "ShadowSettings::cascades 0");
    refused([](ShadowSettings& s) { s.cascades = 5; }, "ShadowSettings::cascades 5");
    refused([](ShadowSettings& s) { s.filterRadius = 9; }, "ShadowSettings::filterRadius 9");
    refused([](ShadowSettings& s) { s.depthBiasSlope = NAN; }, "ShadowSettings::depthBiasConstant");
    refused([](ShadowSettings& s) { s.normalOffset = -1.0f; }, "ShadowSettings::normalOffset");
    refused([](ShadowSettings& s) { s.cascadeSplitLambda = 2.0f; }, "ShadowSettings::cascadeSplitLambda");
    refused([](ShadowSettings& s) { s.maxDistance = INFINITY; }, "ShadowSettings::maxDistance");
    caps.limits.maxTextureArrayLayers = 8;
    refused([](ShadowSettings&) {}, "a test device has only 8 array layers");
}
