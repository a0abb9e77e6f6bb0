// Vulkan implementations of Facet's GPU objects.
#pragma once

#include "facet/detail/backend_interface.hpp"
#include "vk_memory.hpp"

#include <array>
#include <map>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

class VKDevice;

class VKBuffer final : public detail::BufferObject {
public:
    VKBuffer(VKDevice& device, const BufferDesc& desc, bool hostVisible = false);
    ~VKBuffer() override { releaseOnce(); }
    void upload(uint64_t offset, const void* data, uint64_t size) override;
    void read(uint64_t offset, void* out, uint64_t size) const override;
    VkBuffer handle() const noexcept { return buffer_; }
    std::byte* mapped() const noexcept { return allocation_.mapped; }

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    Allocation allocation_;
};

class VKTexture final : public detail::TextureObject {
public:
    VKTexture(VKDevice& device, const TextureDesc& desc);
    // Wraps an image the swapchain owns: no memory, no destruction of the image.
    VKTexture(VKDevice& device, const TextureDesc& desc, VkImage swapchainImage);
    ~VKTexture() override { releaseOnce(); }
    void upload(uint32_t mip, uint32_t layer, const void* data, uint64_t size) override;
    TextureData read(uint32_t mip, uint32_t layer) const override;
    VkImage image() const noexcept { return image_; }
    VkImageView sampledView() const noexcept { return sampledView_; }
    // The layout between commands (vk_sync.hpp): what a descriptor of this image names.
    VkImageLayout restingLayout() const noexcept { return restingLayout_; }
    // A view of one mip level of one layer, made on first use.
    VkImageView attachmentView(uint32_t mip, uint32_t layer) const;
    // A view of one mip level with every layer, for storage access; made on first use.
    VkImageView storageView(uint32_t mip) const;

private:
    void releaseApiObject() noexcept override;
    void createViews();
    VKDevice& vkDevice_;
    VkImage image_ = VK_NULL_HANDLE;
    bool ownsImage_ = true;
    VkImageLayout restingLayout_;
    Allocation allocation_;
    VkImageView sampledView_ = VK_NULL_HANDLE;
    mutable std::map<std::pair<uint32_t, uint32_t>, VkImageView> attachmentViews_;
    mutable std::map<uint32_t, VkImageView> storageViews_;
};

class VKSampler final : public detail::SamplerObject {
public:
    VKSampler(VKDevice& device, const SamplerDesc& desc, bool anisotropy);
    ~VKSampler() override { releaseOnce(); }
    VkSampler handle() const noexcept { return sampler_; }

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

class VKShader final : public detail::ShaderObject {
public:
    static constexpr uint32_t kMaxSets = kMaxBindingSets;
    VKShader(VKDevice& device, const CompiledShader& compiled);
    ~VKShader() override { releaseOnce(); }
    const std::vector<std::pair<VkShaderStageFlagBits, VkShaderModule>>& modules() const noexcept {
        return modules_;
    }
    VkPipelineLayout layout() const noexcept { return layout_; }
    VkDescriptorSetLayout setLayout(uint32_t set) const noexcept { return setLayouts_[set]; }
    uint32_t setCount() const noexcept { return setCount_; }
    VkShaderStageFlags pushConstantStages() const noexcept { return pushStages_; }
    // Uniform buffers are dynamic descriptors (their offsets given when the set is bound) unless the shader
    // has more than the device allows.
    bool dynamicUniforms() const noexcept { return dynamicUniforms_; }
    // Equal for two shaders whose pipeline layouts are compatible for sets 0..set (identically defined set
    // layouts and push-constant range): a set bound under one stays valid under the other.
    uint64_t layoutPrefix(uint32_t set) const noexcept { return layoutPrefix_[set]; }

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    bool dynamicUniforms_ = false;
    std::array<uint64_t, kMaxSets> layoutPrefix_{};
    std::vector<std::pair<VkShaderStageFlagBits, VkShaderModule>> modules_;
    std::array<VkDescriptorSetLayout, kMaxSets> setLayouts_{};
    uint32_t setCount_ = 0;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkShaderStageFlags pushStages_ = 0;
};

class VKPipeline final : public detail::PipelineObject {
public:
    VKPipeline(VKDevice& device, const GraphicsPipelineDesc& desc);
    ~VKPipeline() override { releaseOnce(); }
    VkPipeline handle() const noexcept { return pipeline_; }
    const VKShader& vkShader() const noexcept { return shader_; }

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    const VKShader& shader_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

class VKComputePipeline final : public detail::ComputePipelineObject {
public:
    VKComputePipeline(VKDevice& device, const ComputePipelineDesc& desc);
    ~VKComputePipeline() override { releaseOnce(); }
    VkPipeline handle() const noexcept { return pipeline_; }
    const VKShader& vkShader() const noexcept { return shader_; }

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    const VKShader& shader_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

class VKTimer final : public detail::GpuTimerObject {
public:
    VKTimer(VKDevice& device, const std::string& name);
    ~VKTimer() override { releaseOnce(); }
    double elapsedMilliseconds() const override;
    void begin(VkCommandBuffer commands);
    void end(VkCommandBuffer commands);

private:
    void releaseApiObject() noexcept override;
    VKDevice& vkDevice_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    bool begun_ = false;
    bool ended_ = false;
};

// Texture data for one level of one layer or slice, as vkCmdCopyImageToBuffer writes it and Facet defines it.
uint64_t levelBytes(const TextureDesc& desc, uint32_t mip);
// Where one level of one layer (cube face, 3D slice) lies in an image.
struct LevelRegion {
    VkImageSubresourceLayers subresource;
    VkOffset3D offset;
    VkExtent3D extent;
};
LevelRegion levelRegion(const TextureDesc& desc, uint32_t mip, uint32_t layer, VkImageAspectFlags aspect);
// The same region copied to or from tightly packed texels at `bufferOffset` of a buffer.
VkBufferImageCopy bufferRegion(const TextureDesc& desc, uint32_t mip, uint32_t layer,
                               VkImageAspectFlags aspect, VkDeviceSize bufferOffset = 0);

} // namespace facet::vk
