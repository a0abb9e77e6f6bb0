#include "facet/capabilities.hpp"

#include <bit>

namespace facet {

bool Capabilities::supportsSampleCount(Format format, uint32_t samples) const {
    if (!std::has_single_bit(samples)) return false;
    const auto index = static_cast<size_t>(format);
    return index < sampleCountMask.size() && (sampleCountMask[index] & samples) != 0;
}

bool Capabilities::supportsStorage(Format format) const {
    const auto index = static_cast<uint32_t>(format);
    return index < 32 && (storageFormatMask >> index & 1) != 0;
}

std::vector<uint32_t> Capabilities::sampleCounts(Format format) const {
    std::vector<uint32_t> counts;
    for (uint32_t samples = 1; samples <= 64; samples *= 2)
        if (supportsSampleCount(format, samples)) counts.push_back(samples);
    return counts;
}

} // namespace facet
