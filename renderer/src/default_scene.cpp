#include "facet/renderer/default_scene.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace facet::renderer {
namespace {

// A checker of two colours, `cells` squares a side.
Image checker(uint32_t size, uint32_t cells, glm::u8vec4 a, glm::u8vec4 b, const std::string& name) {
    Image img{name, size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const glm::u8vec4 c = ((x * cells / size + y * cells / size) % 2) ? a : b;
            for (int k = 0; k < 4; ++k) img.rgba[(size_t(y) * size + x) * 4 + size_t(k)] = c[k];
        }
    return img;
}

// A tangent-space normal map of round bumps (OpenGL convention: +Y up), `cells` a side.
Image bumps(uint32_t size, uint32_t cells) {
    Image img{"bumps", size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    const float cell = float(size) / float(cells);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const float u = std::fmod(float(x) + 0.5f, cell) / cell * 2.0f - 1.0f;
            const float v = std::fmod(float(y) + 0.5f, cell) / cell * 2.0f - 1.0f;
            const float r2 = u * u + v * v;
            glm::vec3 n{0, 0, 1};
            if (r2 < 0.81f)
                n = glm::normalize(
                    glm::vec3(u * 0.8f, -v * 0.8f, std::sqrt(1.0f - std::min(r2, 1.0f)) + 0.2f));
            const glm::vec3 encoded = n * 0.5f + 0.5f;
            for (int k = 0; k < 3; ++k)
                img.rgba[(size_t(y) * size + x) * 4 + size_t(k)] = uint8_t(std::lround(encoded[k] * 255.0f));
            img.rgba[(size_t(y) * size + x) * 4 + 3] = 255;
        }
    return img;
}

int addNode(Scene& s, const std::string& name, glm::vec3 t, int mesh = -1, int light = -1) {
    Node n;
    n.name = name;
    n.translation = t;
    n.mesh = mesh;
    n.light = light;
    s.nodes.push_back(n);
    s.roots.push_back(static_cast<int>(s.nodes.size() - 1));
    return static_cast<int>(s.nodes.size() - 1);
}

} // namespace

Primitive makeSphere(float radius, uint32_t segments, uint32_t rings) {
    Primitive p;
    for (uint32_t r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings), theta = v * glm::pi<float>();
        for (uint32_t s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments), phi = u * glm::two_pi<float>();
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                              -std::sin(theta) * std::sin(phi)};
            p.positions.push_back(n * radius);
            p.normals.push_back(n);
            // d(position)/du, pointing along increasing u; at the poles the formula still gives a unit
            // vector.
            p.tangents.emplace_back(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f);
            p.uv0.emplace_back(u, v);
        }
    }
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
            p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    for (const glm::vec3& v : p.positions) p.bounds.add(v);
    return p;
}

Scene makeDefaultScene() {
    Scene s;
    Mesh sphere{"sphere", {makeSphere(0.4f, 48, 24)}};
    for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 7; ++col) {
            Material m;
            m.name = "metallic " + std::to_string(row) + "/6, roughness " + std::to_string(col) + "/6";
            m.baseColorFactor = glm::vec4(0.9f, 0.55f, 0.2f, 1.0f);
            m.metallicFactor = float(row) / 6.0f;
            m.roughnessFactor = float(col) / 6.0f;
            s.materials.push_back(m);
            Mesh instance = sphere;
            instance.name = "sphere " + std::to_string(row) + "," + std::to_string(col);
            instance.primitives[0].material = static_cast<int>(s.materials.size() - 1);
            const std::string nodeName = instance.name;
            s.meshes.push_back(std::move(instance));
            addNode(s, nodeName, {(float(col) - 3.0f) * 1.0f, (6.0f - float(row)) * 1.0f + 0.6f, 0.0f},
                    static_cast<int>(s.meshes.size() - 1));
        }

    // The floor: a large quad with a tiled checker.
    s.images.push_back(checker(256, 8, {200, 200, 200, 255}, {90, 90, 95, 255}, "floor checker"));
    SceneTexture floorTexture{0, {}};
    floorTexture.sampler.maxAnisotropy = 8.0f;
    s.textures.push_back(floorTexture);
    Material floor;
    floor.name = "floor";
    floor.metallicFactor = 0.0f;
    floor.roughnessFactor = 0.8f;
    floor.baseColor.texture = 0;
    floor.baseColor.transform.scale = glm::vec2(4.0f);
    s.materials.push_back(floor);
    Primitive quad;
    const float e = 4.5f;
    quad.positions = {{-e, 0, -e}, {-e, 0, e}, {e, 0, e}, {e, 0, -e}};
    quad.normals.assign(4, {0, 1, 0});
    quad.tangents.assign(4, {1, 0, 0, 1});
    quad.uv0 = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.material = static_cast<int>(s.materials.size() - 1);
    for (const glm::vec3& v : quad.positions) quad.bounds.add(v);
    s.meshes.push_back({"floor", {quad}});
    addNode(s, "floor", {0, -0.2f, 1.5f}, static_cast<int>(s.meshes.size() - 1));

    // The textured, normal-mapped object: a larger sphere in front of the grid.
    s.images.push_back(checker(256, 8, {40, 110, 200, 255}, {230, 230, 230, 255}, "ball checker"));
    s.images.push_back(bumps(256, 8));
    s.textures.push_back({1, {}});
    s.textures.push_back({2, {}});
    Material ball;
    ball.name = "normal-mapped ball";
    ball.metallicFactor = 0.0f;
    ball.roughnessFactor = 0.35f;
    ball.baseColor.texture = 1;
    ball.normal.texture = 2;
    ball.baseColor.transform.scale = ball.normal.transform.scale = glm::vec2(2.0f, 1.0f);
    s.materials.push_back(ball);
    Mesh ballMesh{"ball", {makeSphere(0.9f, 64, 32)}};
    ballMesh.primitives[0].material = static_cast<int>(s.materials.size() - 1);
    s.meshes.push_back(std::move(ballMesh));
    addNode(s, "ball", {0.0f, 0.7f, 2.2f}, static_cast<int>(s.meshes.size() - 1));

    // Two lights: a sun (lux) from the upper left front, and a warm point light (candela) at the right.
    Light sun;
    sun.name = "sun";
    sun.intensity = 3.0f;
    s.lights.push_back(sun);
    Light lamp;
    lamp.name = "lamp";
    lamp.type = Light::Type::Point;
    lamp.color = {1.0f, 0.8f, 0.6f};
    lamp.intensity = 30.0f;
    s.lights.push_back(lamp);
    const int sunNode = addNode(s, "sun", {0, 0, 0}, -1, 0);
    s.nodes[static_cast<size_t>(sunNode)].rotation = glm::quat(glm::vec3(-0.7f, -0.5f, 0.0f));
    addNode(s, "lamp", {4.0f, 4.0f, 3.0f}, -1, 1);
    s.touch();
    return s;
}

} // namespace facet::renderer
