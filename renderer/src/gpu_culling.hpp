// Frustum culling on the GPU: a compute pass tests every opaque and masked record of a DrawList against the
// view and writes each batch's indirect draw (its instance count) and its range of the instance list. The CPU
// path (VisibleSet) is the reference it is tested against, and what devices without indirect first instances
// use.
#pragma once

#include "draw_list.hpp"
#include "facet/device.hpp"

#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

namespace facet::renderer::detail {

class GpuCulling {
public:
    GpuCulling(Device& device, const std::filesystem::path& shaderDir);

    // The records' bounds, the batches' draw templates and the instance list, again when the list's layout
    // changed; when only a pose did, the bounds alone, written into the same buffer.
    void prepare(const DrawList& list);
    // Zeroes the instance counts and culls, outside a render pass. No planes: everything is visible.
    void record(CommandList& commands, const std::array<glm::vec4, 6>* planes);

    const Buffer& draws() const { return draws_; }         // a DrawIndexedIndirectCommand per batch
    const Buffer& instances() const { return instances_; } // object ids, each batch's from its first instance
    static uint64_t drawOffset(uint32_t batch) {
        return uint64_t(batch) * sizeof(DrawIndexedIndirectCommand);
    }

private:
    // std430 mirror of shaders/cull_instances.glsl.
    struct CullRecord {
        glm::vec3 boundsMin;
        uint32_t objectId;
        glm::vec3 boundsMax;
        uint32_t batch;
    };

    Device& device_;
    Shader shader_;
    ComputePipeline pipeline_;
    uint64_t revision_ = ~0ull, layoutRevision_ = ~0ull;
    std::vector<CullRecord> recordScratch_;
    uint32_t recordCount_ = 0;
    Buffer records_, templates_, draws_, instances_;
};

} // namespace facet::renderer::detail
