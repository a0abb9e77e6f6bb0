#include "facet/capabilities.hpp"

#include <bit>

namespace facet {

const FormatCapabilities& Capabilities::format(Format format) const {
    static const FormatCapabilities none;
    const auto index = static_cast<size_t>(format);
    return index < formats.size() ? formats[index] : none;
}

bool Capabilities::supportsSampleCount(Format format, uint32_t samples) const {
    return std::has_single_bit(samples) && (this->format(format).sampleCountMask & samples) != 0;
}

bool Capabilities::supportsStorage(Format format) const {
    return this->format(format).storage;
}

std::vector<uint32_t> Capabilities::sampleCounts(Format format) const {
    std::vector<uint32_t> counts;
    for (uint32_t samples = 1; samples <= 64; samples *= 2)
        if (supportsSampleCount(format, samples)) counts.push_back(samples);
    return counts;
}

} // namespace facet
