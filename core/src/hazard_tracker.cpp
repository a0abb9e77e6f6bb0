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

static_assert(static_cast<uint32_t>(Stages::Attachments) == 1u << 6,
              "HazardTracker::kStageCount follows Stages");

template <class Visible, class Each>
void forEachStage(Visible& visible, Stages stages, Each each) {
    for (size_t bit = 0; bit < visible.size(); ++bit)
        if (static_cast<uint32_t>(stages) >> bit & 1) each(visible[bit]);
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
        bool visible = true;
        forEachStage(s.visible, u.stages, [&](Accesses seen) { visible = visible && covers(seen, read); });
        if (writePending && read != Accesses::None && !visible) {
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
            forEachStage(s.visible, u.stages, [&](Accesses& seen) { seen |= read; });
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
        bool visible = true;
        forEachStage(s.visible, kGraphicsStages,
                     [&](Accesses seen) { visible = visible && covers(seen, reads(kGraphicsAccesses)); });
        const bool writePending = s.writeStages != Stages::None && !visible;
        const bool readsPending = !covers(s.readsBeforeGraphics, s.readStages);
        if (!writePending && !readsPending) continue;
        if (writePending) {
            barrier.srcStages |= s.writeStages, barrier.srcAccess |= s.writeAccess;
            forEachStage(s.visible, kGraphicsStages,
                         [](Accesses& seen) { seen |= reads(kGraphicsAccesses); });
        }
        barrier.srcStages |= s.readStages;
        s.readsBeforeGraphics = s.readStages;
        barrier.dstStages |= kGraphicsStages, barrier.dstAccess |= kGraphicsAccesses;
    }
    return nonEmpty(barrier);
}

} // namespace facet::detail
