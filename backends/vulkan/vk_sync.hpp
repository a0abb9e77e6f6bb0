// Where each image rests between commands, and the barriers that move part of it to what one command needs
// and back (docs/architecture.md, "The Vulkan backend"). Between commands every image is in its resting
// state, so a draw can sample any texture without knowing what was done to it before, and a command only ever
// transitions the subresources it touches.
#pragma once

#include "facet/descriptions.hpp"
#include "facet/limits.hpp"

#include <array>
#include <vulkan/vulkan.h>

namespace facet::vk {

// What a command does with (part of) an image; Resting is where it is between commands.
// DepthReadOnly: the depth attachment of a pass that declares it read-only, which its shaders may sample.
enum class ImageUse : uint8_t {
    Resting,
    ColorAttachment,
    DepthAttachment,
    DepthReadOnly,
    TransferSrc,
    TransferDst
};

// A layout with the stages and accesses that may touch the image while it is in it.
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    bool operator==(const ImageState&) const = default;
};

// Sampled images rest shader-readable (sampled depth attachments in the read-only depth layout, which a
// read-only depth attachment shares, so such a pass samples its own depth with no transition); storage images
// in the general layout (shaders write them in place); images only rendered to rest in their attachment
// layout. Every other use has its optimal layout, storage images' copies included.
ImageState imageState(const TextureDesc& desc, ImageUse use);

// Collects the barriers one command needs and records them as one vkCmdPipelineBarrier2.
class Barriers {
public:
    // Moves `range` from its resting state to `use`'s, or back; nothing when the two are the same state and
    // the first leaves no write to order.
    void toUse(VkImage image, const TextureDesc& desc, ImageUse use, const VkImageSubresourceRange& range);
    void toRest(VkImage image, const TextureDesc& desc, ImageUse use, const VkImageSubresourceRange& range);
    void between(VkImage image, const VkImageSubresourceRange& range, const ImageState& from,
                 const ImageState& to);
    // Buffers are not tracked: a transfer waits for every earlier shader, vertex, index, indirect and
    // transfer access of any buffer, and what comes after it (the host included, for read-back) waits for the
    // transfer.
    void beforeBufferTransfer();
    void afterBufferTransfer();
    // After a render pass: what its shaders read is read before later commands write it (an execution
    // dependency), and what they stored is visible to what follows.
    void afterShaders();
    void record(VkCommandBuffer commands);

private:
    std::array<VkImageMemoryBarrier2, 2 * kMaxColorAttachments + 2> images_{};
    uint32_t imageCount_ = 0;
    VkMemoryBarrier2 memory_{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
};

// The subresources of one level and layer (a 3D level whole: its slices are not layers).
VkImageSubresourceRange levelRange(const TextureDesc& desc, uint32_t mip, uint32_t layer);

} // namespace facet::vk
