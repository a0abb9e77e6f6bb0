// fitBounds (renderer/src/scene_renderer.cpp): the viewer's framing shows the whole box with its margin,
// whatever the box's shape, the aspect and the direction it is seen from, and no more than that.
#include "facet/renderer/scene_renderer.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace facet::renderer;

namespace {

// The largest |x| and |y| in NDC over the box's eight corners, seen through `view`.
float largestNdc(const View& view, const Bounds& b) {
    float largest = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 p{corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y,
                          corner & 4 ? b.max.z : b.min.z, 1.0f};
        const glm::vec4 clip = view.projection * view.view * p;
        REQUIRE(clip.w > 0); // in front of the camera
        REQUIRE(clip.z >= 0);
        REQUIRE(clip.z <= clip.w); // between the near and far planes
        largest = std::max({largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
    }
    return largest;
}

} // namespace

TEST_CASE("a fitted view shows every corner of tall, wide, flat and deep boxes with the margin and no more",
          "[renderer][framing]") {
    const Bounds boxes[] = {{glm::vec3(-0.1f, 0, -0.1f), glm::vec3(0.1f, 2, 0.1f)},  // a bottle
                            {glm::vec3(-3, -0.2f, -0.5f), glm::vec3(3, 0.2f, 0.5f)}, // a bench
                            {glm::vec3(-1, 0, -1), glm::vec3(1, 0.01f, 1)},          // a floor
                            {glm::vec3(10, 10, -40), glm::vec3(11, 11, 40)},         // a corridor, off centre
                            {glm::vec3(-1), glm::vec3(1)}};
    for (const Bounds& box : boxes)
        for (const float aspect : {16.0f / 9.0f, 1.0f, 9.0f / 16.0f})
            for (const auto& [yaw, pitch] :
                 {std::pair{0.3f, 0.3f}, std::pair{0.0f, 0.0f}, std::pair{2.5f, -0.8f}}) {
                const float largest = largestNdc(fitBounds(box, aspect, yaw, pitch), box);
                INFO("box " << box.min.x << "," << box.min.y << "," << box.min.z << " .. " << box.max.x << ","
                            << box.max.y << "," << box.max.z << ", aspect " << aspect << ", yaw " << yaw);
                // A corner lies on the margin (the fit is tight), none beyond it.
                CHECK(largest <= 0.95f + 1e-4f);
                CHECK(largest >= 0.95f - 1e-3f);
            }
}

TEST_CASE("the sphere framing at the viewer's old zoom cut a tall model that fitBounds shows whole",
          "[renderer][framing]") {
    const Bounds bottle{glm::vec3(-0.1f, 0, -0.1f), glm::vec3(0.1f, 2, 0.1f)};
    CHECK(largestNdc(frameBounds(bottle, 16.0f / 9.0f, 0.3f, 0.3f, 0.75f), bottle) > 1.0f);
    CHECK(largestNdc(fitBounds(bottle, 16.0f / 9.0f, 0.3f, 0.3f), bottle) < 1.0f);
}
