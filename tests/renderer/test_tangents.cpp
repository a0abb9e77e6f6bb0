// Tangent generation (renderer/src/tangent_generation.cpp) on meshes whose MikkTSpace frames follow from the
// definitions by hand: the face tangent is the direction of increasing u, projected into the vertex normal's
// plane; the handedness is the orientation of (u, 1 - v); vertices are shared where their triangles agree and
// split where a mirrored mapping meets the unmirrored one.
#include "tangent_generation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace facet;
using namespace facet::renderer;
using renderer::detail::generateTangents;

namespace {

// A quad in the z = 0 plane facing +z, glTF's usual mapping: v runs down the image, so up the quad -v.
Primitive quad(float x0 = -1, float x1 = 1, float u0 = 0, float u1 = 1) {
    Primitive p;
    p.positions = {{x0, -1, 0}, {x1, -1, 0}, {x1, 1, 0}, {x0, 1, 0}};
    p.normals.assign(4, {0, 0, 1});
    p.uv0 = {{u0, 1}, {u1, 1}, {u1, 0}, {u0, 0}};
    p.indices = {0, 1, 2, 0, 2, 3};
    return p;
}

bool near(const glm::vec4& a, const glm::vec4& b) {
    return glm::length(a - b) < 1e-5f;
}

} // namespace

TEST_CASE("a quad's tangent is the direction of increasing u, right-handed with v up the image",
          "[tangents]") {
    Primitive p = quad();
    const auto r = generateTangents(p, 0);
    CHECK(r.generated);
    CHECK(r.splitVertices == 0);
    REQUIRE(p.tangents.size() == 4);
    // dP/du = +x; the bitangent cross(n, t) * w = +y points toward decreasing glTF v, up the image: w = +1.
    for (const glm::vec4& t : p.tangents) CHECK(near(t, {1, 0, 0, 1}));
    // The same quad mapped mirrored in u: dP/du = -x, and the orientation flips with it.
    Primitive mirrored = quad(-1, 1, 1, 0);
    generateTangents(mirrored, 0);
    for (const glm::vec4& t : mirrored.tangents) CHECK(near(t, {-1, 0, 0, -1}));
}

TEST_CASE("mirrored UVs split the vertices on the mirror seam, and only those", "[tangents]") {
    // Two quads side by side sharing the seam's two vertices (same position, normal and UV: u = 1 there), the
    // right one's u running back from 1 to 0: a mirrored half, as symmetric models are mapped.
    Primitive p;
    p.positions = {{-2, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-2, 1, 0}, {2, -1, 0}, {2, 1, 0}};
    p.normals.assign(6, {0, 0, 1});
    p.uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {0, 0}};
    p.uv1.assign(6, {0.5f, 0.5f});
    p.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    const auto r = generateTangents(p, 0);
    CHECK(r.splitVertices == 2);
    REQUIRE(p.positions.size() == 8);
    REQUIRE(p.tangents.size() == 8);
    CHECK(p.uv1.size() == 8); // every stream follows the copies
    // Left half, seam vertices included as its own: +x, w = +1.
    for (const uint32_t v : {0u, 1u, 2u, 3u}) CHECK(near(p.tangents[v], {1, 0, 0, 1}));
    // Right half: -x, w = -1, through copies of the seam vertices at the seam's position.
    for (size_t i = 6; i < 12; ++i) {
        const uint32_t v = p.indices[i];
        INFO("corner " << i << " vertex " << v);
        CHECK(v != 1u);
        CHECK(v != 2u);
        CHECK(near(p.tangents[v], {-1, 0, 0, -1}));
    }
    CHECK(p.positions[6] == p.positions[1]);
    CHECK(p.positions[7] == p.positions[2]);
}

TEST_CASE("a vertex shared by a smooth fold gets its faces' tangents projected into its normal's plane",
          "[tangents]") {
    // A roof: two faces rising 45 degrees to a ridge along z at x = 0, u running across it (from x = -1 to
    // x = 1), v along it; the ridge's normals the mean of the faces', straight up. Each face's dP/du climbs
    // or descends its slope; both project onto +x in the ridge's tangent plane, so the ridge keeps one vertex
    // with tangent +x, while the eaves keep their faces' slopes.
    Primitive p;
    const float s = std::sqrt(0.5f);
    p.positions = {{-1, 0, -1}, {0, 1, -1}, {0, 1, 1}, {-1, 0, 1}, {1, 0, -1}, {1, 0, 1}};
    p.normals = {{-s, s, 0}, {0, 1, 0}, {0, 1, 0}, {-s, s, 0}, {s, s, 0}, {s, s, 0}};
    p.uv0 = {{0, 1}, {0.5f, 1}, {0.5f, 0}, {0, 0}, {1, 1}, {1, 0}};
    p.indices = {0, 2, 1, 0, 3, 2, 1, 2, 5, 1, 5, 4};
    const auto r = generateTangents(p, 0);
    CHECK(r.generated);
    CHECK(r.splitVertices == 0);
    REQUIRE(p.tangents.size() == 6);
    CHECK(near(p.tangents[1], {1, 0, 0, p.tangents[1].w}));
    CHECK(near(p.tangents[2], {1, 0, 0, p.tangents[2].w}));
    CHECK(near(p.tangents[0], {s, s, 0, p.tangents[0].w}));  // up the left slope
    CHECK(near(p.tangents[4], {s, -s, 0, p.tangents[4].w})); // down the right one
    for (const glm::vec4& t : p.tangents) CHECK(t.w == p.tangents[0].w);
}

TEST_CASE("a mapping degenerate everywhere leaves no tangents, for the shader's own frame", "[tangents]") {
    Primitive p = quad();
    p.uv0.assign(4, {0.25f, 0.25f});
    const auto r = generateTangents(p, 0);
    CHECK(!r.generated);
    CHECK(p.tangents.empty());
    // No second set: nothing to generate from.
    Primitive q = quad();
    CHECK(!generateTangents(q, 1).generated);
    CHECK(q.tangents.empty());
    // One degenerate triangle among good ones: its lone vertex gets a tangent of its plane.
    Primitive r2 = quad();
    r2.positions.push_back({5, 5, 0});
    r2.normals.push_back({0, 0, 1});
    r2.uv0.push_back({0, 0});
    r2.indices.insert(r2.indices.end(), {3, 3, 4});
    const auto result = generateTangents(r2, 0);
    CHECK(result.fallbackVertices == 1);
    CHECK(std::abs(glm::dot(glm::vec3(r2.tangents[4]), glm::vec3(0, 0, 1))) < 1e-6f);
    CHECK(glm::length(glm::vec3(r2.tangents[4])) == Approx(1.0f));
}
