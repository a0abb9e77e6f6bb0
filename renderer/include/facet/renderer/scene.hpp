// The CPU-side scene: nodes with transforms, meshes, materials, images, cameras, lights and animations
// (glTF's model). World transforms and bounds are recomputed only after something changed.
#pragma once

#include "facet/descriptions.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace facet::renderer {

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    bool empty() const { return min.x > max.x; }
    void add(const glm::vec3& p) { min = glm::min(min, p), max = glm::max(max, p); }
    void add(const Bounds& b) {
        if (!b.empty()) add(b.min), add(b.max);
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    Bounds transformed(const glm::mat4& m) const;
};

// KHR_texture_transform: uv' = T * R * S * uv.
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;
    glm::vec2 scale{1.0f};
    glm::mat3 matrix() const;
};

struct TextureRef {
    int texture = -1; // index into Scene::textures; -1: none
    uint32_t texCoord = 0;
    TextureTransform transform;
    bool present() const { return texture >= 0; }
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct Material {
    std::string name;
    std::string type = "pbr"; // a registered MaterialType: "pbr", or "unlit" for KHR_materials_unlit
    glm::vec4 baseColorFactor{1.0f};
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    TextureRef baseColor, metallicRoughness, normal, occlusion, emissive;
    // KHR_materials_ior: the dielectric's index of refraction (1.5 gives glTF's F0 of 0.04; 0 is allowed and
    // makes F0 1).
    float ior = 1.5f;
    // KHR_materials_specular: the dielectric lobe's strength (its alpha map, `specular`, scales it) and F0's
    // colour (its RGB map, `specularColor`, in sRGB, scales it).
    float specularFactor = 1.0f;
    glm::vec3 specularColorFactor{1.0f};
    TextureRef specular, specularColor;
    // KHR_materials_clearcoat: a coat of ior 1.5 over the material, with its strength (`clearcoat`'s red
    // scales it), perceptual roughness (`clearcoatRoughness`'s green scales it) and a normal map of its own.
    float clearcoatFactor = 0.0f;
    float clearcoatRoughnessFactor = 0.0f;
    float clearcoatNormalScale = 1.0f;
    TextureRef clearcoat, clearcoatRoughness, clearcoatNormal;
    // KHR_materials_sheen: a cloth-like retro-reflective lobe over the material, its colour (the RGB of
    // `sheenColor`, sRGB, scales it; black: no sheen) and perceptual roughness (`sheenRoughness`'s alpha).
    glm::vec3 sheenColorFactor{0.0f};
    float sheenRoughnessFactor = 0.0f;
    TextureRef sheenColor, sheenRoughness;
    // KHR_materials_transmission: the share of the dielectric's diffuse lobe that is light let through the
    // surface instead (`transmission`'s red scales it; 0: none).
    float transmissionFactor = 0.0f;
    TextureRef transmission;
    // KHR_materials_volume: the thickness of the medium below the surface in the mesh's units
    // (`thickness`'s green scales it; 0: a thin wall), and how it absorbs: what is left of white light
    // after `attenuationDistance` (infinity: nothing absorbed) inside it.
    float thicknessFactor = 0.0f;
    TextureRef thickness;
    float attenuationDistance = std::numeric_limits<float>::infinity();
    glm::vec3 attenuationColor{1.0f};

    // KHR_materials_pbrSpecularGlossiness, read into the fields above: the diffuse colour as the base colour
    // (metallic 0), F0 as the specular colour (`specularColorFactor` = specular / 0.04, its map the
    // specular-glossiness texture), and roughness 1 - glossinessFactor x that map's alpha; the diffuse colour
    // gives up the specular colour's largest channel.
    bool specularGlossiness = false;
    float glossinessFactor = 1.0f;

    // Whether the dielectric lobe differs from glTF's core one: an ior other than 1.5 or
    // KHR_materials_specular with other than its defaults.
    bool customDielectric() const;
    // The dielectric F0 before maps: ((ior - 1) / (ior + 1))^2 times the specular colour factor, unclamped
    // (the shader clamps it to 1 after the colour map).
    glm::vec3 dielectricF0Factor() const;
    // KHR_materials_volume's absorption per unit length, -ln(attenuationColor) / attenuationDistance (a
    // colour channel of 0 absorbs everything within a millionth of that distance).
    glm::vec3 absorption() const;
};

// Decoded 8-bit RGBA pixels, rows from the top.
struct Image {
    std::string name;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

struct SceneTexture {
    int image = -1;
    SamplerDesc sampler;
};

// A morph target: per-vertex displacements added, scaled by the node's weight for it, to the base mesh.
struct MorphTarget {
    std::vector<glm::vec3> positions, normals, tangents; // empty where the target displaces nothing
    Bounds positionBounds; // of the position displacements, for the bounds of any weighting
};

// KHR_materials_variants: the material a primitive takes under a named variant of the file.
struct VariantMaterial {
    uint32_t variant = 0; // index into Scene::materialVariants
    int material = -1;
};

struct Primitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // empty only before the loader fills flat normals
    std::vector<glm::vec4> tangents; // xyz and handedness in w; empty: the shader derives a frame
    std::vector<glm::vec2> uv0, uv1;
    std::vector<glm::vec4> colors;
    // Skinning: up to eight joints a vertex, indices into the skin's joints with normalised weights (empty
    // when the primitive is not skinned; the second set only when the file gives JOINTS_1).
    std::vector<glm::uvec4> joints0, joints1;
    std::vector<glm::vec4> weights0, weights1;
    std::vector<MorphTarget> targets;
    std::vector<uint32_t> indices; // triangle list
    int material = -1;             // -1: the default material
    int baseMaterial = -1;         // with variantMaterials: the material under no variant, or an unmapped one
    std::vector<VariantMaterial> variantMaterials;
    Bounds bounds; // local
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

struct Camera {
    enum class Type : uint8_t { Perspective, Orthographic } type = Type::Perspective;
    std::string name;
    float yfov = 0.8f;                // radians
    std::optional<float> aspectRatio; // the viewport's when absent
    float znear = 0.01f;
    std::optional<float> zfar;      // infinite when absent
    float xmag = 1.0f, ymag = 1.0f; // orthographic half extents
};

// KHR_lights_punctual: lux for directional lights, candela for point and spot lights; they shine down -Z.
struct Light {
    enum class Type : uint8_t { Directional, Point, Spot } type = Type::Directional;
    std::string name;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f; // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.78539816f;
};

// glTF animation: a sampler maps times (seconds, strictly increasing) to keyframe values; a channel applies
// one sampler to one property of one node.
enum class Interpolation : uint8_t { Linear, Step, CubicSpline };
enum class AnimatedProperty : uint8_t { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;
    // `components` floats per key (3, 4 for a rotation quaternion as x, y, z, w, or the morph target count);
    // CUBICSPLINE keys hold an in-tangent, the value and an out-tangent, in that order.
    std::vector<float> values;
    uint32_t components = 0;
};

struct AnimationChannel {
    uint32_t sampler = 0;
    int node = -1;
    AnimatedProperty property = AnimatedProperty::Translation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f; // the last key's time over all samplers: animations start at t = 0
};

// glTF skins: the joints are nodes; a joint's matrix, world(joint) x inverse bind matrix, takes a vertex from
// the mesh's bind space to world space (the skinned node's own transform is not used, as glTF specifies).
struct Skin {
    std::string name;
    std::vector<int> joints;
    std::vector<glm::mat4> inverseBindMatrices; // one per joint; identities when the file gives none
};

struct Node {
    std::string name;
    int parent = -1;
    std::vector<int> children;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix; // set when the node gives a matrix instead of TRS
    std::vector<float> weights;      // morph target weights: the node's, else its mesh's defaults
    int mesh = -1, camera = -1, light = -1, skin = -1;
    glm::mat4 local() const;
};

// `p`'s bind-space bounds under morph `weights` (one per target; missing ones count as zero).
Bounds morphedBounds(const Primitive& p, const std::vector<float>& weights);

class Scene {
public:
    std::vector<Node> nodes;
    std::vector<int> roots;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Image> images;
    std::vector<SceneTexture> textures;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Animation> animations;
    std::vector<Skin> skins;
    std::vector<std::string> materialVariants; // KHR_materials_variants' names, in the file's order

