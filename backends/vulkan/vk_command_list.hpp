// Records into a VkCommandBuffer that Device::submit hands to the queue. Bindings are kept by (set, binding)
// and written into descriptor sets from growing pools when a draw or dispatch needs them.
#pragma once

#include "facet/detail/backend_interface.hpp"
#include "vk_sync.hpp"

#include <array>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

class VKComputePipeline;
class VKDevice;
class VKPipeline;
class VKShader;

class VKCommandList final : public detail::CommandListObject {
public:
    VKCommandList(VKDevice& device, const std::string& name);
    ~VKCommandList() override { releaseOnce(); }
    void submit();

#define FACET_COMMAND(name, parameters) void name parameters override;
#include "facet/detail/commands.inc"

private:
    // Graphics and compute pipelines bind, and take descriptor sets and push constants, at their own points.
    enum BindPoint : uint32_t { kGraphics, kCompute, kBindPoints };

    void releaseApiObject() noexcept override;
    void begin();
    void flushBindings();
    void flushCompute();
    void flushSets(BindPoint point, const VKShader& shader, const ShaderReflection& reflection);
    void bindPipelineAt(BindPoint point, VkPipeline pipeline, const VKShader& shader);
    void setsChanged(uint32_t set);
    VkDescriptorSet allocateSet(VkDescriptorSetLayout layout);
    // Moves one attachment of the pass being begun to `use` and remembers it for the pass's end; returns the
    // layout it is in.
    VkImageLayout attach(const Texture& texture, uint32_t mip, uint32_t layer, ImageUse use);

    VKDevice& device_;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    bool recording_ = false;
    uint64_t lastSerial_ = 0;
    std::vector<VkDescriptorPool> pools_;
    size_t currentPool_ = 0;

    const VKPipeline* pipeline_ = nullptr;
    bool pipelineDirty_ = false;
    const VKComputePipeline* computePipeline_ = nullptr;
    bool computePipelineDirty_ = false;
    // The shader whose layout the bound descriptor sets were made for, per bind point: sets survive a
    // pipeline change to a compatible layout.
    std::array<const VKShader*, kBindPoints> setsShader_{};
    std::array<std::pair<VkBuffer, VkDeviceSize>, kMaxVertexBufferSlots> vertexBuffers_{};
    std::array<std::pair<VkBuffer, VkDeviceSize>, kMaxVertexBufferSlots>
        boundVertexBuffers_{}; // in the command buffer
    uint32_t vertexBuffersDirty_ = 0;
    VkBuffer indexBuffer_ = VK_NULL_HANDLE;
    VkDeviceSize indexOffset_ = 0;
    VkIndexType indexType_ = VK_INDEX_TYPE_UINT16;
    bool indexDirty_ = false;
    VkBuffer boundIndexBuffer_ = VK_NULL_HANDLE;
    VkDeviceSize boundIndexOffset_ = 0;
    VkIndexType boundIndexType_ = VK_INDEX_TYPE_UINT16;
    // Uniform buffers as bound: offset and range. A dynamic descriptor holds offset 0 and the range; the
    // offset is given when its set is bound, so a new offset costs a bind but no new set.
    template <class T>
    using PerBinding = std::array<std::array<T, kMaxBindingsPerSet>, kMaxBindingSets>;
    PerBinding<VkDescriptorBufferInfo> uniformBuffers_{};
    PerBinding<VkDescriptorBufferInfo> storageBuffers_{};
    PerBinding<VkDescriptorImageInfo> textures_{};
    PerBinding<VkDescriptorImageInfo> storageImages_{};
    template <class T>
    using PerSet = std::array<std::array<T, kMaxBindingSets>, kBindPoints>;
    PerSet<bool> setDirty_{};     // needs a new descriptor set
    PerSet<bool> offsetsDirty_{}; // needs the bound set again with new dynamic offsets
    PerSet<VkDescriptorSet> boundSets_{};
    std::array<std::byte, kMaxPushConstantBytes> pushData_{};
    std::array<bool, kBindPoints> pushDirty_{};
    uint32_t passWidth_ = 0, passHeight_ = 0;
    struct PassAttachment {
        VkImage image = VK_NULL_HANDLE;
        ImageState used, resting;
        VkImageSubresourceRange range{};
    };
    std::array<PassAttachment, 2 * kMaxColorAttachments + 1> passAttachments_{};
    uint32_t passAttachmentCount_ = 0;
    Barriers passBarriers_;
    uint32_t stencilReference_ = 0;
    bool stencilDirty_ = true;
};

} // namespace facet::vk
