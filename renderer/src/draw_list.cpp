#include "draw_list.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <map>
#include <optional>
#include <tuple>

namespace facet::renderer::detail {
namespace {

// Changed object slots closer than this are written by one upload: uploads cost per call (Vulkan stages
// each one), bytes are cheap.
constexpr size_t kUploadMergeGap = 32;

// glTF: a node's mesh is drawn with clockwise front faces where its world transform has a negative
// determinant. Skinned vertices are placed by their joints, not the node: those are drawn as they are.
bool mirrors(const Scene& scene, int node) {
    return scene.nodes[size_t(node)].skin < 0 && glm::determinant(glm::mat3(scene.world(node))) < 0.0f;
}

} // namespace

void DrawList::layoutOf(const Scene& scene, const MeshDeformer& deformer, std::vector<uintptr_t>& out) const {
    out.clear();
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const int mesh = scene.nodes[n].mesh;
        if (mesh < 0) continue;
        out.push_back(n);
        out.push_back(uintptr_t(mesh));
        out.push_back(uintptr_t(intptr_t(scene.nodes[n].skin)));
        out.push_back(mirrors(scene, int(n)));
        const std::vector<Primitive>& primitives = scene.meshes[size_t(mesh)].primitives;
        for (uint32_t k = 0; k < primitives.size(); ++k) {
            out.push_back(uintptr_t(intptr_t(primitives[k].material)));
            out.push_back(reinterpret_cast<uintptr_t>(deformer.instance(int(n), k)));
        }
    }
}

void DrawList::repose(const Scene& scene) {
    std::vector<ObjectData>& objects = objects_scratch_;
    objects = objectShadow_;
    // Object slots and records in the order prepare made them: a node's slot, then its skinned slot (an
    // identity, unchanged), its records.
    size_t record = 0;
    for (size_t slot = 0; slot < objects.size(); ++slot) {
        const int node = objectNodes_[slot];
        if (slot > 0 && objectNodes_[slot - 1] == node) continue; // the skinned slot of the same node
        const glm::mat4& world = scene.world(node);
        objects[slot] = {world, glm::mat4(glm::inverseTranspose(glm::mat3(world)))};
        const size_t primitives = scene.meshes[size_t(scene.nodes[size_t(node)].mesh)].primitives.size();
        for (uint32_t k = 0; k < primitives; ++k, ++record)
            records_[record].worldBounds = scene.instanceBounds(node, k);
    }
    writeObjects(objects);
}

void DrawList::prepare(const Scene& scene, const GpuScene& gpu, const MeshDeformer& deformer, bool newScene) {
    if (!newScene && scene.revision() == revision_) return;
    revision_ = scene.revision();
    layoutOf(scene, deformer, layoutScratch_);
    if (!newScene && layoutScratch_ == layout_ && !records_.empty()) return repose(scene);
    std::swap(layout_, layoutScratch_);
    ++layoutRevision_;
    if (newScene) objectShadow_.clear();
    records_.clear();
    batches_.clear();
    objectNodes_.clear();
    pipelinesChosen_ = false;
    std::map<std::tuple<const GpuPrimitive*, int, const DeformedInstance*, bool>, uint32_t> batchOf;
    std::vector<ObjectData> objects;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const int mesh = scene.nodes[n].mesh;
        if (mesh < 0) continue;
        const glm::mat4& world = scene.world(int(n));
        const auto objectId = uint32_t(objects.size());
        objects.push_back({world, glm::mat4(glm::inverseTranspose(glm::mat3(world)))});
        objectNodes_.push_back(int(n));
        // Skinned vertices are deformed into world space: their draws place them by an identity.
        std::optional<uint32_t> skinnedObjectId;
        const std::vector<GpuPrimitive>& primitives = gpu.mesh(mesh);
        for (uint32_t k = 0; k < primitives.size(); ++k) {
            const GpuPrimitive& p = primitives[k];
            const DeformedInstance* deformed = deformer.instance(int(n), k);
            uint32_t id = objectId;
            if (deformed && deformed->skinned) {
                if (!skinnedObjectId) {
                    skinnedObjectId = uint32_t(objects.size());
                    objects.push_back({glm::mat4(1.0f), glm::mat4(1.0f)});
                    objectNodes_.push_back(int(n));
                }
                id = *skinnedObjectId;
            }
            // The scene's material, not the one at upload: a material variant may have switched it since.
            const int material = scene.meshes[size_t(mesh)].primitives[k].material;
            const bool mirrored = mirrors(scene, int(n));
            const auto [it, added] =
                batchOf.emplace(std::make_tuple(&p, material, deformed, mirrored), uint32_t(batches_.size()));
            if (added) {
                static const Material kDefault;
                const Material& m = material >= 0 ? scene.materials[size_t(material)] : kDefault;
                batches_.push_back({&p, k, material,
                                    m.alphaMode == AlphaMode::Opaque ? Pass::Opaque
                                    : m.alphaMode == AlphaMode::Mask ? Pass::Mask
                                                                     : Pass::Blend,
                                    m.type == "pbr" && m.transmissionFactor > 0.0f, deformed, mirrored});
            }
            records_.push_back({it->second, id, scene.instanceBounds(int(n), k)});
        }
    }
    writeObjects(objects);
}

