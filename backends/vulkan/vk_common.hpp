// Vulkan error handling and the Facet-to-Vulkan enum tables.
#pragma once

#include "facet/descriptions.hpp"

#include <vulkan/vulkan.h>

namespace facet::vk {

const char* resultName(VkResult result);
// Throws Error: out-of-memory results as OutOfMemory, device loss as DeviceLost, the rest as DeviceFailure.
[[noreturn]] void vkFailure(VkResult result, const char* what);
inline void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) vkFailure(result, what);
}

VkFormat vkFormat(Format format);
VkImageAspectFlags aspectsOf(Format format);
VkFormat vkVertexFormat(VertexFormat format);
VkCompareOp vkCompare(CompareOp op);
VkBlendFactor vkBlendFactor(BlendFactor factor);
VkBlendOp vkBlendOp(BlendOp op);
VkSamplerAddressMode vkWrap(WrapMode mode);
VkStencilOp vkStencilOp(StencilOp op);
VkImageViewType vkViewType(TextureType type);
VkPrimitiveTopology vkTopology(PrimitiveTopology topology);
VkSampleCountFlagBits vkSamples(uint32_t samples);

// A full memory barrier between everything before and everything after on the queue: what opens a command
// list, whose first commands may touch anything the lists submitted before it wrote.
void fullBarrier(VkCommandBuffer commands);
// A layout change of every mip level and layer of `image`, ordered after everything before on the queue.
void transitionLayout(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspects, VkImageLayout from,
                      VkImageLayout to);

} // namespace facet::vk
