#include "mesh_deformer.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <functional>

namespace facet::renderer::detail {
namespace {

// std430 mirrors of shaders/deform_vertices.glsl.
struct SourceVertex {
    glm::vec4 position, normal, tangent;
};
struct SkinVertex {
    glm::uvec4 joints0, joints1;
    glm::vec4 weights0, weights1;
};
struct ActiveTarget {
    uint32_t target;
    float weight;
};
struct Deformation {
    uint32_t vertexCount, flags, displacedAttributes, firstInstance, instanceCount;
};
constexpr uint32_t kSecondJointSet = 2, kTangents = 4, kMorphPositions = 8, kMorphNormals = 16,
                   kMorphTangents = 32;
constexpr uint32_t kGroupSize = 64;

bool deforms(const Node& node, const Primitive& p) {
    return !p.targets.empty() || (node.skin >= 0 && !p.joints0.empty());
}

template <class T>
Buffer storage(Device& device, const std::vector<T>& data, const std::string& name) {
    return device.createBuffer({data.size() * sizeof(T), BufferUsage::Storage, name}, data.data());
}

DeformSource makeSource(Device& device, const Primitive& p, const std::string& name) {
    DeformSource s;
    s.vertexCount = uint32_t(p.positions.size());
    s.tangents = !p.tangents.empty();
    s.secondJointSet = !p.joints1.empty();
    s.targetCount = uint32_t(p.targets.size());
    std::vector<SourceVertex> vertices(s.vertexCount);
    for (size_t v = 0; v < vertices.size(); ++v)
        vertices[v] = {glm::vec4(p.positions[v], 1.0f), glm::vec4(p.normals[v], 0.0f),
                       s.tangents ? p.tangents[v] : glm::vec4(0.0f)};
    s.vertices = storage(device, vertices, name + " deformation source");
    if (!p.joints0.empty()) {
        std::vector<SkinVertex> skin(s.vertexCount);
        for (size_t v = 0; v < skin.size(); ++v)
            skin[v] = {p.joints0[v], s.secondJointSet ? p.joints1[v] : glm::uvec4(0), p.weights0[v],
                       s.secondJointSet ? p.weights1[v] : glm::vec4(0.0f)};
        s.skin = storage(device, skin, name + " skin weights");
    }
    using Attribute = std::vector<glm::vec3> MorphTarget::*;
    const std::pair<uint32_t, Attribute> attributes[] = {{kMorphPositions, &MorphTarget::positions},
                                                         {kMorphNormals, &MorphTarget::normals},
                                                         {kMorphTangents, &MorphTarget::tangents}};
    std::vector<Attribute> displaced;
    for (const auto& [flag, attribute] : attributes)
        for (const MorphTarget& t : p.targets)
            if (!(t.*attribute).empty()) {
                s.displaced |= flag;
                displaced.push_back(attribute);
                break;
            }
    s.displacedAttributes = uint32_t(displaced.size());
    if (!displaced.empty()) {
        // A target that leaves a displaced attribute alone displaces it by zero.
        std::vector<glm::vec3> values(size_t(s.targetCount) * displaced.size() * s.vertexCount,
                                      glm::vec3(0.0f));
        for (size_t t = 0; t < p.targets.size(); ++t)
            for (size_t a = 0; a < displaced.size(); ++a) {
                const std::vector<glm::vec3>& d = p.targets[t].*displaced[a];
                if (!d.empty())
                    std::copy(d.begin(), d.end(),
                              values.begin() + (t * displaced.size() + a) * s.vertexCount);
            }
        s.displacements = storage(device, values, name + " morph displacements");
    }
    return s;
}

// Grows `buffer` to hold `data` (never shrinking it: poses change every frame, sizes rarely) and writes it.
template <class T>
void write(Device& device, Buffer& buffer, const std::vector<T>& data, const char* name) {
    const uint64_t bytes = data.size() * sizeof(T);
    if (bytes == 0) return;
    if (!buffer.valid() || buffer.size() < bytes)
        buffer = device.createBuffer({bytes, BufferUsage::Storage, name});
    buffer.upload(data.data(), bytes);
}

} // namespace

uint64_t DeformedInstance::streamOffset(Stream stream) const {
    const uint64_t n = source->vertexCount;
    switch (stream) {
    case Position:
        return firstByte;
    case Normal:
        return firstByte + 12 * n;
    case Tangent:
        return firstByte + 24 * n;
    default:
        fail(ErrorCode::InvalidArgument, std::string("a deformed instance has no ") + kStreams[stream].name);
    }
}

MeshDeformer::MeshDeformer(Device& device, std::filesystem::path shaderDir)
    : device_(device), shaderDir_(std::move(shaderDir)) {}

void MeshDeformer::upload(const Scene& scene) {
    sources_.clear();
    instances_.clear();
    for (const Mesh& mesh : scene.meshes) {
        std::vector<std::optional<DeformSource>>& prims = sources_.emplace_back();
        for (const Primitive& p : mesh.primitives)
            prims.push_back(!p.targets.empty() || !p.joints0.empty()
                                ? std::optional(makeSource(device_, p, mesh.name))
                                : std::nullopt);
    }
    makeInstances(scene);
}

void MeshDeformer::makeInstances(const Scene& scene) {
    instances_.clear();
    dispatches_.clear();
    firstInstance_.assign(scene.nodes.size(), -1);
    instanceOf_.clear();
    shape_.clear();
    // Every (node, primitive) that deforms, then side by side by primitive: one dispatch covers them.
    struct Found {
        const DeformSource* source;
        int node;
        uint32_t primitive;
        size_t slot; // in instanceOf_
    };
    std::vector<Found> found;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        shape_.emplace_back(node.mesh, node.skin);
        if (node.mesh < 0) continue;
        firstInstance_[n] = int(instanceOf_.size());
        const std::vector<Primitive>& prims = scene.meshes[size_t(node.mesh)].primitives;
        for (uint32_t k = 0; k < prims.size(); ++k) {
            if (deforms(node, prims[k]))
                found.push_back({&*sources_[size_t(node.mesh)][k], int(n), k, instanceOf_.size()});
            instanceOf_.push_back(-1);
        }
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const Found& a, const Found& b) { return std::less<>()(a.source, b.source); });
    uint64_t bytes = 0;
    for (const Found& f : found) {
        const Node& node = scene.nodes[size_t(f.node)];
        instanceOf_[f.slot] = int(instances_.size());
        if (dispatches_.empty() || dispatches_.back().source != f.source)
            dispatches_.push_back({f.source, uint32_t(instances_.size()), 0});
        ++dispatches_.back().instanceCount;
        DeformedInstance& d = instances_.emplace_back();
        d.node = f.node;
        d.primitive = f.primitive;
        d.skinned =
            node.skin >= 0 && !scene.meshes[size_t(node.mesh)].primitives[f.primitive].joints0.empty();
        d.source = f.source;
        d.vertices = &vertices_;
        d.firstByte = bytes;
        // Positions and normals 12 bytes a vertex each, tangents 16; every instance's start 16-aligned.
        bytes += (uint64_t(f.source->vertexCount) * (f.source->tangents ? 40 : 24) + 15) / 16 * 16;
    }
    if (!instances_.empty()) {
        vertices_ =
            device_.createBuffer({bytes, BufferUsage::Storage | BufferUsage::Vertex, "deformed vertices"});
        if (!pipeline_) {
            shader_.emplace(device_.loadShader(shaderDir_ / "deform_vertices.glsl"));
            pipeline_.emplace(device_.createComputePipeline({&*shader_, "vertex deformation"}));
            unused_ = device_.createBuffer({64, BufferUsage::Storage, "deformation input not used"});
        }
    }
    pose(scene);
}

