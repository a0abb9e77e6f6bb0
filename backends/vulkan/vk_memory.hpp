// Device memory sub-allocated from large blocks: one vkAllocateMemory per block, not per resource.
#pragma once

#include <map>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    std::byte* mapped = nullptr; // host-visible allocations only
    uint32_t block = ~0u;        // ~0u: a dedicated allocation
    uint32_t memoryType = 0;
};

class MemoryAllocator {
public:
    MemoryAllocator(VkPhysicalDevice physical, VkDevice device);
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // `hostVisible` asks for mapped, coherent memory; otherwise device-local memory is preferred.
    Allocation allocate(const VkMemoryRequirements& requirements, bool hostVisible);
    void free(const Allocation& allocation) noexcept;

    size_t blockCount() const { return blocks_.size(); }

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t memoryType = 0;
        VkDeviceSize size = 0;
        std::byte* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> freeRanges; // offset -> size, coalesced
    };

    uint32_t findMemoryType(uint32_t typeBits, bool hostVisible) const;
    Allocation allocateDedicated(VkDeviceSize size, uint32_t type, bool hostVisible);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{};
    VkDeviceSize granularity_ = 1;
    std::vector<Block> blocks_;
};

} // namespace facet::vk