void bindGeometry(CommandList& cmd, const Batch& b, uint32_t mask) {
    const GpuPrimitive& p = *b.primitive;
    for (uint32_t s = 0; s < StreamCount; ++s) {
        if (!(mask >> s & 1)) continue;
        if (b.deformed && (s == Position || s == Normal || s == Tangent))
            cmd.bindVertexBuffer(s, *b.deformed->vertices, b.deformed->streamOffset(Stream(s)));
        else
            cmd.bindVertexBuffer(s, p.streams[s]);
    }
    cmd.bindIndexBuffer(p.indices, IndexType::UInt32);
}

void DrawList::writeObjects(const std::vector<ObjectData>& objects) {
    const uint64_t bytes = std::max<size_t>(objects.size(), 1) * sizeof(ObjectData);
    if (!objects_.valid() || objects_.size() != bytes) {
        objects_ = device_.createBuffer({bytes, BufferUsage::Storage, "scene objects"});
        objectShadow_.clear();
    }
    auto changed = [&](size_t i) {
        return i >= objectShadow_.size() ||
               std::memcmp(&objects[i], &objectShadow_[i], sizeof(ObjectData)) != 0;
    };
    for (size_t i = 0; i < objects.size();) {
        if (!changed(i)) {
            ++i;
            continue;
        }
        size_t last = i;
        for (size_t j = i + 1; j < objects.size() && j <= last + kUploadMergeGap; ++j)
            if (changed(j)) last = j;
        objects_.upload(&objects[i], (last - i + 1) * sizeof(ObjectData), i * sizeof(ObjectData));
        i = last + 1;
    }
    objectShadow_ = objects;
}

void DrawList::choosePipelines(const Scene& scene, ScenePipelines& pipelines,
                               const std::vector<ShaderDefine>& shading, uint32_t lightCount) {
    if (pipelinesChosen_ && chosenLightCount_ == lightCount && chosenGeneration_ == pipelines.generation() &&
        chosenShading_ == shading)
        return;
    static const Material kDefault;
    auto materialOf = [&](const Batch& b) -> const Material& {
        return b.material >= 0 ? scene.materials[size_t(b.material)] : kDefault;
    };
    std::vector<MaterialVariant> variants;
    for (const Batch& b : batches_) {
        const GpuPrimitive& p = *b.primitive;
        variants.push_back(
            selectVariant(materialOf(b), {p.has(Tangent), p.has(Color), p.has(UV1)}, shading, lightCount));
        variants.back().mirrored = b.mirrored;
    }
    pipelines.prepare(variants); // every shader the scene needs, compiled in parallel
    std::map<const MaterialPipeline*, uint32_t> firstUse;
    for (size_t i = 0; i < batches_.size(); ++i) {
        Batch& b = batches_[i];
        const Material& m = materialOf(b);
        const GpuPrimitive& p = *b.primitive;
        b.pipeline = &pipelines.material(variants[i]);
        for (uint32_t s = 0; s < StreamCount; ++s)
            if ((b.pipeline->streams >> s & 1) && !p.has(Stream(s)))
                fail(ErrorCode::InvalidArgument, "a primitive of material '" + m.name + "' lacks the " +
                                                     kStreams[s].name + " its shader reads (location " +
                                                     std::to_string(s) + ")");
        firstUse.emplace(b.pipeline, uint32_t(firstUse.size()));
    }
    // Batches by pass, then pipeline, then material, then primitive: consecutive batches share the most.
    std::vector<uint32_t> byState(batches_.size());
    for (uint32_t i = 0; i < byState.size(); ++i) byState[i] = i;
    std::sort(byState.begin(), byState.end(), [&](uint32_t a, uint32_t b) {
        const Batch &x = batches_[a], &y = batches_[b];
        const uint32_t px = firstUse[x.pipeline], py = firstUse[y.pipeline];
        return std::tie(x.pass, px, x.material, a) < std::tie(y.pass, py, y.material, b);
    });
    for (uint32_t rank = 0; rank < byState.size(); ++rank) batches_[byState[rank]].order = rank;
    pipelinesChosen_ = true;
    chosenLightCount_ = lightCount;
    chosenGeneration_ = pipelines.generation();
    chosenShading_ = shading;
}

} // namespace facet::renderer::detail
