// The frame's part of a DrawList: records inside the view, in drawing order (opaque and masked by state, then
// front to back; blended back to front), and the draw calls that cover them, with consecutive instances of
// one batch merged into one instanced draw when instancing is on.
#pragma once

#include "draw_list.hpp"
#include "facet/renderer/scene_renderer.hpp"

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace facet::renderer::detail {

struct DrawCall {
    uint32_t batch;
    uint32_t firstInstance; // into objectIds()
    uint32_t instanceCount;
    bool indirect = false; // culled on the GPU: the batch's indirect draw, its instances in the GPU's list
};

// The six planes of a Vulkan-convention (depth 0..1) view-projection, as (n, d) with n.p + d >= 0 inside.
std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& viewProjection);
// False only when the box lies wholly outside one plane: partly visible boxes are kept.
bool intersects(const std::array<glm::vec4, 6>& planes, const Bounds& box);

class VisibleSet {
public:
    // Reuses its storage: after the first frame of a scene, building allocates nothing. With `gpuCulled`,
    // opaque and masked records are left to the GPU: each such batch becomes one indirect draw, in its place
    // in the order; blended ones, whose order the GPU's appends would not keep, stay here.
    void build(const DrawList& list, const View& view, bool frustumCulling, bool instancing, bool gpuCulled);

    const std::vector<DrawCall>& draws() const { return draws_; }
    // The object id of each drawn instance, in draw order: the Instances storage block.
    const std::vector<uint32_t>& objectIds() const { return objectIds_; }
    uint32_t culled() const { return culled_; }
    uint32_t gpuCulled() const { return gpuCulled_; } // records handed to the GPU's culling
    // The first draw of a transmissive or blended batch (draws().size() when none): the draws before it make
    // the opaque image transmissive surfaces see.
    uint32_t seeThroughStart() const { return seeThroughStart_; }

private:
    struct Item {
        uint64_t key;
        uint32_t record;
        bool operator<(const Item& other) const { return key < other.key; }
    };
    std::vector<Item> items_;
    std::vector<DrawCall> draws_;
    std::vector<uint32_t> objectIds_;
    uint32_t culled_ = 0, gpuCulled_ = 0, seeThroughStart_ = 0;
    static constexpr uint32_t kBatchItem = 0x80000000u; // an Item standing for a whole batch
};

// A storage buffer of object ids (the Instances block) that writes only the range where the ids differ from
// the last ones written, and makes a new buffer only when they outgrow it.
class InstanceBuffer {
public:
    InstanceBuffer(Device& device, const char* name) : device_(device), name_(name) {}
    // At least `count` ids' room, so that a buffer exists before the first write.
    void reserve(size_t count);
    void write(const std::vector<uint32_t>& ids);
    const Buffer& buffer() const { return buffer_; }

private:
    Device& device_;
    const char* name_;
    Buffer buffer_;
    std::vector<uint32_t> written_;
};

} // namespace facet::renderer::detail
