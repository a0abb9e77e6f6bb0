#define GLFW_INCLUDE_VULKAN
#include "vk_swapchain.hpp"

#include "facet/error.hpp"
#include "vk_common.hpp"
#include "vk_device.hpp"
#include "vk_objects.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>

namespace facet::vk {

std::vector<std::string> presentInstanceExtensions(const DeviceDesc& desc) {
    if (desc.surface) return desc.surface->vulkanInstanceExtensions;
    if (!desc.window) return {};
    uint32_t count = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&count);
    if (!required) fail(ErrorCode::BackendUnavailable, "Vulkan: GLFW finds no way to present to windows");
    return {required, required + count};
}

PresentTarget createPresentTarget(VkInstance instance, const DeviceDesc& desc) {
    PresentTarget target;
    if (desc.surface) {
        target.surface = reinterpret_cast<VkSurfaceKHR>(desc.surface->createVulkanSurface(instance));
        if (!target.surface)
            fail(ErrorCode::BackendUnavailable,
                 "Vulkan: the native surface's createVulkanSurface made no surface");
        target.framebufferSize = desc.surface->framebufferSize;
        return target;
    }
    check(glfwCreateWindowSurface(instance, desc.window, nullptr, &target.surface),
          "glfwCreateWindowSurface");
    target.framebufferSize = [window = desc.window](uint32_t& width, uint32_t& height) {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        width = static_cast<uint32_t>(std::max(w, 0));
        height = static_cast<uint32_t>(std::max(h, 0));
    };
    return target;
}

Swapchain::Swapchain(VKDevice& device, PresentTarget target, bool vsync)
    : device_(device), surface_(target.surface), framebufferSize_(std::move(target.framebufferSize)),
      vsync_(vsync) {
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device.handle(), &fence, nullptr, &acquired_), "vkCreateFence");
    create();
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(device_.handle());
    destroyImages();
    if (swapchain_) vkDestroySwapchainKHR(device_.handle(), swapchain_, nullptr);
    vkDestroyFence(device_.handle(), acquired_, nullptr);
}

void Swapchain::destroyImages() noexcept {
    images_.clear();
    for (VkSemaphore s : rendered_) vkDestroySemaphore(device_.handle(), s, nullptr);
    rendered_.clear();
}

void Swapchain::create() {
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    uint32_t width = 0, height = 0;
    framebufferSize_(width, height);
    if (caps.currentExtent.width != 0xFFFFFFFFu) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width = std::clamp(std::max(width, 1u), caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height =
            std::clamp(std::max(height, 1u), caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent_.width == 0 || extent_.height == 0) return; // minimised: keep what there is

    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, formats.data());
    VkSurfaceFormatKHR chosen{VK_FORMAT_UNDEFINED, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && chosen.format != VK_FORMAT_B8G8R8A8_UNORM)
            chosen = f;
    if (chosen.format == VK_FORMAT_UNDEFINED)
        fail(ErrorCode::Unsupported,
             "Vulkan: the window offers neither BGRA8 nor RGBA8 unorm swapchain images");
    format_ = chosen.format == VK_FORMAT_B8G8R8A8_UNORM ? Format::BGRA8_UNORM : Format::RGBA8_UNORM;

    vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &count, nullptr);
    std::vector<VkPresentModeKHR> modes(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &count, modes.data());
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR; // always there: vsync
    if (!vsync_) {
        for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
            if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
                mode = m;
                break;
            }
    }

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount =
        caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                      VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    check(vkCreateSwapchainKHR(device_.handle(), &info, nullptr, &created), "vkCreateSwapchainKHR");
    if (swapchain_) {
        vkDeviceWaitIdle(device_.handle());
        destroyImages();
        vkDestroySwapchainKHR(device_.handle(), swapchain_, nullptr);
    }
    swapchain_ = created;

    vkGetSwapchainImagesKHR(device_.handle(), swapchain_, &count, nullptr);
    std::vector<VkImage> images(count);
    vkGetSwapchainImagesKHR(device_.handle(), swapchain_, &count, images.data());
    for (uint32_t i = 0; i < count; ++i) {
        TextureDesc desc;
        desc.format = format_;
        desc.width = extent_.width;
        desc.height = extent_.height;
        desc.usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc | TextureUsage::TransferDst;
        desc.name = "swapchain image " + std::to_string(i);
        images_.emplace_back(std::make_unique<VKTexture>(device_, desc, images[i]));
        VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        check(vkCreateSemaphore(device_.handle(), &semaphore, nullptr, &s), "vkCreateSemaphore");
        rendered_.push_back(s);
    }
    outOfDate_ = false;
}

Texture& Swapchain::acquire() {
    uint32_t width = 0, height = 0;
    framebufferSize_(width, height);
    if (outOfDate_ || (width > 0 && height > 0 && (width != extent_.width || height != extent_.height)))
        create();
    for (int attempt = 0; attempt < 2; ++attempt) {
        const VkResult result = vkAcquireNextImageKHR(device_.handle(), swapchain_, UINT64_MAX,
                                                      VK_NULL_HANDLE, acquired_, &current_);
        if (result == VK_ERROR_OUT_OF_DATE_KHR) {
            create();
            continue;
        }
        if (result != VK_SUCCESS && result != VK_SUBOPTIMAL_KHR) vkFailure(result, "vkAcquireNextImageKHR");
        outOfDate_ = result == VK_SUBOPTIMAL_KHR;
        check(vkWaitForFences(device_.handle(), 1, &acquired_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        vkResetFences(device_.handle(), 1, &acquired_);
        const auto& texture = static_cast<const VKTexture&>(images_[current_].object());
        device_.submitImmediate([&](VkCommandBuffer cb) {
            transitionLayout(cb, texture.image(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                             texture.restingLayout());
        });
        return images_[current_];
    }
    fail(ErrorCode::DeviceFailure, "Vulkan: the swapchain stays out of date");
}

void Swapchain::present() {
    if (current_ == ~0u) fail(ErrorCode::InvalidUsage, "present before acquireSwapchainTexture");
    const auto& texture = static_cast<const VKTexture&>(images_[current_].object());
    VkCommandBuffer cb = device_.allocateCommandBuffer();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cb, &begin);
    transitionLayout(cb, texture.image(), VK_IMAGE_ASPECT_COLOR_BIT, texture.restingLayout(),
                     VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    vkEndCommandBuffer(cb);
    device_.submitCommands(cb, {}, {rendered_[current_]});
    device_.inFlight_.back().oneOff = cb;

    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &rendered_[current_];
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &current_;
    const VkResult result = vkQueuePresentKHR(device_.queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR)
        outOfDate_ = true;
    else
        check(result, "vkQueuePresentKHR");
    current_ = ~0u;
}

} // namespace facet::vk
