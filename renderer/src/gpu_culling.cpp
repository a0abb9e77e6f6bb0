#include "gpu_culling.hpp"

#include <cstddef>

namespace facet::renderer::detail {
namespace {

// std430 mirror of shaders/cull_instances.glsl's push constants (CullRecord is GpuCulling's).
struct Frustum {
    glm::vec4 planes[6];
    uint32_t recordCount;
};
constexpr uint32_t kGroupSize = 64;

} // namespace

GpuCulling::GpuCulling(Device& device, const std::filesystem::path& shaderDir)
    : device_(device), shader_(device.loadShader(shaderDir / "cull_instances.glsl")),
      pipeline_(device.createComputePipeline({&shader_, "instance culling"})) {}

void GpuCulling::prepare(const DrawList& list) {
    if (list.revision() == revision_ && draws_.valid()) return;
    revision_ = list.revision();
    const std::vector<Batch>& batches = list.batches();
    if (list.layoutRevision() == layoutRevision_ && records_.valid()) {
        // A pose moved objects: the same records and draws, their bounds written again in place.
        recordScratch_.clear();
        for (const DrawRecord& r : list.records())
            if (batches[r.batch].pass != Pass::Blend)
                recordScratch_.push_back({r.worldBounds.min, r.objectId, r.worldBounds.max, r.batch});
        if (!recordScratch_.empty())
            records_.upload(recordScratch_.data(), recordScratch_.size() * sizeof(CullRecord));
        return;
    }
    layoutRevision_ = list.layoutRevision();
    std::vector<DrawIndexedIndirectCommand> templates(batches.size());
    for (const DrawRecord& r : list.records())
        if (batches[r.batch].pass != Pass::Blend) ++templates[r.batch].firstInstance; // counts, for now
    uint32_t first = 0;
    for (size_t b = 0; b < batches.size(); ++b) {
        const uint32_t count = templates[b].firstInstance;
        templates[b] = {batches[b].primitive->indexCount, 0, 0, 0, first};
        first += count;
    }
    std::vector<CullRecord>& records = recordScratch_;
    records.clear();
    records.reserve(first);
    for (const DrawRecord& r : list.records())
        if (batches[r.batch].pass != Pass::Blend)
            records.push_back({r.worldBounds.min, r.objectId, r.worldBounds.max, r.batch});
    recordCount_ = uint32_t(records.size());
    auto make = [&](uint64_t bytes, BufferUsage usage, const char* name, const void* data = nullptr) {
        return device_.createBuffer({std::max<uint64_t>(bytes, 16), usage, name}, data);
    };
    records_ =
        make(records.size() * sizeof(CullRecord), BufferUsage::Storage, "cull records", records.data());
    const uint64_t drawBytes = templates.size() * sizeof(DrawIndexedIndirectCommand);
    templates_ = make(drawBytes, BufferUsage::TransferSrc, "indirect draw templates", templates.data());
    draws_ = make(drawBytes, BufferUsage::Storage | BufferUsage::Indirect | BufferUsage::TransferDst,
                  "culled indirect draws");
    instances_ = make(records.size() * sizeof(uint32_t), BufferUsage::Storage, "culled instances");
}

void GpuCulling::record(CommandList& cmd, const std::array<glm::vec4, 6>* planes) {
    cmd.copyBuffer(templates_, 0, draws_, 0, templates_.size());
    if (recordCount_ == 0) return;
    Frustum frustum{};
    for (size_t i = 0; i < 6; ++i) frustum.planes[i] = planes ? (*planes)[i] : glm::vec4(0, 0, 0, 1);
    frustum.recordCount = recordCount_;
    cmd.bindComputePipeline(pipeline_);
    cmd.bindStorageBuffer(0, 0, records_);
    cmd.bindStorageBuffer(0, 1, draws_);
    cmd.bindStorageBuffer(0, 2, instances_);
    cmd.pushConstants(&frustum, uint32_t(offsetof(Frustum, recordCount) + sizeof(uint32_t)));
    cmd.dispatch((recordCount_ + kGroupSize - 1) / kGroupSize);
}

} // namespace facet::renderer::detail