void MeshDeformer::pose(const Scene& scene) {
    bool sameShape = shape_.size() == scene.nodes.size();
    for (size_t n = 0; sameShape && n < shape_.size(); ++n)
        sameShape = shape_[n] == std::make_pair(scene.nodes[n].mesh, scene.nodes[n].skin);
    if (!sameShape) return makeInstances(scene);
    joints_.clear();
    targets_.clear();
    int posedNode = -1;
    uint32_t nodeJoints = 0, nodeJointCount = 0;
    for (DeformedInstance& d : instances_) {
        const Node& node = scene.nodes[size_t(d.node)];
        if (d.skinned && d.node != posedNode) {
            // The primitives of one node share its skin's matrices.
            scene.jointMatrices(node.skin, jointScratch_);
            nodeJoints = uint32_t(joints_.size());
            nodeJointCount = uint32_t(jointScratch_.size());
            joints_.insert(joints_.end(), jointScratch_.begin(), jointScratch_.end());
            posedNode = d.node;
        }
        d.jointOffset = d.skinned ? nodeJoints : 0;
        d.jointCount = d.skinned ? nodeJointCount : 0;
        d.targetOffset = uint32_t(targets_.size());
        for (uint32_t t = 0; t < d.source->targetCount && t < node.weights.size(); ++t)
            if (node.weights[t] != 0.0f) targets_.emplace_back(t, node.weights[t]);
        d.targetCount = uint32_t(targets_.size()) - d.targetOffset;
    }
    instanceData_.clear();
    for (const DeformedInstance& d : instances_)
        instanceData_.push_back({uint32_t(d.skinned), d.jointOffset, d.jointCount, d.targetOffset,
                                 d.targetCount, uint32_t(d.firstByte / 4)});
    write(device_, jointBuffer_, joints_, "joint matrices");
    static_assert(sizeof(std::pair<uint32_t, float>) == sizeof(ActiveTarget));
    write(device_, targetBuffer_, targets_, "active morph targets");
    write(device_, instanceBuffer_, instanceData_, "deformed instances");
    pending_ = !instances_.empty();
}

