#include "facet/renderer/scene.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::renderer {

void selectMaterialVariant(Scene& scene, const std::string& name) {
    uint32_t variant = 0;
    if (!name.empty()) {
        const auto it = std::find(scene.materialVariants.begin(), scene.materialVariants.end(), name);
        if (it == scene.materialVariants.end()) {
            std::string known;
            for (const std::string& v : scene.materialVariants)
                known += (known.empty() ? "'" : ", '") + v + "'";
            fail(ErrorCode::InvalidArgument, "no material variant '" + name + "'; the scene has " +
                                                 (known.empty() ? std::string("none") : known));
        }
        variant = uint32_t(it - scene.materialVariants.begin());
    }
    for (Mesh& mesh : scene.meshes)
        for (Primitive& p : mesh.primitives) {
            if (p.variantMaterials.empty()) continue;
            p.material = p.baseMaterial;
            if (name.empty()) continue;
            for (const VariantMaterial& m : p.variantMaterials)
                if (m.variant == variant) p.material = m.material;
        }
    scene.touch();
}

bool Material::customDielectric() const {
    return ior != 1.5f || specularFactor != 1.0f || specularColorFactor != glm::vec3(1.0f) ||
           specular.present() || specularColor.present() || specularGlossiness;
}

glm::vec3 Material::dielectricF0Factor() const {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r * specularColorFactor;
}

glm::vec3 Material::absorption() const {
    if (std::isinf(attenuationDistance)) return glm::vec3(0.0f);
    return -glm::log(glm::max(attenuationColor, glm::vec3(1e-6f))) / attenuationDistance;
}

Bounds morphedBounds(const Primitive& p, const std::vector<float>& weights) {
    Bounds out = p.bounds;
    if (out.empty()) return out;
    for (size_t t = 0; t < p.targets.size() && t < weights.size(); ++t) {
        const Bounds& d = p.targets[t].positionBounds;
        if (d.empty() || weights[t] == 0.0f) continue;
        // p + w d over d in [min, max]: a negative weight swaps the ends.
        const glm::vec3 a = weights[t] * d.min, b = weights[t] * d.max;
        out.min += glm::min(a, b);
        out.max += glm::max(a, b);
    }
    return out;
}

Bounds Bounds::transformed(const glm::mat4& m) const {
    Bounds out;
    if (empty()) return out;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z};
        out.add(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
    return out;
}

glm::mat3 TextureTransform::matrix() const {
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Columns of T * R * S as KHR_texture_transform defines them (rotation counter-clockwise in UV space).
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

glm::mat4 Node::local() const {
    if (matrix) return *matrix;
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

const glm::mat4& Scene::world(int node) const {
    update();
    return world_.at(static_cast<size_t>(node));
}

void Scene::jointMatrices(int skin, std::vector<glm::mat4>& out) const {
    update();
    const Skin& s = skins.at(size_t(skin));
    out.resize(s.joints.size());
    for (size_t j = 0; j < s.joints.size(); ++j)
        out[j] = world_[size_t(s.joints[j])] * s.inverseBindMatrices[j];
}

Bounds Scene::worldBounds() const {
    update();
    return bounds_;
}

Bounds Scene::instanceBounds(int node, uint32_t primitive) const {
    update();
    const Node& n = nodes.at(size_t(node));
    return boundsOf(n, meshes.at(size_t(n.mesh)).primitives.at(primitive), world_[size_t(node)]);
}

Bounds Scene::boundsOf(const Node& n, const Primitive& p, const glm::mat4& world) const {
    const Bounds local = morphedBounds(p, n.weights);
    if (n.skin < 0 || p.joints0.empty()) return local.transformed(world);
    const Skin& skin = skins[size_t(n.skin)];
    Bounds out;
    for (size_t j = 0; j < skin.joints.size(); ++j)
        out.add(local.transformed(world_[size_t(skin.joints[j])] * skin.inverseBindMatrices[j]));
    return out;
}

void Scene::update() const {
    if (!dirty_ && world_.size() == nodes.size()) return;
    world_.assign(nodes.size(), glm::mat4(1.0f));
    bounds_ = Bounds();
    // Parents before children: walk down from the roots (the loader has rejected cycles). The stack is kept
    // between updates, so that an animated scene allocates nothing per frame.
    std::vector<std::pair<int, glm::mat4>>& stack = walk_;
    stack.clear();
    meshNodes_.clear();
    for (int r : roots) stack.emplace_back(r, glm::mat4(1.0f));
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        const Node& n = nodes[static_cast<size_t>(index)];
        world_[static_cast<size_t>(index)] = parent * n.local();
        if (n.mesh >= 0) meshNodes_.push_back(index);
        for (int c : n.children) stack.emplace_back(c, world_[static_cast<size_t>(index)]);
    }
    // After every world transform: a skinned instance's bounds come from its joints, wherever they are.
    for (const int self : meshNodes_) {
        const Node& n = nodes[size_t(self)];
        for (const Primitive& p : meshes[static_cast<size_t>(n.mesh)].primitives)
            bounds_.add(boundsOf(n, p, world_[size_t(self)]));
    }
    dirty_ = false;
    ++updates_;
}

} // namespace facet::renderer
