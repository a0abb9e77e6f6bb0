// Order statistics of frame times, shared by every measurement of facet-bench.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace facet::bench {

// The p-quantile (0..1) by nearest rank; 0 for no samples.
inline double percentile(std::vector<double> ms, double p) {
    if (ms.empty()) return 0.0;
    std::sort(ms.begin(), ms.end());
    return ms[std::min(ms.size() - 1, size_t(p * double(ms.size() - 1) + 0.5))];
}

struct FrameTimes {
    double median = 0, p10 = 0, p90 = 0;
};

inline FrameTimes summarize(const std::vector<double>& ms) {
    return {percentile(ms, 0.5), percentile(ms, 0.1), percentile(ms, 0.9)};
}

// The drawstress timing rule (shared/notes/bench-workloads.md): wall clock between consecutive frame starts,
// after `warmup` untimed frames, for `frames` frames. Drive a loop with it:
//   FrameClock clock(warmup, frames);
//   while (clock.nextFrame()) { draw frame clock.frame() }
class FrameClock {
public:
    FrameClock(uint32_t warmup, uint32_t frames) : warmup_(warmup), frames_(frames) {}
    // Marks the start of the next frame (the end of the previous one); false once the last measured frame has
    // ended.
    bool nextFrame() {
        const auto now = std::chrono::steady_clock::now();
        if (started_ && ++frame_ > warmup_)
            ms_.push_back(std::chrono::duration<double, std::milli>(now - last_).count());
        started_ = true;
        last_ = now;
        return frame_ < warmup_ + frames_;
    }
    uint32_t frame() const { return frame_; }
    FrameTimes times() const { return summarize(ms_); }

private:
    uint32_t warmup_, frames_, frame_ = 0;
    bool started_ = false;
    std::chrono::steady_clock::time_point last_;
    std::vector<double> ms_;
};

} // namespace facet::bench
