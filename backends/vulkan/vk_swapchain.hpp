// A GLFW window's surface and swapchain: images acquired with a fence, presented after a layout change,
// recreated when the window's size changes or the swapchain goes out of date.
#pragma once

#include "facet/resources.hpp"

#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace facet::vk {

class VKDevice;

VkResult glfwCreateSurface(VkInstance instance, GLFWwindow* window, VkSurfaceKHR* surface);
const char** glfwRequiredExtensions(uint32_t* count);

class Swapchain {
public:
    Swapchain(VKDevice& device, VkSurfaceKHR surface, GLFWwindow* window, bool vsync);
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
    GLFWwindow* window_;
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
