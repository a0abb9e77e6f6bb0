// facet-bench's compute section: the same dispatch workloads through Facet and written directly against each
// API, so that the ratio is what Facet's RHI (its checks, bindings and automatic barriers) costs.
#pragma once

#include "facet/facet.hpp"
#include "timing.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace facet::bench {

// `dispatches` empty dispatches of one workgroup per frame (bench_dispatch.glsl): the cost of a dispatch.
// `chains` dispatch -> draw pairs per frame (bench_chain*.glsl): each dispatch writes a quad into a buffer of
// its own that the draw after it, in a render pass of its own, reads as its vertex buffer. Facet places the
// barriers from what the commands declare; the raw baselines place by hand the one a careful renderer would.
struct ComputeWorkload {
    enum class Kind { Dispatch, Chain } kind = Kind::Dispatch;
    uint32_t count = 0;
    static constexpr uint32_t kChainTarget = 256; // the chain's RGBA8 target, square
};

struct ComputeResult {
    FrameTimes times;
    std::vector<uint8_t> image; // the chain's last frame, RGBA8 rows from the top; empty for dispatches
    uint32_t barriers = 0;      // Facet only: the barriers it placed in one frame
};

ComputeResult runComputeFacet(Backend backend, const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                              const std::filesystem::path& shaderDir);
// The shaders Facet's pipeline compiled for the backend: [0] the dispatch's or chain's compute shader,
// [1] the chain's draw.
ComputeResult runComputeRawGl(const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                              const std::vector<CompiledShader>& shaders);
ComputeResult runComputeRawVulkan(const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                                  const std::vector<CompiledShader>& shaders);

} // namespace facet::bench
