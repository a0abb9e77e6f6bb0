// Several command lists used in turn, so that the CPU records frame n+1 while the GPU still runs frame n.
// Each list is waited for only when its turn comes again: with N lists, at most N frames are in flight.
//
//   FramesInFlight frames(device, 2);
//   while (running) {
//       CommandList& commands = frames.next(); // waits for the frame recorded into it N frames ago
//       ... record ...
//       device.submit(commands);
//   }
//
// Uploads need no ring of their own: Buffer::upload and Texture::upload are ordered after the work submitted
// before them on both backends, so a frame in flight still reads what it was recorded with.
#pragma once

#include "facet/command_list.hpp"
#include "facet/device.hpp"

#include <string>
#include <vector>

namespace facet {

class FramesInFlight {
public:
    // 1 to kMaxFramesInFlight lists; Error(InvalidArgument) otherwise.
    FramesInFlight(Device& device, uint32_t count, const std::string& name = "frame");
    static constexpr uint32_t kMaxFramesInFlight = 4;

    // The next list in turn, recording: reset (waiting for its previous submission) when it was used before.
    CommandList& next();
    uint32_t count() const noexcept { return static_cast<uint32_t>(lists_.size()); }
    // Of the list next() returned last; 0 before the first call.
    uint32_t index() const noexcept { return current_; }

private:
    std::vector<CommandList> lists_;
    std::vector<bool> used_;
    uint32_t current_ = 0;
    bool started_ = false;
};

} // namespace facet
