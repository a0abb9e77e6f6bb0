// Skinning and morph targets on the GPU, once per pose: a compute pass (shaders/deform_vertices.glsl), one
// dispatch per deformable primitive covering all its instances, writes each skinned or morphed mesh
// instance's positions, normals and tangents into a range of its own, which the forward and shadow draws bind
// in place of the primitive's streams. Deforming before the passes rather than
// in their vertex shaders skins a vertex once however many shadow layers draw it, and keeps skinning out of
// the material variants: a scene without skins or targets records nothing here.
#pragma once

#include "facet/device.hpp"
#include "facet/renderer/scene.hpp"
#include "material_slots.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace facet::renderer::detail {

// A primitive's deformation inputs, made once per scene.
struct DeformSource {
    uint32_t vertexCount = 0;
    Buffer vertices;        // SourceVertex per vertex
    Buffer skin;            // SkinVertex per vertex; invalid without JOINTS_0
    Buffer displacements;   // of every target, for the attributes in displaced
    uint32_t displaced = 0; // kMorphPositions | kMorphNormals | kMorphTangents
    uint32_t displacedAttributes = 0;
    uint32_t targetCount = 0;
    bool secondJointSet = false, tangents = false;
};

// One mesh instance's primitive as deformed by its node's pose.
struct DeformedInstance {
    int node = -1;
    uint32_t primitive = 0;
    // Skinned vertices are in world space (the joint matrices place them, not the node); morphed-only ones
    // in the node's.
    bool skinned = false;
    const DeformSource* source = nullptr;
    // The buffer of every instance's deformed streams, and where this one's start: positions, then normals,
    // then tangents, tightly packed.
    const Buffer* vertices = nullptr;
    uint64_t firstByte = 0;
    uint32_t jointOffset = 0, jointCount = 0, targetOffset = 0, targetCount = 0;

    // Where a draw finds the stream in `vertices`; only Position, Normal and Tangent are deformed.
    uint64_t streamOffset(Stream stream) const;
};

class MeshDeformer {
public:
    MeshDeformer(Device& device, std::filesystem::path shaderDir);

    // With a new scene: each deformable primitive's inputs, and an instance per mesh instance that deforms
    // (a primitive with morph targets, or with joints on a node with a skin), posed as the scene is now.
    void upload(const Scene& scene);
    // After Scene::touch(): the joint matrices and active targets of the pose now, for the next record.
    void pose(const Scene& scene);
    // The dispatches of a pose not recorded yet, outside a render pass; nothing otherwise.
    // Returns the instances deformed.
    uint32_t record(CommandList& commands);

    // (node, primitive)'s instance, or null when that primitive draws its own streams.
    const DeformedInstance* instance(int node, uint32_t primitive) const;
    const std::vector<DeformedInstance>& instances() const { return instances_; }

private:
    void makeInstances(const Scene& scene);

    Device& device_;
    std::filesystem::path shaderDir_;
    std::optional<Shader> shader_; // made for the first scene that deforms
    std::optional<ComputePipeline> pipeline_;
    std::vector<std::vector<std::optional<DeformSource>>> sources_; // by mesh, then primitive
    std::vector<DeformedInstance> instances_; // the instances of one primitive side by side
    struct Dispatch {
        const DeformSource* source;
        uint32_t firstInstance, instanceCount;
    };
    std::vector<Dispatch> dispatches_;
    std::vector<int> firstInstance_; // by node: the index of its first primitive's entry in instanceOf_
    std::vector<int> instanceOf_;    // per (node with a mesh, primitive): index into instances_, or -1
    std::vector<std::pair<int, int>> shape_; // (mesh, skin) of each node the instances were made for
    std::vector<glm::mat4> joints_, jointScratch_;
    std::vector<std::pair<uint32_t, float>> targets_;
    struct InstanceData {
        uint32_t skinned, jointOffset, jointCount, targetOffset, targetCount, firstFloat;
    };
    std::vector<InstanceData> instanceData_;
    Buffer vertices_, jointBuffer_, targetBuffer_, instanceBuffer_, unused_;
    bool pending_ = false;
};

} // namespace facet::renderer::detail
