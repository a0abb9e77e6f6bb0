// Records into a VkCommandBuffer that Device::submit hands to the queue. Bindings are kept by (set, binding)
// and written into descriptor sets from growing pools when a draw needs them.
#pragma once

#include "facet/detail/backend_interface.hpp"

#include <array>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

class VKDevice;
class VKPipeline;
class VKShader;

class VKCommandList final : public detail::CommandListObject {
public:
    VKCommandList(VKDevice& device, const std::string& name);
    ~VKCommandList() override { releaseOnce(); }
    void submit();

    void reset() override;
    void beginRenderPass(const RenderPassDesc& pass) override;
    void endRenderPass() override;
    void setViewport(const Viewport& viewport) override;
    void setScissor(const Rect& scissor) override;
    void bindPipeline(const detail::PipelineObject& pipeline) override;
    void bindVertexBuffer(uint32_t slot, const detail::BufferObject& buffer, uint64_t offset) override;
    void bindIndexBuffer(const detail::BufferObject& buffer, IndexType type, uint64_t offset) override;
    void bindUniformBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                           uint64_t offset, uint64_t size) override;
    void bindTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                     const detail::SamplerObject& sampler) override;
    void pushConstants(const void* data, uint32_t size, uint32_t offset) override;
    void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
              uint32_t firstInstance) override;
    void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                     uint32_t firstInstance) override;
    void copyBuffer(const detail::BufferObject& src, uint64_t srcOffset, detail::BufferObject& dst,
                    uint64_t dstOffset, uint64_t size) override;
    void copyBufferToTexture(const detail::BufferObject& src, uint64_t srcOffset, detail::TextureObject& dst,
                             uint32_t mip, uint32_t layer) override;
    void copyTextureToBuffer(const detail::TextureObject& src, uint32_t mip, uint32_t layer,
                             detail::BufferObject& dst, uint64_t dstOffset) override;
    void copyTexture(const detail::TextureObject& src, uint32_t srcMip, uint32_t srcLayer,
                     detail::TextureObject& dst, uint32_t dstMip, uint32_t dstLayer) override;
    void generateMips(detail::TextureObject& texture) override;
    void beginTimer(detail::GpuTimerObject& timer) override;
    void endTimer(detail::GpuTimerObject& timer) override;

private:
    void releaseApiObject() noexcept override;
    void begin();
    void flushBindings();
    VkDescriptorSet allocateSet(VkDescriptorSetLayout layout);

    VKDevice& device_;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    bool recording_ = false;
    uint64_t lastSerial_ = 0;
    std::vector<VkDescriptorPool> pools_;
    size_t currentPool_ = 0;

    const VKPipeline* pipeline_ = nullptr;
    bool pipelineDirty_ = false;
    // The shader whose layout the bound descriptor sets were made for: sets survive a pipeline change to a
    // compatible layout.
    const VKShader* setsShader_ = nullptr;
    std::array<std::pair<VkBuffer, VkDeviceSize>, 16> vertexBuffers_{};
    std::array<std::pair<VkBuffer, VkDeviceSize>, 16> boundVertexBuffers_{}; // in the command buffer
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
    std::array<std::array<VkDescriptorBufferInfo, 64>, 4> uniformBuffers_{};
    std::array<std::array<VkDescriptorImageInfo, 64>, 4> textures_{};
    std::array<bool, 4> setDirty_{};     // needs a new descriptor set
    std::array<bool, 4> offsetsDirty_{}; // needs the bound set again with new dynamic offsets
    std::array<VkDescriptorSet, 4> boundSets_{};
    std::array<std::byte, kMaxPushConstantBytes> pushData_{};
    bool pushDirty_ = false;
    uint32_t passWidth_ = 0, passHeight_ = 0;
};

} // namespace facet::vk
