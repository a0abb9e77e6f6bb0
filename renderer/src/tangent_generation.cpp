#include "tangent_generation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace facet::renderer::detail {
namespace {

// Vertices with the same position, normal and texture coordinate are one vertex to MikkTSpace, whatever their
// indices.
struct WeldKey {
    float values[8];
    bool operator==(const WeldKey& other) const {
        return std::memcmp(values, other.values, sizeof values) == 0;
    }
};
struct WeldHash {
    size_t operator()(const WeldKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (const float f : k.values) {
            uint32_t bits;
            std::memcpy(&bits, &f, 4);
            h = (h ^ bits) * 1099511628211ull;
        }
        return size_t(h);
    }
};

struct UnionFind {
    std::vector<uint32_t> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

glm::vec3 projected(const glm::vec3& v, const glm::vec3& n) {
    return v - n * glm::dot(n, v);
}

glm::vec3 normalisedOrZero(const glm::vec3& v) {
    const float l = glm::length(v);
    return l > 0.0f && std::isfinite(l) ? v / l : glm::vec3(0.0f);
}

} // namespace

uint32_t appendVertexCopy(Primitive& p, uint32_t v) {
    auto copy = [v](auto& stream) {
        if (!stream.empty()) stream.push_back(stream[v]);
    };
    copy(p.positions), copy(p.normals), copy(p.tangents), copy(p.uv0), copy(p.uv1), copy(p.colors);
    copy(p.joints0), copy(p.joints1), copy(p.weights0), copy(p.weights1);
    for (MorphTarget& t : p.targets) copy(t.positions), copy(t.normals), copy(t.tangents);
    return uint32_t(p.positions.size() - 1);
}

TangentGeneration generateTangents(Primitive& p, uint32_t texCoord) {
    TangentGeneration result;
    const std::vector<glm::vec2>& uv = texCoord == 0 ? p.uv0 : p.uv1;
    const size_t vertexCount = p.positions.size();
    if (uv.size() != vertexCount || p.normals.size() != vertexCount || p.indices.size() < 3) return result;

    std::vector<uint32_t> welded(vertexCount);
    {
        std::unordered_map<WeldKey, uint32_t, WeldHash> ids;
        for (size_t v = 0; v < vertexCount; ++v) {
            WeldKey key{};
            std::memcpy(key.values, &p.positions[v], 12);
            std::memcpy(key.values + 3, &p.normals[v], 12);
            std::memcpy(key.values + 6, &uv[v], 8);
            welded[v] = ids.emplace(key, uint32_t(v)).first->second;
        }
    }

    // Per triangle: its tangent (the direction of increasing u, unit length) and orientation. MikkTSpace
    // takes v upward, as OpenGL's texture coordinates and every exporter do; glTF's v runs downward, so the
    // orientation is that of (u, 1 - v): the opposite sign of the area in glTF's own coordinates.
    const size_t triangles = p.indices.size() / 3;
    std::vector<glm::vec3> faceTangent(triangles);
    std::vector<float> orientation(triangles);
    std::vector<bool> degenerate(triangles);
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* i = &p.indices[3 * t];
        const glm::vec3 d1 = p.positions[i[1]] - p.positions[i[0]],
                        d2 = p.positions[i[2]] - p.positions[i[0]];
        const glm::vec2 s1 = uv[i[1]] - uv[i[0]], s2 = uv[i[2]] - uv[i[0]];
        const float area = s1.x * s2.y - s1.y * s2.x;
        const glm::vec3 tangent = normalisedOrZero((s2.y * d1 - s1.y * d2) * (area < 0.0f ? -1.0f : 1.0f));
        degenerate[t] = area == 0.0f || tangent == glm::vec3(0.0f) || welded[i[0]] == welded[i[1]] ||
                        welded[i[1]] == welded[i[2]] || welded[i[0]] == welded[i[2]] ||
                        glm::length(glm::cross(d1, d2)) == 0.0f;
        faceTangent[t] = tangent;
        orientation[t] = area < 0.0f ? 1.0f : -1.0f;
    }

