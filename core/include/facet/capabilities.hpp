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

// What the device can do with one texture format, as its driver reports it.
struct FormatCapabilities {
    bool sampled = false; // read by shaders through a sampler (TextureUsage::Sampled)
    // Sampled through a sampler whose min, mag or mip filter is linear (comparison samplers aside: depth
    // formats compare and filter wherever they are sampled).
    bool linearFilter = false;
    bool renderTarget = false; // a colour or depth attachment (TextureUsage::RenderTarget)
    bool blend = false;        // a colour attachment that blends (BlendState::enable)
    bool storage = false;      // a storage texture (TextureUsage::Storage), with atomics for integer formats
    // Bit n set: 2^n samples supported as a render target (bit 0: one sample).
    uint32_t sampleCountMask = 0;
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
    // A per-instance vertex buffer may advance once every VertexBufferLayout::stepRate instances (a divisor
    // above 1: Vulkan's VK_EXT_vertex_attribute_divisor, OpenGL's glVertexArrayBindingDivisor), up to
    // maxVertexStepRate.
    bool vertexStepRate = false;
    uint32_t maxVertexStepRate = 1;
    // Indexed by Format; Undefined can do nothing.
    std::array<FormatCapabilities, kFormatCount> formats{};

    const FormatCapabilities& format(Format format) const;
    bool supportsSampleCount(Format format, uint32_t samples) const;
    bool supportsStorage(Format format) const;
    std::vector<uint32_t> sampleCounts(Format format) const;
};

} // namespace facet
