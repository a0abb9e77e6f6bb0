// What facet-bench's raw Vulkan baselines share: an instance and device chosen by Facet's rule, memory,
// buffers, images, one command buffer with a fence, and the objects they make, destroyed in reverse order.
// Only the raw baselines include it: they talk to Vulkan directly, on purpose.
#pragma once

#include "facet/facet.hpp"

#include <cstring>
#include <string>
#include <utility>
#include <vector>
#include <vulkan/vulkan.h>

namespace facet::bench::raw {

inline void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS)
        fail(ErrorCode::DeviceFailure,
             std::string("raw Vulkan: ") + what + " failed (VkResult " + std::to_string(int(result)) + ")");
}

// Facet's device rule (discrete > integrated > virtual > CPU), so both sides of the ratio run on one device.
inline int devicePreference(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 1;
    default:
        return 0;
    }
}

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
};

// Every object of the baseline, destroyed in reverse order of creation by the destructor.
class RawVulkan {
public:
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    std::vector<VkBuffer> buffers;
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    std::vector<Allocation> allocations;
    std::vector<VkSampler> samplers;
    std::vector<VkDescriptorSetLayout> setLayouts;
    std::vector<VkDescriptorPool> descriptorPools;
    std::vector<VkPipelineLayout> pipelineLayouts;
    std::vector<VkShaderModule> modules;
    std::vector<VkPipeline> pipelines;

