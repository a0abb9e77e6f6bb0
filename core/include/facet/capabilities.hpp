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
    uint32_t maxTextureSize3D = 0;
    uint32_t maxTextureSizeCube = 0;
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
    uint64_t maxStorageBufferRange = 0;
    uint32_t storageBufferOffsetAlignment = 0;
    // Compute: workgroups per dispatch on each axis, invocations per workgroup on each axis and in all, and
    // the bytes of `shared` variables one workgroup may use.
    std::array<uint32_t, 3> maxComputeWorkGroupCount{};
    std::array<uint32_t, 3> maxComputeWorkGroupSize{};
    uint32_t maxComputeWorkGroupInvocations = 0;
    uint32_t maxComputeSharedMemoryBytes = 0;
    // The most draws one indirect draw command may make (1 without multiDrawIndirect).
    uint32_t maxDrawIndirectCount = 0;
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
    // drawIndirect with a drawCount above 1.
    bool multiDrawIndirect = false;
    bool cubeArrays = false;     // TextureType::CubeArray
    bool depthClamp = false;     // DepthState::clamp
    bool depthBiasClamp = false; // a non-zero DepthState::biasClamp
    // drawIndirectCount: the draw count read from a buffer (Vulkan 1.2 core; OpenGL 4.6 or
    // GL_ARB_indirect_parameters).
    bool drawIndirectCount = false;
    // Indirect draws may start at a non-zero first instance, and gl_InstanceIndex counts from it (Vulkan:
    // drawIndirectFirstInstance; OpenGL: GL_ARB_shader_draw_parameters).
    bool indirectFirstInstance = false;
    // Bit n set: 2^n samples supported as a render target of that format (bit 0: one sample).
    std::array<uint32_t, 16> sampleCountMask{};
    // Bit per Format value: usable as a storage texture (TextureUsage::Storage).
    uint32_t storageFormatMask = 0;

    bool supportsSampleCount(Format format, uint32_t samples) const;
    bool supportsStorage(Format format) const;
    std::vector<uint32_t> sampleCounts(Format format) const;
};

} // namespace facet
