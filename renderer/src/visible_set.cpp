#include "visible_set.hpp"

#include <algorithm>
#include <bit>

namespace facet::renderer::detail {
namespace {

// A float's bits, reordered so that unsigned comparison orders them as the floats.
uint32_t orderedBits(float value) {
    const auto bits = std::bit_cast<uint32_t>(value);
    return bits & 0x80000000u ? ~bits : bits | 0x80000000u;
}

} // namespace

std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& m) {
    const glm::vec4 r0{m[0][0], m[1][0], m[2][0], m[3][0]}, r1{m[0][1], m[1][1], m[2][1], m[3][1]},
        r2{m[0][2], m[1][2], m[2][2], m[3][2]}, r3{m[0][3], m[1][3], m[2][3], m[3][3]};
    return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
}

bool intersects(const std::array<glm::vec4, 6>& planes, const Bounds& b) {
    for (const glm::vec4& p : planes) {
        const glm::vec3 far{p.x >= 0 ? b.max.x : b.min.x, p.y >= 0 ? b.max.y : b.min.y,
                            p.z >= 0 ? b.max.z : b.min.z};
        if (glm::dot(glm::vec3(p), far) + p.w < 0) return false;
    }
    return true;
}

void VisibleSet::build(const DrawList& list, const View& view, bool frustumCulling, bool instancing,
                       bool gpuCulled) {
    const std::vector<DrawRecord>& records = list.records();
    const std::vector<Batch>& batches = list.batches();
    items_.clear();
    culled_ = gpuCulled_ = 0;
    if (gpuCulled)
        for (uint32_t b = 0; b < batches.size(); ++b)
            if (batches[b].pass != Pass::Blend)
                items_.push_back({uint64_t(drawStage(batches[b])) << 62 | uint64_t(batches[b].order) << 32,
                                  kBatchItem | b});
    const std::array<glm::vec4, 6> planes = frustumPlanes(view.projection * view.view);
    // The view-space depth of a box's centre is one row of the view matrix dotted with it.
    const glm::vec4 depthRow{-view.view[0][2], -view.view[1][2], -view.view[2][2], -view.view[3][2]};
    for (uint32_t i = 0; i < records.size(); ++i) {
        const DrawRecord& r = records[i];
        if (gpuCulled && batches[r.batch].pass != Pass::Blend) {
            ++gpuCulled_;
            continue;
        }
        if (frustumCulling && !intersects(planes, r.worldBounds)) {
            ++culled_;
            continue;
        }
        const uint32_t depth = orderedBits(glm::dot(depthRow, glm::vec4(r.worldBounds.center(), 1.0f)));
        const Batch& b = batches[r.batch];
        // Stage first; opaque, masked and transmissive by batch (state), then front to back; blended back to
        // front, then by batch so that neighbours of one batch still merge.
        const uint64_t pass = uint64_t(drawStage(b)) << 62;
        items_.push_back({b.pass == Pass::Blend ? pass | uint64_t(~depth) << 30 | b.order
                                                : pass | uint64_t(b.order) << 32 | depth,
                          i});
    }
    std::sort(items_.begin(), items_.end());
    draws_.clear();
    objectIds_.clear();
    for (const Item& item : items_) {
        if (item.record & kBatchItem) {
            draws_.push_back({item.record & ~kBatchItem, 0, 0, true});
            continue;
        }
        const DrawRecord& r = records[item.record];
        const auto instance = uint32_t(objectIds_.size());
        objectIds_.push_back(r.objectId);
        if (instancing && !draws_.empty() && draws_.back().batch == r.batch && !draws_.back().indirect)
            ++draws_.back().instanceCount;
        else
            draws_.push_back({r.batch, instance, 1});
    }
    seeThroughStart_ = uint32_t(draws_.size());
    while (seeThroughStart_ > 0 && drawStage(batches[draws_[seeThroughStart_ - 1].batch]) >= 2)
        --seeThroughStart_;
}

void InstanceBuffer::reserve(size_t count) {
    const uint64_t bytes = std::max<size_t>(count, 1) * sizeof(uint32_t);
    if (buffer_.valid() && buffer_.size() >= bytes) return;
    buffer_ = device_.createBuffer({bytes, BufferUsage::Storage, name_});
    written_.clear();
}

void InstanceBuffer::write(const std::vector<uint32_t>& ids) {
    reserve(ids.size());
    size_t first = 0, last = ids.size();
    if (written_.size() == ids.size()) {
        while (first < ids.size() && ids[first] == written_[first]) ++first;
        while (last > first && ids[last - 1] == written_[last - 1]) --last;
        if (first == last) return; // unchanged: no copy either
    }
    if (first < last)
        buffer_.upload(ids.data() + first, (last - first) * sizeof(uint32_t), first * sizeof(uint32_t));
    written_.assign(ids.begin(), ids.end());
}

} // namespace facet::renderer::detail
