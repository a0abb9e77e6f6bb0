#include "vk_sync.hpp"

#include "vk_common.hpp"

namespace facet::vk {
namespace {

constexpr VkPipelineStageFlags2 kShaderStages = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kWrites = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
                                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
// Every stage and access a buffer can be touched in by a command: vertex, index and indirect reads, shader
// reads and writes, transfers.
constexpr VkPipelineStageFlags2 kBufferStages = VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                                                VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | kShaderStages |
                                                VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkAccessFlags2 kBufferReads = VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                                        VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT |
                                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT;

// Sampled by shaders and read by depth tests, written by neither.
constexpr ImageState depthReadOnly{
    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, kShaderStages | kDepthStages,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT};

ImageState restingState(const TextureDesc& desc) {
    if (hasAny(desc.usage, TextureUsage::Storage))
        return {VK_IMAGE_LAYOUT_GENERAL, kShaderStages,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    // The read-only depth layout needs the attachment usage (VUID-VkImageMemoryBarrier2-oldLayout-01210).
    if (hasAny(desc.usage, TextureUsage::Sampled) && hasAny(desc.usage, TextureUsage::RenderTarget) &&
        isDepthFormat(desc.format))
        return depthReadOnly;
    if (hasAny(desc.usage, TextureUsage::Sampled))
        return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    if (hasAny(desc.usage, TextureUsage::RenderTarget))
        return isDepthFormat(desc.format)
                   ? ImageState{VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kDepthStages,
                                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT}
                   : ImageState{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
            VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT};
}

} // namespace

ImageState imageState(const TextureDesc& desc, ImageUse use) {
    const ImageState resting = restingState(desc);
    ImageState state;
    switch (use) {
    case ImageUse::Resting:
        return resting;
    case ImageUse::ColorAttachment:
        state = {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
        break;
    case ImageUse::DepthAttachment:
        state = {VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kDepthStages,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
        break;
    case ImageUse::DepthReadOnly:
        state = depthReadOnly;
        break;
    case ImageUse::TransferSrc:
        state = {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT};
        break;
    case ImageUse::TransferDst:
        state = {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT};
        break;
    }
    return state;
}

VkImageSubresourceRange levelRange(const TextureDesc& desc, uint32_t mip, uint32_t layer) {
    const bool volume = desc.type == TextureType::Texture3D;
    return {aspectsOf(desc.format), mip, 1, volume ? 0 : layer, 1};
}

void Barriers::toUse(VkImage image, const TextureDesc& desc, ImageUse use,
                     const VkImageSubresourceRange& range) {
    const ImageState resting = imageState(desc, ImageUse::Resting), next = imageState(desc, use);
    // The transition back after the last use already ordered what a use in the resting state wrote.
    if (resting == next) return;
    between(image, range, resting, next);
}

void Barriers::toRest(VkImage image, const TextureDesc& desc, ImageUse use,
                      const VkImageSubresourceRange& range) {
    between(image, range, imageState(desc, use), imageState(desc, ImageUse::Resting));
}

void Barriers::between(VkImage image, const VkImageSubresourceRange& range, const ImageState& from,
                       const ImageState& to) {
    if (from == to && (from.access & kWrites) == 0) return;
    VkImageMemoryBarrier2& b = images_[imageCount_++];
    b = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = from.stages;
    // Reads before a write need only wait: an execution dependency, no access.
    b.srcAccessMask = from.access & kWrites;
    b.dstStageMask = to.stages;
    b.dstAccessMask = to.access;
    b.oldLayout = from.layout;
    b.newLayout = to.layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = range;
}

void Barriers::beforeBufferTransfer() {
    memory_.srcStageMask |= kBufferStages;
    memory_.srcAccessMask |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    memory_.dstStageMask |= VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    memory_.dstAccessMask |= VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
}

void Barriers::afterBufferTransfer() {
    memory_.srcStageMask |= VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    memory_.srcAccessMask |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
    memory_.dstStageMask |= kBufferStages | VK_PIPELINE_STAGE_2_HOST_BIT;
    memory_.dstAccessMask |= kBufferReads | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                             VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_READ_BIT;
}

void Barriers::afterShaders() {
    memory_.srcStageMask |= VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT |
                            VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    memory_.srcAccessMask |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    memory_.dstStageMask |= kBufferStages;
    memory_.dstAccessMask |= kBufferReads | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT |
                             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
}

void Barriers::record(VkCommandBuffer commands) {
    const bool memory = memory_.srcStageMask != 0;
    if (!memory && imageCount_ == 0) return;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = memory ? 1 : 0;
    dependency.pMemoryBarriers = &memory_;
    dependency.imageMemoryBarrierCount = imageCount_;
    dependency.pImageMemoryBarriers = images_.data();
    vkCmdPipelineBarrier2(commands, &dependency);
    imageCount_ = 0;
    memory_ = {VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
}

} // namespace facet::vk
