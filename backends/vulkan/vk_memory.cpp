#include "vk_memory.hpp"

#include "facet/error.hpp"
#include "vk_common.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace facet::vk {
namespace {

constexpr VkDeviceSize kBlockSize = 64ull << 20;
constexpr VkDeviceSize kDedicatedThreshold = kBlockSize / 4;

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) {
    return (v + a - 1) / a * a;
}

} // namespace

MemoryAllocator::MemoryAllocator(VkPhysicalDevice physical, VkDevice device) : device_(device) {
    vkGetPhysicalDeviceMemoryProperties(physical, &properties_);
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical, &props);
    // Buffers and images may share a block: keep every allocation on the granularity that separates them.
    granularity_ = std::max<VkDeviceSize>(props.limits.bufferImageGranularity, 1);
}

MemoryAllocator::~MemoryAllocator() {
    for (Block& b : blocks_)
        if (b.memory) vkFreeMemory(device_, b.memory, nullptr);
}

uint32_t MemoryAllocator::findMemoryType(uint32_t typeBits, bool hostVisible) const {
    const VkMemoryPropertyFlags required =
        hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT : 0;
    const VkMemoryPropertyFlags preferred = hostVisible ? 0 : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    uint32_t fallback = ~0u;
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
        if (!(typeBits & (1u << i)) || (flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (fallback == ~0u) fallback = i;
    }
    if (fallback == ~0u)
        fail(ErrorCode::Unsupported, std::string("Vulkan: no memory type fits a resource (") +
                                         (hostVisible ? "host-visible" : "device") + " memory)");
    return fallback;
}

Allocation MemoryAllocator::allocateDedicated(VkDeviceSize size, uint32_t type, bool hostVisible) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = type;
    Allocation a;
    check(vkAllocateMemory(device_, &info, nullptr, &a.memory), "vkAllocateMemory");
    a.size = size;
    a.memoryType = type;
    if (hostVisible) {
        void* p = nullptr;
        const VkResult r = vkMapMemory(device_, a.memory, 0, VK_WHOLE_SIZE, 0, &p);
        if (r != VK_SUCCESS) {
            vkFreeMemory(device_, a.memory, nullptr);
            vkFailure(r, "vkMapMemory");
        }
        a.mapped = static_cast<std::byte*>(p);
    }
    return a;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, bool hostVisible) {
    const uint32_t type = findMemoryType(requirements.memoryTypeBits, hostVisible);
    const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
    const VkDeviceSize size = alignUp(requirements.size, granularity_);
    if (size > kDedicatedThreshold) return allocateDedicated(size, type, hostVisible);

    auto tryBlock = [&](uint32_t index) -> std::optional<Allocation> {
        Block& b = blocks_[index];
        for (auto it = b.freeRanges.begin(); it != b.freeRanges.end(); ++it) {
            const VkDeviceSize start = alignUp(it->first, alignment);
            const VkDeviceSize end = it->first + it->second;
            if (start + size > end) continue;
            const VkDeviceSize rangeStart = it->first;
            b.freeRanges.erase(it);
            if (start > rangeStart) b.freeRanges[rangeStart] = start - rangeStart;
            if (start + size < end) b.freeRanges[start + size] = end - (start + size);
            Allocation a;
            a.memory = b.memory;
            a.offset = start;
            a.size = size;
            a.mapped = b.mapped ? b.mapped + start : nullptr;
            a.block = index;
            a.memoryType = type;
            return a;
        }
        return std::nullopt;
    };
    const bool mapped = hostVisible;
    for (uint32_t i = 0; i < blocks_.size(); ++i)
        if (blocks_[i].memory && blocks_[i].memoryType == type && (blocks_[i].mapped != nullptr) == mapped)
            if (auto a = tryBlock(i)) return *a;

    const Allocation whole = allocateDedicated(kBlockSize, type, hostVisible);
    Block block{whole.memory, type, kBlockSize, whole.mapped, {{0, kBlockSize}}};
    blocks_.push_back(std::move(block));
    return *tryBlock(static_cast<uint32_t>(blocks_.size() - 1));
}

void MemoryAllocator::free(const Allocation& a) noexcept {
    if (a.memory == VK_NULL_HANDLE) return;
    if (a.block == ~0u) {
        vkFreeMemory(device_, a.memory, nullptr);
        return;
    }
    auto& ranges = blocks_[a.block].freeRanges;
    auto [it, inserted] = ranges.emplace(a.offset, a.size);
    auto next = std::next(it);
    if (next != ranges.end() && it->first + it->second == next->first) {
        it->second += next->second;
        ranges.erase(next);
    }
    if (it != ranges.begin()) {
        auto prev = std::prev(it);
        if (prev->first + prev->second == it->first) {
            prev->second += it->second;
            ranges.erase(it);
        }
    }
}

} // namespace facet::vk