    // Call after changing nodes, roots or materials: transforms are recomputed, and renderers upload what
    // changed. Without it a renderer treats the scene as static and uploads nothing for it.
    void touch() {
        dirty_ = true;
        ++revision_;
    }
    uint64_t revision() const { return revision_; }
    const glm::mat4& world(int node) const;
    // Skin `skin`'s joint matrices as the scene is posed now: world(joint) x its inverse bind matrix.
    void jointMatrices(int skin, std::vector<glm::mat4>& out) const;
    // Of every mesh instance; a morphed one's grown by each target's displacements under its weight, a
    // skinned one's as the union of those bounds under each of its joint matrices (a skinned vertex is a
    // weighted mean of its joints' images, so it lies within them).
    Bounds worldBounds() const;
    // Of one mesh instance's primitive (`node`'s mesh's primitive `primitive`), in the same way.
    Bounds instanceBounds(int node, uint32_t primitive) const;
    uint64_t transformUpdates() const { return updates_; }

private:
    void update() const;
    Bounds boundsOf(const Node& node, const Primitive& primitive, const glm::mat4& world) const;
    mutable std::vector<glm::mat4> world_;
    mutable std::vector<std::pair<int, glm::mat4>> walk_;
    mutable std::vector<int> meshNodes_; // the nodes with a mesh the walk from the roots reached
    mutable Bounds bounds_;
    mutable bool dirty_ = true;
    mutable uint64_t updates_ = 0;
    uint64_t revision_ = 0;
};

// Gives every primitive with variantMaterials its material under the KHR_materials_variants variant `name`
// (its baseMaterial where it maps none, or for ""), and touches the scene; primitives without mappings keep
// theirs. Throws Error(InvalidArgument) naming the variants there are for an unknown name.
void selectMaterialVariant(Scene& scene, const std::string& name);

} // namespace facet::renderer
