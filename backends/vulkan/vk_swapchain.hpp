// A window's surface and swapchain: images acquired with a fence, presented after a layout change, recreated
// when the window's size changes or the swapchain goes out of date. The window is a GLFW window's or a
// NativeSurface the application gave.
#pragma once

#include "facet/device.hpp"
#include "facet/resources.hpp"

#include <functional>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::vk {

class VKDevice;

// What a swapchain presents to: the surface, and the drawable's size in pixels.
struct PresentTarget {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    std::function<void(uint32_t& width, uint32_t& height)> framebufferSize;
};

// The instance extensions presenting to `desc`'s window or native surface needs (none when headless).
std::vector<std::string> presentInstanceExtensions(const DeviceDesc& desc);
// Makes the surface of `desc`'s window or native surface on `instance`.
PresentTarget createPresentTarget(VkInstance instance, const DeviceDesc& desc);

class Swapchain {
public:
    Swapchain(VKDevice& device, PresentTarget target, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    Texture& acquire();
    void present();

private:
    void create();
    void destroyImages() noexcept;

    VKDevice& device_;
    VkSurfaceKHR surface_;
    std::function<void(uint32_t& width, uint32_t& height)> framebufferSize_;
    bool vsync_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{};
    Format format_ = Format::BGRA8_UNORM;
    std::vector<Texture> images_;
    std::vector<VkSemaphore> rendered_;
    VkFence acquired_ = VK_NULL_HANDLE;
    uint32_t current_ = ~0u;
    bool outOfDate_ = false;
};

} // namespace facet::vk
