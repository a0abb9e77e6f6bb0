#include "facet/frames_in_flight.hpp"

#include "facet/error.hpp"

namespace facet {

FramesInFlight::FramesInFlight(Device& device, uint32_t count, const std::string& name) {
    if (count == 0 || count > kMaxFramesInFlight)
        fail(ErrorCode::InvalidArgument, "frames in flight must be 1 to " +
                                             std::to_string(kMaxFramesInFlight) + ", not " +
                                             std::to_string(count));
    for (uint32_t i = 0; i < count; ++i)
        lists_.push_back(device.createCommandList(name + " " + std::to_string(i)));
    used_.assign(count, false);
}

CommandList& FramesInFlight::next() {
    current_ = started_ ? (current_ + 1) % count() : 0;
    started_ = true;
    CommandList& list = lists_[current_];
    if (used_[current_]) {
        if (!list.submitted())
            fail(ErrorCode::InvalidUsage, "FramesInFlight::next: frame list '" + std::to_string(current_) +
                                              "' was never submitted; submit each list next() returns");
        list.reset();
    }
    used_[current_] = true;
    return list;
}

} // namespace facet
