// What the device can do, queried from the driver rather than assumed.
#pragma once

#include "facet/format.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace facet {

struct Limits {
    uint32_t maxTextureSize2D = 0;
    // The largest buffer the API accepts (Vulkan: also the largest memory heap). A smaller one can still
    // fail with ErrorCode::OutOfMemory when memory runs out.
    uint64_t maxBufferSize = 0;
    uint32_t maxTextureArrayLayers = 0;
    uint32_t maxColorAttachments = 0;
    uint32_t maxVertexAttributes = 0;
    uint64_t maxUniformBufferRange = 0;
    uint32_t uniformBufferOffsetAlignment = 0;
    uint32_t maxPushConstantBytes = 0;
    float maxSamplerAnisotropy = 1.0f;
};

struct Capabilities {
    std::string apiName;    // "OpenGL", "Vulkan"
    std::string apiVersion; // as the driver reports it
    std::string driver;
    std::string deviceName;
    Limits limits;
    bool timestamps = false;
    // 16-bit float arithmetic in shaders (float16_t), which the HALF_PRECISION shading variant needs.
    bool shaderFloat16 = false;
    // Bit n set: 2^n samples supported as a render target of that format (bit 0: one sample).
    std::array<uint32_t, 16> sampleCountMask{};

    bool supportsSampleCount(Format format, uint32_t samples) const;
    std::vector<uint32_t> sampleCounts(Format format) const;
};

} // namespace facet
