#include "hazard_tracker.hpp"

namespace facet::detail {
namespace {

constexpr Stages kGraphicsStages = Stages::DrawIndirect | Stages::VertexInput | Stages::VertexShader |
                                   Stages::FragmentShader | Stages::Attachments;
constexpr Accesses kGraphicsAccesses = Accesses::IndirectRead | Accesses::IndexRead | Accesses::VertexRead |
                                       Accesses::UniformRead | Accesses::SampledRead | Accesses::StorageRead |
                                       Accesses::StorageWrite | Accesses::AttachmentRead |
                                       Accesses::AttachmentWrite;

Accesses reads(Accesses a) {
    return static_cast<Accesses>(static_cast<uint32_t>(a) & ~static_cast<uint32_t>(kWriteAccesses));
}
Accesses writes(Accesses a) {
    return static_cast<Accesses>(static_cast<uint32_t>(a) & static_cast<uint32_t>(kWriteAccesses));
}

std::optional<Barrier> nonEmpty(const Barrier& b) {
    if (b.srcStages == Stages::None || b.dstStages == Stages::None) return std::nullopt;
    return b;
}

} // namespace

std::optional<Barrier> HazardTracker::use(std::span<const ResourceUse> uses, bool trackReads) {
    Barrier barrier;
    // First what this command must wait for, judged against the state before it...
    for (const ResourceUse& u : uses) {
        const auto it = states_.find(u.serial);
        if (it == states_.end()) continue;
        const State& s = it->second;
        const Accesses read = reads(u.access), write = writes(u.access);
        const bool writePending = s.writeStages != Stages::None;
        if (writePending && read != Accesses::None &&
            !(covers(s.visibleStages, u.stages) && covers(s.visibleAccess, read))) {
            barrier.srcStages |= s.writeStages, barrier.srcAccess |= s.writeAccess;
            barrier.dstStages |= u.stages, barrier.dstAccess |= read;
        }
        if (write != Accesses::None) {
            if (writePending) { // write after write
                barrier.srcStages |= s.writeStages, barrier.srcAccess |= s.writeAccess;
                barrier.dstStages |= u.stages, barrier.dstAccess |= write;
            }
            if (s.readStages != Stages::None) { // write after read: an execution dependency suffices
                barrier.srcStages |= s.readStages;
                barrier.dstStages |= u.stages, barrier.dstAccess |= write;
            }
        }
    }
    // ...then what it leaves behind.
    for (const ResourceUse& u : uses) {
        const Accesses read = reads(u.access), write = writes(u.access);
        auto it = states_.find(u.serial);
        if (it == states_.end()) {
            if (write == Accesses::None && !trackReads) continue;
            it = states_.emplace(u.serial, State{}).first;
        }
        State& s = it->second;
        if (read != Accesses::None) {
            s.visibleStages |= u.stages, s.visibleAccess |= read;
            s.readStages |= u.stages;
        }
        if (write != Accesses::None)
            s = {.writeStages = u.stages, .writeAccess = write, .readStages = Stages::None};
    }
    return nonEmpty(barrier);
}

std::optional<Barrier> HazardTracker::beforeRenderPass() {
    Barrier barrier;
    for (auto& [serial, s] : states_) {
        const bool writePending =
            s.writeStages != Stages::None &&
            !(covers(s.visibleStages, kGraphicsStages) && covers(s.visibleAccess, reads(kGraphicsAccesses)));
        const bool readsPending = !covers(s.readsBeforeGraphics, s.readStages);
        if (!writePending && !readsPending) continue;
        if (writePending) {
            barrier.srcStages |= s.writeStages, barrier.srcAccess |= s.writeAccess;
            s.visibleStages |= kGraphicsStages, s.visibleAccess |= reads(kGraphicsAccesses);
        }
        barrier.srcStages |= s.readStages;
        s.readsBeforeGraphics = s.readStages;
        barrier.dstStages |= kGraphicsStages, barrier.dstAccess |= kGraphicsAccesses;
    }
    return nonEmpty(barrier);
}

} // namespace facet::detail
