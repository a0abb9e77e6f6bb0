// The Vulkan 1.3 device: instance, physical-device choice, queue, memory, submissions with fences, deferred
// destruction, the persisted pipeline cache and the optional swapchain.
#pragma once

#include "facet/detail/backend_interface.hpp"
#include "vk_memory.hpp"

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

class Swapchain;

class VKDevice final : public detail::DeviceBackend {
public:
    explicit VKDevice(const DeviceDesc& desc);
    ~VKDevice() override;

    Backend backend() const override { return Backend::Vulkan; }
    const Capabilities& capabilities() const override { return capabilities_; }
    uint32_t maxDynamicUniformBuffers() const noexcept { return maxDynamicUniformBuffers_; }

    std::unique_ptr<detail::BufferObject> createBuffer(const BufferDesc& desc,
                                                       const void* initialData) override;
    std::unique_ptr<detail::BufferObject> cloneBuffer(const detail::BufferObject& source) override;
    std::unique_ptr<detail::TextureObject> createTexture(const TextureDesc& desc) override;
    std::unique_ptr<detail::TextureObject> cloneTexture(const detail::TextureObject& source) override;
    std::shared_ptr<const detail::SamplerObject> createSampler(const SamplerDesc& desc) override;
    std::shared_ptr<const detail::ShaderObject> createShader(const CompiledShader& compiled) override;
    std::shared_ptr<const detail::PipelineObject> createPipeline(const GraphicsPipelineDesc& desc) override;
    std::shared_ptr<const detail::ComputePipelineObject>
    createComputePipeline(const ComputePipelineDesc& desc) override;
    std::unique_ptr<detail::CommandListObject> createCommandList(const std::string& name) override;
    std::unique_ptr<detail::GpuTimerObject> createGpuTimer(const std::string& name) override;

    void submit(detail::CommandListObject& commands) override;
    void waitIdle() override;

    bool hasSwapchain() const override { return swapchain_ != nullptr; }
    Texture& acquireSwapchainTexture() override;
    void present() override;

    VkDevice handle() const noexcept { return device_; }
    VkPhysicalDevice physical() const noexcept { return physical_; }
    VkInstance instance() const noexcept { return instance_; }
    VkQueue queue() const noexcept { return queue_; }
    MemoryAllocator& memory() noexcept { return *memory_; }
    VkPipelineCache pipelineCache() const noexcept { return pipelineCache_; }
    float timestampPeriod() const noexcept { return timestampPeriod_; }

    // Submits `commands` (ended) with a fence; returns the submission's serial.
    uint64_t submitCommands(VkCommandBuffer commands, const std::vector<VkSemaphore>& wait = {},
                            const std::vector<VkSemaphore>& signal = {});
    // Records `record` between full barriers into a one-off command buffer and submits it.
    uint64_t submitImmediate(const std::function<void(VkCommandBuffer)>& record);
    void waitForSerial(uint64_t serial);
    bool serialDone(uint64_t serial);
    VkCommandBuffer allocateCommandBuffer();
    void freeCommandBuffer(VkCommandBuffer commands) noexcept;
    // Runs `destroy` once the GPU has finished everything submitted so far, and every command list being
    // recorded now.
    void destroyLater(std::function<void()> destroy) noexcept;
    void commandListOpened() noexcept { ++openCommandLists_; }
    void commandListClosed() noexcept { --openCommandLists_; }

    void name(VkObjectType type, uint64_t handle, const std::string& text) const;
    // VK_EXT_debug_utils labels in command buffers; no-ops without the extension.
    void beginLabel(VkCommandBuffer commands, const std::string& label) const;
    void endLabel(VkCommandBuffer commands) const;
    void insertLabel(VkCommandBuffer commands, const std::string& label) const;
    void onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message);

private:
    void createInstance(const DeviceDesc& desc);
    void checkShaderOwner(const Shader* shader, const std::string& pipeline) const;
    void choosePhysicalDevice(bool needsPresent);
    void createDevice(bool needsSwapchain);
    void queryCapabilities();
    void loadPipelineCache(const std::filesystem::path& cacheDir);
    void savePipelineCache() noexcept;
    void retire() noexcept;

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
    std::filesystem::path pipelineCachePath_;
    std::string pipelineCacheKey_;
    bool debugUtils_ = false;
    PFN_vkCmdBeginDebugUtilsLabelEXT cmdBeginLabel_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT cmdEndLabel_ = nullptr;
    PFN_vkCmdInsertDebugUtilsLabelEXT cmdInsertLabel_ = nullptr;
    bool anisotropy_ = false;
    bool multiDrawIndirect_ = false;
    bool vertexStepRate_ = false;
    bool cubeArrays_ = false;
    bool depthClamp_ = false;
    bool depthBiasClamp_ = false;
    bool drawIndirectCount_ = false;
    bool indirectFirstInstance_ = false;
    bool shaderFloat16_ = false;
    uint32_t maxDynamicUniformBuffers_ = 0;
    float timestampPeriod_ = 1.0f;
    Capabilities capabilities_;
    std::unique_ptr<MemoryAllocator> memory_;

    struct InFlight {
        uint64_t serial;
        VkFence fence;
        VkCommandBuffer oneOff; // freed when done; VK_NULL_HANDLE for command lists
    };
    std::deque<InFlight> inFlight_;
    std::vector<VkFence> freeFences_;
    std::deque<std::pair<uint64_t, std::function<void()>>> deletions_;
    uint64_t nextSerial_ = 1;
    uint64_t completedSerial_ = 0;
    uint32_t openCommandLists_ = 0;

    std::unique_ptr<Swapchain> swapchain_;

    friend class Swapchain;
};

} // namespace facet::vk