uint32_t MeshDeformer::record(CommandList& cmd) {
    if (!pending_) return 0;
    pending_ = false;
    const std::array<uint32_t, 3>& maxGroups = device_.capabilities().limits.maxComputeWorkGroupCount;
    cmd.pushDebugGroup("vertex deformation");
    cmd.bindComputePipeline(*pipeline_);
    cmd.bindStorageBuffer(0, 3, joints_.empty() ? unused_ : jointBuffer_);
    cmd.bindStorageBuffer(0, 4, targets_.empty() ? unused_ : targetBuffer_);
    cmd.bindStorageBuffer(0, 5, vertices_);
    cmd.bindStorageBuffer(0, 6, instanceBuffer_);
    for (const Dispatch& d : dispatches_) {
        const DeformSource& s = *d.source;
        const uint32_t groups = (s.vertexCount + kGroupSize - 1) / kGroupSize;
        if (groups == 0) continue;
        if (groups > maxGroups[0] || d.instanceCount > maxGroups[1])
            fail(ErrorCode::Unsupported, std::to_string(d.instanceCount) + " instances of a primitive of " +
                                             std::to_string(s.vertexCount) +
                                             " vertices are more than the device deforms in one dispatch (" +
                                             std::to_string(maxGroups[0] * kGroupSize) + " vertices, " +
                                             std::to_string(maxGroups[1]) + " instances)");
        const Deformation params{s.vertexCount,
                                 (s.secondJointSet ? kSecondJointSet : 0) | (s.tangents ? kTangents : 0) |
                                     s.displaced,
                                 s.displacedAttributes, d.firstInstance, d.instanceCount};
        cmd.bindStorageBuffer(0, 0, s.vertices);
        cmd.bindStorageBuffer(0, 1, s.skin.valid() ? s.skin : unused_);
        cmd.bindStorageBuffer(0, 2, s.displacements.valid() ? s.displacements : unused_);
        cmd.pushConstants(params);
        cmd.dispatch(groups, d.instanceCount);
    }
    cmd.popDebugGroup();
    return uint32_t(instances_.size());
}

const DeformedInstance* MeshDeformer::instance(int node, uint32_t primitive) const {
    if (node < 0 || size_t(node) >= firstInstance_.size() || firstInstance_[size_t(node)] < 0) return nullptr;
    const int i = instanceOf_[size_t(firstInstance_[size_t(node)]) + primitive];
    return i < 0 ? nullptr : &instances_[size_t(i)];
}

} // namespace facet::renderer::detail
