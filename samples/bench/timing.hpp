// Order statistics of frame times, shared by every measurement of facet-bench.
#pragma once

#include <algorithm>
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

} // namespace facet::bench
