// Orders the commands of one command list by what each declares it reads and writes (docs/architecture.md,
// "Hazards"). Resources are known by their serials. A resource is tracked from the first command that writes
// it, or that reads it in a compute dispatch, so that lists with neither pay nothing.
#pragma once

#include "facet/detail/backend_interface.hpp"

#include <array>
#include <optional>
#include <span>
#include <unordered_map>

namespace facet::detail {

struct ResourceUse {
    uint64_t serial = 0;
    Stages stages = Stages::None;
    Accesses access = Accesses::None;
};

class HazardTracker {
public:
    // Records a command's uses and returns the barrier that must come before it, if any. `trackReads` adds
    // resources the command only reads (compute dispatches); other commands' reads matter only for
    // resources already tracked.
    std::optional<Barrier> use(std::span<const ResourceUse> uses, bool trackReads);
    // Before a render pass: barriers cannot go inside one, so every pending write is made visible to every
    // stage a draw or an attachment could touch it in, and every pending read is ordered before their writes.
    std::optional<Barrier> beforeRenderPass();
    // True while any resource is tracked: only then do draws need to declare their uses.
    bool active() const noexcept { return !states_.empty(); }
    void reset() { states_.clear(); }

private:
    // One entry per Stages bit (Stages::Attachments is the last).
    static constexpr size_t kStageCount = 7;
    struct State {
        Stages writeStages = Stages::None; // the last write not yet followed by a barrier to every reader
        Accesses writeAccess = Accesses::None;
        // Per stage, the accesses that write is visible to already: as a barrier makes it, for every access
        // of its destination in every stage of it, and not for pairs that two barriers covered separately.
        std::array<Accesses, kStageCount> visible{};
        Stages readStages = Stages::None; // reads since the last write, which a next write must wait for
        Stages readsBeforeGraphics = Stages::None; // those of them already ordered before graphics work
    };
    std::unordered_map<uint64_t, State> states_;
};

} // namespace facet::detail