    RawVulkan() {
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.pApplicationName = "facet-bench raw Vulkan";
        app.apiVersion = VK_API_VERSION_1_3;
        VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        ici.pApplicationInfo = &app;
        check(vkCreateInstance(&ici, nullptr, &instance), "vkCreateInstance");
        uint32_t count = 0;
        vkEnumeratePhysicalDevices(instance, &count, nullptr);
        std::vector<VkPhysicalDevice> candidates(count);
        vkEnumeratePhysicalDevices(instance, &count, candidates.data());
        int best = 0;
        for (VkPhysicalDevice candidate : candidates) {
            VkPhysicalDeviceProperties props;
            vkGetPhysicalDeviceProperties(candidate, &props);
            const int preference = devicePreference(props.deviceType);
            if (props.apiVersion >= VK_API_VERSION_1_3 && preference > best) {
                best = preference;
                physical = candidate;
            }
        }
        if (!physical) fail(ErrorCode::BackendUnavailable, "raw Vulkan: no Vulkan 1.3 device");
        vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
        std::vector<VkQueueFamilyProperties> families(count);
        vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
        while (queueFamily < count && !(families[queueFamily].queueFlags & VK_QUEUE_GRAPHICS_BIT))
            ++queueFamily;
        if (queueFamily == count) fail(ErrorCode::BackendUnavailable, "raw Vulkan: no graphics queue");
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        qci.queueFamilyIndex = queueFamily;
        qci.queueCount = 1;
        qci.pQueuePriorities = &priority;
        VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        features13.dynamicRendering = VK_TRUE;
        features13.synchronization2 = VK_TRUE;
        VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        dci.pNext = &features13;
        dci.queueCreateInfoCount = 1;
        dci.pQueueCreateInfos = &qci;
        check(vkCreateDevice(physical, &dci, nullptr, &device), "vkCreateDevice");
        vkGetDeviceQueue(device, queueFamily, 0, &queue);
        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pci.queueFamilyIndex = queueFamily;
        check(vkCreateCommandPool(device, &pci, nullptr, &pool), "vkCreateCommandPool");
        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = pool;
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = 1;
        check(vkAllocateCommandBuffers(device, &cai, &cmd), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device, &fci, nullptr, &fence), "vkCreateFence");
    }
    RawVulkan(const RawVulkan&) = delete;
    RawVulkan& operator=(const RawVulkan&) = delete;
    ~RawVulkan() {
        if (device) {
            vkDeviceWaitIdle(device);
            for (VkPipeline p : pipelines) vkDestroyPipeline(device, p, nullptr);
            for (VkShaderModule m : modules) vkDestroyShaderModule(device, m, nullptr);
            for (VkPipelineLayout l : pipelineLayouts) vkDestroyPipelineLayout(device, l, nullptr);
            for (VkDescriptorPool p : descriptorPools) vkDestroyDescriptorPool(device, p, nullptr);
            for (VkDescriptorSetLayout l : setLayouts) vkDestroyDescriptorSetLayout(device, l, nullptr);
            for (VkSampler s : samplers) vkDestroySampler(device, s, nullptr);
            for (VkImageView v : views) vkDestroyImageView(device, v, nullptr);
            for (VkImage i : images) vkDestroyImage(device, i, nullptr);
            for (VkBuffer b : buffers) vkDestroyBuffer(device, b, nullptr);
            for (const Allocation& a : allocations) vkFreeMemory(device, a.memory, nullptr);
            vkDestroyFence(device, fence, nullptr);
            vkDestroyCommandPool(device, pool, nullptr);
            vkDestroyDevice(device, nullptr);
        }
        vkDestroyInstance(instance, nullptr);
    }

    Allocation& allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) {
        VkPhysicalDeviceMemoryProperties props;
        vkGetPhysicalDeviceMemoryProperties(physical, &props);
        uint32_t type = 0;
        while (type < props.memoryTypeCount && !((req.memoryTypeBits & (1u << type)) &&
                                                 (props.memoryTypes[type].propertyFlags & flags) == flags))
            ++type;
        if (type == props.memoryTypeCount)
            fail(ErrorCode::DeviceFailure, "raw Vulkan: no suitable memory type");
        VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        mai.allocationSize = req.size;
        mai.memoryTypeIndex = type;
        Allocation& a = allocations.emplace_back();
        check(vkAllocateMemory(device, &mai, nullptr, &a.memory), "vkAllocateMemory");
        if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
            check(vkMapMemory(device, a.memory, 0, VK_WHOLE_SIZE, 0, &a.mapped), "vkMapMemory");
        return a;
    }

    // A host-visible, coherent buffer, mapped for the lifetime of the baseline.
    std::pair<VkBuffer, void*> createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data) {
        VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bci.size = size;
        bci.usage = usage;
        VkBuffer& buffer = buffers.emplace_back();
        check(vkCreateBuffer(device, &bci, nullptr, &buffer), "vkCreateBuffer");
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device, buffer, &req);
        Allocation& a =
            allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        check(vkBindBufferMemory(device, buffer, a.memory, 0), "vkBindBufferMemory");
        if (data) std::memcpy(a.mapped, data, size);
        return {buffer, a.mapped};
    }

    std::pair<VkImage, VkImageView> createImage(VkFormat format, uint32_t width, uint32_t height,
                                                VkImageUsageFlags usage, VkImageAspectFlags aspect) {
        VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        ici.imageType = VK_IMAGE_TYPE_2D;
        ici.format = format;
        ici.extent = {width, height, 1};
        ici.mipLevels = 1;
        ici.arrayLayers = 1;
        ici.samples = VK_SAMPLE_COUNT_1_BIT;
        ici.tiling = VK_IMAGE_TILING_OPTIMAL;
        ici.usage = usage;
        VkImage& image = images.emplace_back();
        check(vkCreateImage(device, &ici, nullptr, &image), "vkCreateImage");
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device, image, &req);
        check(vkBindImageMemory(device, image, allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT).memory, 0),
              "vkBindImageMemory");
        VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vci.image = image;
        vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vci.format = format;
        vci.subresourceRange = {aspect, 0, 1, 0, 1};
        VkImageView& view = views.emplace_back();
        check(vkCreateImageView(device, &vci, nullptr, &view), "vkCreateImageView");
        return {image, view};
    }

    VkShaderModule createModule(const std::vector<uint32_t>& spirv) {
        VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        smci.codeSize = spirv.size() * 4;
        smci.pCode = spirv.data();
        VkShaderModule& module = modules.emplace_back();
        check(vkCreateShaderModule(device, &smci, nullptr, &module), "vkCreateShaderModule");
        return module;
    }

    // What differs between the baselines' graphics pipelines; the rest is one RGBA8 attachment, triangle
    // lists, no blending, dynamic viewport and scissor.
    struct GraphicsPipelineSpec {
        const CompiledShader* shader = nullptr;
        VkPipelineLayout layout = VK_NULL_HANDLE;
        uint32_t stride = 0; // one vertex buffer at binding 0
        std::vector<VkVertexInputAttributeDescription> attributes;
        VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
        VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        VkFormat depthFormat = VK_FORMAT_UNDEFINED; // set: depth test LESS_OR_EQUAL with writes
    };

    VkPipeline createGraphicsPipeline(const GraphicsPipelineSpec& spec) {
        std::vector<VkPipelineShaderStageCreateInfo> stages;
        for (const ShaderStageCode& stage : spec.shader->stages) {
            VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
            s.stage = stage.stage == ShaderStage::Vertex ? VK_SHADER_STAGE_VERTEX_BIT
                                                         : VK_SHADER_STAGE_FRAGMENT_BIT;
            s.module = createModule(stage.spirv);
            s.pName = "main";
            stages.push_back(s);
        }
        const VkVertexInputBindingDescription binding{0, spec.stride, VK_VERTEX_INPUT_RATE_VERTEX};
        VkPipelineVertexInputStateCreateInfo vertexInput{
            VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = uint32_t(spec.attributes.size());
        vertexInput.pVertexAttributeDescriptions = spec.attributes.data();
        VkPipelineInputAssemblyStateCreateInfo assembly{
            VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewport.viewportCount = viewport.scissorCount = 1;
        VkPipelineRasterizationStateCreateInfo raster{
            VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = spec.cullMode;
        raster.frontFace = spec.frontFace;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{
            VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{
            VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = depth.depthWriteEnable = spec.depthFormat != VK_FORMAT_UNDEFINED;
        depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
        VkPipelineColorBlendAttachmentState blendAttachment{};
        blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        blend.attachmentCount = 1;
        blend.pAttachments = &blendAttachment;
        const VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
        VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dynamic.dynamicStateCount = 2;
        dynamic.pDynamicStates = dynamicStates;
        const VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
        VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachmentFormats = &colourFormat;
        rendering.depthAttachmentFormat = spec.depthFormat;
        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        info.pNext = &rendering;
        info.stageCount = uint32_t(stages.size());
        info.pStages = stages.data();
        info.pVertexInputState = &vertexInput;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewport;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &blend;
        info.pDynamicState = &dynamic;
        info.layout = spec.layout;
        check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipelines.emplace_back()),
              "vkCreateGraphicsPipelines");
        return pipelines.back();
    }

    void begin() {
        check(vkResetCommandPool(device, pool, 0), "vkResetCommandPool");
        VkCommandBufferBeginInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        cbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(vkBeginCommandBuffer(cmd, &cbi), "vkBeginCommandBuffer");
    }

    void submitAndWait() {
        check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        VkCommandBufferSubmitInfo cbsi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cbsi.commandBuffer = cmd;
        VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        si.commandBufferInfoCount = 1;
        si.pCommandBufferInfos = &cbsi;
        check(vkQueueSubmit2(queue, 1, &si, fence), "vkQueueSubmit2");
        check(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        check(vkResetFences(device, 1, &fence), "vkResetFences");
    }
};

inline void barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                    VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                    VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

inline VkShaderStageFlags vulkanStages(ShaderStageBits stages) {
    VkShaderStageFlags flags = 0;
    if ((uint32_t(stages) & uint32_t(ShaderStageBits::Vertex)) != 0) flags |= VK_SHADER_STAGE_VERTEX_BIT;
    if ((uint32_t(stages) & uint32_t(ShaderStageBits::Fragment)) != 0) flags |= VK_SHADER_STAGE_FRAGMENT_BIT;
    if ((uint32_t(stages) & uint32_t(ShaderStageBits::Compute)) != 0) flags |= VK_SHADER_STAGE_COMPUTE_BIT;
    return flags;
}

// A global memory dependency, as a hand-written renderer places one.
inline void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                          VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace facet::bench::raw
