// The scene prepared for drawing: one record per (mesh instance, primitive), records grouped into batches
// that share a primitive and a material (each batch one instanced draw; a skinned or morphed instance, whose
// vertices are its own, a batch of its own), every instance's transform in one
// storage buffer, and each batch's pipeline. Rebuilt only when the scene's revision or the shading options
// change.
#pragma once

#include "facet/renderer/scene.hpp"
#include "gpu_scene.hpp"
#include "mesh_deformer.hpp"
#include "scene_pipelines.hpp"

#include <vector>

namespace facet::renderer::detail {

enum class Pass : uint8_t { Opaque, Mask, Blend };

struct Batch {
    const GpuPrimitive* primitive;
    uint32_t primitiveIndex; // within its mesh
    int material;            // -1: the default material
    Pass pass;
    // KHR_materials_transmission: its draws see what the forward pass drew before them, so they come after
    // every opaque and masked one.
    bool transmissive = false;
    // The one mesh instance a deformed batch draws, whose positions, normals and tangents replace the
    // primitive's; null for batches that draw the primitive's own streams, instanced.
    const DeformedInstance* deformed = nullptr;
    // Its instances' transforms mirror (glTF: clockwise triangles face front), and its pipeline says so.
    bool mirrored = false;
    const MaterialPipeline* pipeline = nullptr;
    uint32_t order = 0; // rank by (pass, pipeline, material, primitive): the order that changes least state
};

// Where a batch's draws come in the forward pass: opaque (0), masked (1), transmissive (2; masked or not),
// blended (3, transmissive or not). The opaque image transmissive surfaces see is taken before stage 2.
inline uint32_t drawStage(const Batch& b) {
    return b.pass == Pass::Blend ? 3 : b.transmissive ? 2 : uint32_t(b.pass);
}

// Binds the vertex streams in `mask` (bit per Stream) and the index buffer a batch's draws read.
void bindGeometry(CommandList& commands, const Batch& batch, uint32_t mask);

struct DrawRecord {
    uint32_t batch;
    uint32_t objectId; // slot in the Objects buffer
    Bounds worldBounds;
};

class DrawList {
public:
    explicit DrawList(Device& device) : device_(device) {}

    // After Scene::touch(), or with a new scene: the records again, and the object slots whose transforms
    // changed written to the GPU. `gpu` and `deformer` must hold this scene's resources and pose.
    void prepare(const Scene& scene, const GpuScene& gpu, const MeshDeformer& deformer, bool newScene);
    // Each batch's pipeline for these options; recomputed only when they, the light count or the pipelines'
    // targets change.
    void choosePipelines(const Scene& scene, ScenePipelines& pipelines,
                         const std::vector<ShaderDefine>& shading, uint32_t lightCount);

    const std::vector<DrawRecord>& records() const { return records_; }
    const std::vector<Batch>& batches() const { return batches_; }
    const Buffer& objects() const { return objects_; }
    // The scene node each object id stands for.
    int objectNode(uint32_t objectId) const { return objectNodes_[objectId]; }
    uint64_t revision() const { return revision_; }
    // Bumped only when the batches were made again (meshes, materials or deformed instances changed), not
    // when a pose only moved objects: what depends on the batches alone keys on it.
    uint64_t layoutRevision() const { return layoutRevision_; }

private:
    void writeObjects(const std::vector<ObjectData>& objects);
    // The scene's structure as the batches saw it: per mesh instance its node, mesh and each primitive's
    // material and deformed instance.
    void layoutOf(const Scene& scene, const MeshDeformer& deformer, std::vector<uintptr_t>& out) const;
    // A pose-only change: the same records, with their transforms and bounds again.
    void repose(const Scene& scene);

    Device& device_;
    std::vector<DrawRecord> records_;
    std::vector<Batch> batches_;
    Buffer objects_; // ObjectData per mesh instance
    std::vector<ObjectData> objectShadow_;
    std::vector<ObjectData> objects_scratch_;
    std::vector<uintptr_t> layout_, layoutScratch_;
    uint64_t layoutRevision_ = 0;
    std::vector<int> objectNodes_;
    uint64_t revision_ = ~0ull;
    // The options the batches' pipelines were chosen for.
    bool pipelinesChosen_ = false;
    uint32_t chosenLightCount_ = 0;
    uint64_t chosenGeneration_ = 0;
    std::vector<ShaderDefine> chosenShading_;
};

} // namespace facet::renderer::detail