    // Corners (3 t + c) of one welded vertex join a group across every edge that exactly two triangles of the
    // same orientation share; mirrored halves of a mesh meet at a seam of two groups.
    UnionFind groups(3 * triangles);
    {
        std::unordered_map<uint64_t, std::vector<uint32_t>> edges; // welded (low, high) -> triangles
        for (size_t t = 0; t < triangles; ++t) {
            if (degenerate[t]) continue;
            for (int c = 0; c < 3; ++c) {
                const uint32_t a = welded[p.indices[3 * t + c]], b = welded[p.indices[3 * t + (c + 1) % 3]];
                edges[uint64_t(std::min(a, b)) << 32 | std::max(a, b)].push_back(uint32_t(t));
            }
        }
        auto cornerAt = [&](uint32_t t, uint32_t weldedVertex) {
            for (uint32_t c = 0; c < 3; ++c)
                if (welded[p.indices[3 * t + c]] == weldedVertex) return 3 * t + c;
            return 3 * t;
        };
        for (const auto& [key, shared] : edges) {
            if (shared.size() != 2 || orientation[shared[0]] != orientation[shared[1]]) continue;
            for (const uint32_t v : {uint32_t(key >> 32), uint32_t(key & 0xffffffffu)})
                groups.unite(cornerAt(shared[0], v), cornerAt(shared[1], v));
        }
    }

    // A group's tangent: its corners' face tangents, each projected into the tangent plane of the vertex
    // normal and weighted by the corner's angle in that plane.
    std::vector<glm::vec3> sum(3 * triangles, glm::vec3(0.0f));
    for (size_t t = 0; t < triangles; ++t) {
        if (degenerate[t]) continue;
        for (uint32_t c = 0; c < 3; ++c) {
            const uint32_t v = p.indices[3 * t + c];
            const glm::vec3 n = normalisedOrZero(p.normals[v]);
            const glm::vec3 e1 =
                normalisedOrZero(projected(p.positions[p.indices[3 * t + (c + 1) % 3]] - p.positions[v], n));
            const glm::vec3 e2 =
                normalisedOrZero(projected(p.positions[p.indices[3 * t + (c + 2) % 3]] - p.positions[v], n));
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            sum[groups.find(uint32_t(3 * t + c))] += angle * normalisedOrZero(projected(faceTangent[t], n));
        }
    }

    // Each vertex keeps the group of its first corner; a corner of another group gets a copy of the vertex.
    p.tangents.assign(vertexCount, glm::vec4(0.0f));
    std::vector<int64_t> groupOf(vertexCount, -1);
    std::unordered_map<uint64_t, uint32_t> copies; // (vertex, group) -> the copy's index
    auto frame = [&](uint32_t group, uint32_t t, uint32_t v) {
        glm::vec3 tangent = normalisedOrZero(sum[group]);
        if (tangent == glm::vec3(0.0f)) tangent = normalisedOrZero(projected(faceTangent[t], p.normals[v]));
        return glm::vec4(tangent, orientation[t]);
    };
    for (size_t t = 0; t < triangles; ++t) {
        if (degenerate[t]) continue;
        result.generated = true;
        for (uint32_t c = 0; c < 3; ++c) {
            uint32_t& index = p.indices[3 * t + c];
            const uint32_t group = groups.find(uint32_t(3 * t + c));
            if (groupOf[index] < 0) {
                groupOf[index] = group;
                p.tangents[index] = frame(group, uint32_t(t), index);
            } else if (groupOf[index] != group) {
                const uint64_t key = uint64_t(index) << 32 | group;
                auto it = copies.find(key);
                if (it == copies.end()) {
                    const uint32_t copy = appendVertexCopy(p, index);
                    p.tangents[copy] = frame(group, uint32_t(t), index);
                    it = copies.emplace(key, copy).first;
                    ++result.splitVertices;
                }
                index = it->second;
            }
        }
    }
    if (!result.generated) {
        p.tangents.clear();
        return result;
    }
    // Vertices no usable triangle reaches: a unit vector of their tangent plane, handedness +1.
    for (size_t v = 0; v < vertexCount; ++v) {
        if (groupOf[v] >= 0) continue;
        const glm::vec3 n = normalisedOrZero(p.normals[v]);
        const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        p.tangents[v] = glm::vec4(normalisedOrZero(projected(axis, n)), 1.0f);
        ++result.fallbackVertices;
    }
    return result;
}

} // namespace facet::renderer::detail
