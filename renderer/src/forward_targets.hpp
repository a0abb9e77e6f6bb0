// The forward pass's own targets: HDR colour (multisampled when asked), its resolve, and depth, made once per
// size, sample count and format.
#pragma once

#include "facet/device.hpp"

namespace facet::renderer::detail {

struct ForwardTargets {
    static constexpr Format kDepthFormat = Format::D32_FLOAT;

    uint32_t width = 0, height = 0, samples = 0;
    Format hdrFormat = Format::Undefined;
    // With linear output the forward pass writes (or resolves) straight into the output: no HDR colour
    // target of its own when single-sampled, no resolve target when multisampled.
    bool linearOutput = false;
    Texture hdr, hdrResolved, depth;

    // True when the targets were made again (pipelines made for the old ones no longer fit).
    bool ensure(Device& device, uint32_t width, uint32_t height, uint32_t msaa, Format format, bool linear);
};

} // namespace facet::renderer::detail
