#include "vk_device.hpp"

#include "facet/detail/cache_file.hpp"
#include "facet/error.hpp"
#include "facet/log.hpp"
#include "vk_command_list.hpp"
#include "vk_common.hpp"
#include "vk_objects.hpp"
#include "vk_swapchain.hpp"
#include "vk_sync.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

namespace facet::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT /*type*/,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    static_cast<VKDevice*>(user)->onValidationMessage(severity, data->pMessage);
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool hasInstanceExtension(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

std::string versionString(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

constexpr detail::CacheMagic kPipelineCacheMagic = {'F', 'C', 'T', 'V', 'K', 'P', 'C', '2'};

// The pipeline cache's key: the device and the cache identity its driver gives (which changes with the
// driver).
std::string pipelineCacheKey(const VkPhysicalDeviceProperties& p) {
    detail::ContentHash hash;
    hash.add(std::to_string(p.vendorID) + ":" + std::to_string(p.deviceID) + ":" +
             std::to_string(p.driverVersion));
    hash.add(std::string_view(reinterpret_cast<const char*>(p.pipelineCacheUUID), VK_UUID_SIZE));
    return hash.hex();
}

} // namespace

VKDevice::VKDevice(const DeviceDesc& desc) {
    try {
        createInstance(desc);
        const bool presents = desc.window || desc.surface;
        PresentTarget target;
        if (presents) {
            target = createPresentTarget(instance_, desc);
            surface_ = target.surface;
        }
        choosePhysicalDevice(presents);
        createDevice(presents);
        queryCapabilities();
        memory_ = std::make_unique<MemoryAllocator>(physical_, device_);
        loadPipelineCache(desc.shaderCompiler.cacheDir);
        if (presents) swapchain_ = std::make_unique<Swapchain>(*this, std::move(target), desc.vsync);
    } catch (...) {
        swapchain_.reset();
        memory_.reset();
        if (pipelineCache_) vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
        if (commandPool_) vkDestroyCommandPool(device_, commandPool_, nullptr);
        if (device_) vkDestroyDevice(device_, nullptr);
        if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
        if (messenger_) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
            destroy(instance_, messenger_, nullptr);
        }
        if (instance_) vkDestroyInstance(instance_, nullptr);
        throw;
    }
}

VKDevice::~VKDevice() {
    vkDeviceWaitIdle(device_);
    swapchain_.reset();
    releaseLiveObjects();
    retire();
    vkDeviceWaitIdle(device_);
    retire();
    for (auto& [serial, destroy] : deletions_) destroy();
    deletions_.clear();
    for (VkFence f : freeFences_) vkDestroyFence(device_, f, nullptr);
    savePipelineCache();
    vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    vkDestroyCommandPool(device_, commandPool_, nullptr);
    memory_.reset();
    vkDestroyDevice(device_, nullptr);
    if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
    }
    vkDestroyInstance(instance_, nullptr);
}

void VKDevice::createInstance(const DeviceDesc& desc) {
    uint32_t version = 0;
    if (vkEnumerateInstanceVersion(&version) != VK_SUCCESS || version < VK_API_VERSION_1_3)
        fail(ErrorCode::BackendUnavailable,
             "Vulkan: the loader offers Vulkan " + versionString(version) + "; Facet needs 1.3");
    const std::vector<std::string> presentExtensions = presentInstanceExtensions(desc);
    std::vector<const char*> extensions;
    for (const std::string& name : presentExtensions) {
        if (!hasInstanceExtension(name.c_str()))
            fail(ErrorCode::BackendUnavailable, "Vulkan: the loader has no instance extension " + name +
                                                    ", which presenting to the window needs");
        extensions.push_back(name.c_str());
    }
    debugUtils_ = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    std::vector<const char*> layers;
    const bool validation = desc.validation.value() && hasLayer(kValidationLayer);
    if (desc.validation.value() && !validation) {
        // Counted like a validation warning, so that tests cannot pass unvalidated.
        log(LogLevel::Warning,
            "Vulkan: validation requested but VK_LAYER_KHRONOS_validation is not installed");
        countValidationMessage(false);
    }
    if (validation) layers.push_back(kValidationLayer);

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "Facet";
    app.pEngineName = "Facet";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();

    // FACET_VK_SYNC_VALIDATION=1 adds synchronization validation to the validation layer.
    const char* sync = std::getenv("FACET_VK_SYNC_VALIDATION");
    const VkValidationFeatureEnableEXT syncFeature =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncFeature;
    if (validation && sync && std::string(sync) == "1") info.pNext = &features;

    VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = debugCallback;
    messenger.pUserData = this;

    const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result != VK_SUCCESS)
        fail(ErrorCode::BackendUnavailable,
             std::string("Vulkan: vkCreateInstance failed with ") + resultName(result));
    if (debugUtils_) {
        cmdBeginLabel_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
        cmdEndLabel_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
        cmdInsertLabel_ = reinterpret_cast<PFN_vkCmdInsertDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdInsertDebugUtilsLabelEXT"));
    }
    if (validation && debugUtils_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        check(create(instance_, &messenger, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
}

void VKDevice::choosePhysicalDevice(bool needsPresent) {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    struct Candidate {
        VkPhysicalDevice device;
        VkPhysicalDeviceProperties props;
        uint32_t family;
        bool usable;
    };
    std::vector<Candidate> candidates;
    std::string listing;
    for (uint32_t i = 0; i < count; ++i) {
        Candidate c{devices[i], {}, 0, false};
        vkGetPhysicalDeviceProperties(devices[i], &c.props);
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &familyCount, families.data());
        for (uint32_t f = 0; f < familyCount && !c.usable; ++f) {
            VkBool32 present = VK_TRUE;
            if (needsPresent) vkGetPhysicalDeviceSurfaceSupportKHR(devices[i], f, surface_, &present);
            if ((families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) && present) c.family = f, c.usable = true;
        }
        c.usable = c.usable && c.props.apiVersion >= VK_API_VERSION_1_3;
        listing += "\n  " + std::to_string(i) + ": " + c.props.deviceName + " (Vulkan " +
                   versionString(c.props.apiVersion) + (c.usable ? ")" : ", unusable)");
        candidates.push_back(c);
    }
    const Candidate* chosen = nullptr;
    if (const char* wanted = std::getenv("FACET_VK_DEVICE"); wanted && *wanted) {
        const std::string w = wanted;
        const bool isIndex = std::all_of(
            w.begin(), w.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
        for (size_t i = 0; i < candidates.size() && !chosen; ++i)
            if ((isIndex && std::stoul(w) == i) ||
                (!isIndex && std::string(candidates[i].props.deviceName).find(w) != std::string::npos))
                chosen = &candidates[i];
        if (!chosen || !chosen->usable)
            fail(ErrorCode::BackendUnavailable, "Vulkan: FACET_VK_DEVICE='" + w +
                                                    "' names no usable device; the devices are:" +
                                                    (listing.empty() ? std::string(" none") : listing));
    } else {
        for (const Candidate& c : candidates)
            if (c.usable && (!chosen || typeRank(c.props.deviceType) < typeRank(chosen->props.deviceType)))
                chosen = &c;
        if (!chosen)
            fail(ErrorCode::BackendUnavailable,
                 "Vulkan: no device offers Vulkan 1.3 with a graphics queue" +
                     (needsPresent ? std::string(" that can present to the window") : "") +
                     "; the devices are:" + (listing.empty() ? std::string(" none") : listing));
    }
    physical_ = chosen->device;
    queueFamily_ = chosen->family;
}

void VKDevice::createDevice(bool needsSwapchain) {
    uint32_t extensionCount = 0;
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, nullptr);
    std::vector<VkExtensionProperties> available(extensionCount);
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, available.data());
    auto hasExtension = [&](const char* name) {
        return std::any_of(available.begin(), available.end(), [&](const VkExtensionProperties& e) {
            return std::strcmp(e.extensionName, name) == 0;
        });
    };
    VkPhysicalDeviceVertexAttributeDivisorFeaturesEXT hasDivisor{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VERTEX_ATTRIBUTE_DIVISOR_FEATURES_EXT};
    VkPhysicalDeviceVulkan13Features has13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features has12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    has12.pNext = &has13;
    const bool divisorExtension = hasExtension(VK_EXT_VERTEX_ATTRIBUTE_DIVISOR_EXTENSION_NAME);
    if (divisorExtension) has13.pNext = &hasDivisor;
    VkPhysicalDeviceFeatures2 has{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    has.pNext = &has12;
    vkGetPhysicalDeviceFeatures2(physical_, &has);
    if (!has13.dynamicRendering || !has13.synchronization2 || !has12.hostQueryReset)
        fail(ErrorCode::BackendUnavailable,
             "Vulkan: the device lacks dynamic rendering, synchronization2 or host query reset");

    VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    want13.dynamicRendering = VK_TRUE;
    want13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features want12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    want12.hostQueryReset = VK_TRUE;
    want12.pNext = &want13;
    VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    want.pNext = &want12;
    anisotropy_ = has.features.samplerAnisotropy;
    want.features.samplerAnisotropy = has.features.samplerAnisotropy;
    // Optional features: indirect draws (which Capabilities reports), and storage writes outside compute
    // shaders (enabled where the device has them; Capabilities does not report them yet).
    want.features.multiDrawIndirect = multiDrawIndirect_ = has.features.multiDrawIndirect;
    want.features.drawIndirectFirstInstance = indirectFirstInstance_ = has.features.drawIndirectFirstInstance;
    want.features.fragmentStoresAndAtomics = has.features.fragmentStoresAndAtomics;
    want.features.vertexPipelineStoresAndAtomics = has.features.vertexPipelineStoresAndAtomics;
    want.features.imageCubeArray = cubeArrays_ = has.features.imageCubeArray;
    want.features.depthClamp = depthClamp_ = has.features.depthClamp;
    want.features.depthBiasClamp = depthBiasClamp_ = has.features.depthBiasClamp;
    want12.drawIndirectCount = drawIndirectCount_ = has12.drawIndirectCount;
    shaderFloat16_ = has12.shaderFloat16;
    want12.shaderFloat16 = has12.shaderFloat16;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queueFamily_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    std::vector<const char*> extensions;
    if (needsSwapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    // A per-instance step rate above 1 (VertexBufferLayout::stepRate).
    VkPhysicalDeviceVertexAttributeDivisorFeaturesEXT wantDivisor{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VERTEX_ATTRIBUTE_DIVISOR_FEATURES_EXT};
    vertexStepRate_ = divisorExtension && hasDivisor.vertexAttributeInstanceRateDivisor;
    if (vertexStepRate_) {
        extensions.push_back(VK_EXT_VERTEX_ATTRIBUTE_DIVISOR_EXTENSION_NAME);
        wantDivisor.vertexAttributeInstanceRateDivisor = VK_TRUE;
        want13.pNext = &wantDivisor;
    }
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &want;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult result = vkCreateDevice(physical_, &info, nullptr, &device_);
    if (result != VK_SUCCESS)
        fail(ErrorCode::BackendUnavailable,
             std::string("Vulkan: vkCreateDevice failed with ") + resultName(result));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = queueFamily_;
    check(vkCreateCommandPool(device_, &pool, nullptr, &commandPool_), "vkCreateCommandPool");
}

void VKDevice::queryCapabilities() {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceMaintenance4Properties maintenance4{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
    VkPhysicalDeviceVertexAttributeDivisorPropertiesEXT divisor{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VERTEX_ATTRIBUTE_DIVISOR_PROPERTIES_EXT};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props2.pNext = &driver;
    driver.pNext = &maintenance3;
    maintenance3.pNext = &maintenance4;
    if (vertexStepRate_) maintenance4.pNext = &divisor;
    vkGetPhysicalDeviceProperties2(physical_, &props2);
    capabilities_.vertexStepRate = vertexStepRate_;
    capabilities_.maxVertexStepRate = vertexStepRate_ ? std::max(divisor.maxVertexAttribDivisor, 1u) : 1;
    const VkPhysicalDeviceProperties& p = props2.properties;
    const VkPhysicalDeviceLimits& l = p.limits;
    Capabilities& c = capabilities_;
    c.apiName = "Vulkan";
    c.apiVersion = versionString(p.apiVersion);
    c.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    c.deviceName = p.deviceName;
    c.limits.maxTextureSize2D = l.maxImageDimension2D;
    // A buffer gets one allocation of its own when large: it must fit one allocation and one heap.
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
    VkDeviceSize largestHeap = 0;
    for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
        largestHeap = std::max(largestHeap, memory.memoryHeaps[i].size);
    c.limits.maxBufferSize =
        std::min({maintenance4.maxBufferSize, maintenance3.maxMemoryAllocationSize, largestHeap});
    c.limits.maxTextureArrayLayers = l.maxImageArrayLayers;
    c.limits.maxTextureSize3D = l.maxImageDimension3D;
    c.limits.maxTextureSizeCube = l.maxImageDimensionCube;
    c.cubeArrays = cubeArrays_;
    c.depthClamp = depthClamp_;
    c.depthBiasClamp = depthBiasClamp_;
    c.limits.maxColorAttachments = std::min(l.maxColorAttachments, kMaxColorAttachments);
    c.limits.maxVertexAttributes = l.maxVertexInputAttributes;
    c.limits.maxUniformBufferRange = l.maxUniformBufferRange;
    c.limits.uniformBufferOffsetAlignment =
        static_cast<uint32_t>(std::max<VkDeviceSize>(l.minUniformBufferOffsetAlignment, 1));
    c.limits.maxPushConstantBytes = std::min(l.maxPushConstantsSize, kMaxPushConstantBytes);
    c.limits.maxSamplerAnisotropy = anisotropy_ ? l.maxSamplerAnisotropy : 1.0f;
    c.limits.maxStorageBufferRange = l.maxStorageBufferRange;
    c.limits.storageBufferOffsetAlignment =
        static_cast<uint32_t>(std::max<VkDeviceSize>(l.minStorageBufferOffsetAlignment, 1));
    for (uint32_t axis = 0; axis < 3; ++axis) {
        c.limits.maxComputeWorkGroupCount[axis] = l.maxComputeWorkGroupCount[axis];
        c.limits.maxComputeWorkGroupSize[axis] = l.maxComputeWorkGroupSize[axis];
    }
    c.limits.maxComputeWorkGroupInvocations = l.maxComputeWorkGroupInvocations;
    c.limits.maxComputeSharedMemoryBytes = l.maxComputeSharedMemorySize;
    c.multiDrawIndirect = multiDrawIndirect_;
    c.drawIndirectCount = drawIndirectCount_;
    c.indirectFirstInstance = indirectFirstInstance_;
    c.limits.maxDrawIndirectCount = multiDrawIndirect_ ? l.maxDrawIndirectCount : 1;
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
    maxDynamicUniformBuffers_ = l.maxDescriptorSetUniformBuffersDynamic;
    c.shaderFloat16 = shaderFloat16_;
    c.timestamps = l.timestampComputeAndGraphics && l.timestampPeriod > 0 &&
                   families[queueFamily_].timestampValidBits > 0;
    timestampPeriod_ = l.timestampPeriod;

    for (Format format : kAllFormats) {
        VkFormatProperties features;
        vkGetPhysicalDeviceFormatProperties(physical_, vkFormat(format), &features);
        const VkFormatFeatureFlags has = features.optimalTilingFeatures;
        const bool depth = isDepthFormat(format);
        FormatCapabilities& f = c.formats[static_cast<size_t>(format)];
        VkFormatFeatureFlags storage = VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
        if (formatInfo(format).isInteger) storage |= VK_FORMAT_FEATURE_STORAGE_IMAGE_ATOMIC_BIT;
        // GLSL has no layout qualifier for BGRA8: no shader could declare it.
        f.storage = !depth && format != Format::BGRA8_UNORM && (has & storage) == storage;
        f.sampled = (has & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT) != 0;
        f.linearFilter = f.sampled && (has & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0;
        f.renderTarget = (has & (depth ? VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT
                                       : VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT)) != 0;
        f.blend = !depth && (has & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT) != 0;
        if (!f.renderTarget) continue;
        VkImageFormatProperties image{};
        const VkImageUsageFlags usage =
            depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        if (vkGetPhysicalDeviceImageFormatProperties(physical_, vkFormat(format), VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL, usage, 0, &image) != VK_SUCCESS)
            continue;
        const VkSampleCountFlags framebuffer =
            depth ? l.framebufferDepthSampleCounts : l.framebufferColorSampleCounts;
        f.sampleCountMask = image.sampleCounts & framebuffer;
    }
}

void VKDevice::loadPipelineCache(const std::filesystem::path& cacheDir) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(physical_, &p);
    detail::CacheEntry entry;
    if (!cacheDir.empty()) {
        char name[96];
        std::snprintf(name, sizeof name, "vulkan-pipelines-%04x-%04x.bin", p.vendorID, p.deviceID);
        pipelineCachePath_ = cacheDir / name;
        pipelineCacheKey_ = pipelineCacheKey(p);
        entry = detail::readCacheFile(pipelineCachePath_, kPipelineCacheMagic, pipelineCacheKey_);
        // The driver's own header (length, version, vendor, device, cache UUID) must match this device too.
        const std::vector<uint8_t>& blob = entry.payload;
        uint32_t headerLength = 0, headerVersion = 0, vendor = 0, device = 0;
        if (blob.size() >= 32) {
            std::memcpy(&headerLength, &blob[0], 4);
            std::memcpy(&headerVersion, &blob[4], 4);
            std::memcpy(&vendor, &blob[8], 4);
            std::memcpy(&device, &blob[12], 4);
        }
        const bool matches = headerLength >= 32 && headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE &&
                             vendor == p.vendorID && device == p.deviceID &&
                             std::memcmp(&blob[16], p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
        if (entry.status == detail::CacheEntry::Status::Corrupt ||
            (entry.status == detail::CacheEntry::Status::Valid && !matches)) {
            log(LogLevel::Warning,
                "Vulkan pipeline cache " + pipelineCachePath_.string() + " is stale or corrupt; discarded");
            entry.payload.clear();
        }
    }
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = entry.payload.size();
    info.pInitialData = entry.payload.empty() ? nullptr : entry.payload.data();
    check(vkCreatePipelineCache(device_, &info, nullptr, &pipelineCache_), "vkCreatePipelineCache");
}

void VKDevice::savePipelineCache() noexcept {
    if (pipelineCachePath_.empty()) return;
    size_t size = 0;
    if (vkGetPipelineCacheData(device_, pipelineCache_, &size, nullptr) != VK_SUCCESS || size == 0) return;
    std::vector<uint8_t> blob(size);
    if (vkGetPipelineCacheData(device_, pipelineCache_, &size, blob.data()) != VK_SUCCESS) return;
    blob.resize(size);
    detail::writeCacheFile(pipelineCachePath_, kPipelineCacheMagic, pipelineCacheKey_, blob);
}

void VKDevice::name(VkObjectType type, uint64_t handle, const std::string& text) const {
    if (!debugUtils_ || text.empty()) return;
    static auto setName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    if (!setName) return;
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = text.c_str();
    setName(device_, &info);
}

void VKDevice::beginLabel(VkCommandBuffer commands, const std::string& label) const {
    if (!cmdBeginLabel_) return;
    VkDebugUtilsLabelEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    info.pLabelName = label.c_str();
    cmdBeginLabel_(commands, &info);
}

void VKDevice::endLabel(VkCommandBuffer commands) const {
    if (cmdEndLabel_) cmdEndLabel_(commands);
}

void VKDevice::insertLabel(VkCommandBuffer commands, const std::string& label) const {
    if (!cmdInsertLabel_) return;
    VkDebugUtilsLabelEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    info.pLabelName = label.c_str();
    cmdInsertLabel_(commands, &info);
}

void VKDevice::onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message) {
    const bool isError = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    log(isError ? LogLevel::Error : LogLevel::Warning, std::string("Vulkan validation: ") + message);
    countValidationMessage(isError);
}

// ---- Submissions and deferred destruction

VkCommandBuffer VKDevice::allocateCommandBuffer() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = commandPool_;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device_, &info, &commands), "vkAllocateCommandBuffers");
    return commands;
}

void VKDevice::freeCommandBuffer(VkCommandBuffer commands) noexcept {
    vkFreeCommandBuffers(device_, commandPool_, 1, &commands);
}

uint64_t VKDevice::submitCommands(VkCommandBuffer commands, const std::vector<VkSemaphore>& wait,
                                  const std::vector<VkSemaphore>& signal) {
    retire();
    VkFence fence = VK_NULL_HANDLE;
    if (!freeFences_.empty()) {
        fence = freeFences_.back();
        freeFences_.pop_back();
    } else {
        VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device_, &info, nullptr, &fence), "vkCreateFence");
    }
    std::vector<VkSemaphoreSubmitInfo> waits, signals;
    for (VkSemaphore s : wait)
        waits.push_back({VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO, nullptr, s, 0,
                         VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0});
    for (VkSemaphore s : signal)
        signals.push_back({VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO, nullptr, s, 0,
                           VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0});
    VkCommandBufferSubmitInfo buffer{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    buffer.commandBuffer = commands;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = static_cast<uint32_t>(waits.size());
    submit.pWaitSemaphoreInfos = waits.data();
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &buffer;
    submit.signalSemaphoreInfoCount = static_cast<uint32_t>(signals.size());
    submit.pSignalSemaphoreInfos = signals.data();
    const VkResult result = vkQueueSubmit2(queue_, 1, &submit, fence);
    if (result != VK_SUCCESS) {
        freeFences_.push_back(fence);
        vkFailure(result, "vkQueueSubmit2");
    }
    inFlight_.push_back({nextSerial_, fence, VK_NULL_HANDLE});
    return nextSerial_++;
}

uint64_t VKDevice::submitImmediate(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBuffer commands = allocateCommandBuffer();
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    try {
        check(vkBeginCommandBuffer(commands, &begin), "vkBeginCommandBuffer");
        fullBarrier(commands);
        record(commands);
        fullBarrier(commands);
        check(vkEndCommandBuffer(commands), "vkEndCommandBuffer");
        const uint64_t serial = submitCommands(commands);
        inFlight_.back().oneOff = commands;
        return serial;
    } catch (...) {
        freeCommandBuffer(commands);
        throw;
    }
}

void VKDevice::retire() noexcept {
    while (!inFlight_.empty() && vkGetFenceStatus(device_, inFlight_.front().fence) == VK_SUCCESS) {
        const InFlight done = inFlight_.front();
        inFlight_.pop_front();
        vkResetFences(device_, 1, &done.fence);
        freeFences_.push_back(done.fence);
        if (done.oneOff) freeCommandBuffer(done.oneOff);
        completedSerial_ = done.serial;
    }
    while (!deletions_.empty() && deletions_.front().first <= completedSerial_) {
        deletions_.front().second();
        deletions_.pop_front();
    }
}

bool VKDevice::serialDone(uint64_t serial) {
    retire();
    return serial <= completedSerial_;
}

void VKDevice::waitForSerial(uint64_t serial) {
    while (!serialDone(serial)) {
        if (inFlight_.empty()) return; // never submitted
        const VkResult result = vkWaitForFences(device_, 1, &inFlight_.front().fence, VK_TRUE, UINT64_MAX);
        if (result != VK_SUCCESS) vkFailure(result, "vkWaitForFences");
    }
}

void VKDevice::destroyLater(std::function<void()> destroy) noexcept {
    // Lists being recorded will be submitted after everything so far: wait for those submissions too.
    const uint64_t serial = nextSerial_ - 1 + openCommandLists_;
    if (serial <= completedSerial_ && deletions_.empty()) {
        destroy();
        return;
    }
    deletions_.emplace_back(serial, std::move(destroy));
}

void VKDevice::waitIdle() {
    check(vkQueueWaitIdle(queue_), "vkQueueWaitIdle");
    retire();
}

// ---- Object creation

std::unique_ptr<detail::BufferObject> VKDevice::createBuffer(const BufferDesc& desc,
                                                             const void* initialData) {
    auto buffer = std::make_unique<VKBuffer>(*this, desc);
    if (initialData) buffer->upload(0, initialData, desc.size);
    return buffer;
}

std::unique_ptr<detail::BufferObject> VKDevice::cloneBuffer(const detail::BufferObject& source) {
    BufferDesc desc = source.desc();
    desc.name = source.name() + " (copy)";
    auto copy = std::make_unique<VKBuffer>(*this, desc);
    const VkBuffer src = static_cast<const VKBuffer&>(source).handle(), dst = copy->handle();
    submitImmediate([&](VkCommandBuffer cb) {
        const VkBufferCopy region{0, 0, desc.size};
        vkCmdCopyBuffer(cb, src, dst, 1, &region);
    });
    return copy;
}

std::unique_ptr<detail::TextureObject> VKDevice::createTexture(const TextureDesc& desc) {
    return std::make_unique<VKTexture>(*this, desc);
}

std::unique_ptr<detail::TextureObject> VKDevice::cloneTexture(const detail::TextureObject& source) {
    TextureDesc desc = source.desc();
    desc.name = source.name() + " (copy)";
    auto copy = std::make_unique<VKTexture>(*this, desc);
    const VkImage src = static_cast<const VKTexture&>(source).image(), dst = copy->image();
    const VkImageSubresourceRange whole{aspectsOf(desc.format), 0, VK_REMAINING_MIP_LEVELS, 0,
                                        VK_REMAINING_ARRAY_LAYERS};
    submitImmediate([&](VkCommandBuffer cb) {
        Barriers barriers;
        barriers.toUse(src, desc, ImageUse::TransferSrc, whole);
        barriers.toUse(dst, desc, ImageUse::TransferDst, whole);
        barriers.record(cb);
        std::vector<VkImageCopy> regions;
        const bool volume = desc.type == TextureType::Texture3D;
        for (uint32_t mip = 0; mip < desc.mipLevels; ++mip) {
            VkImageCopy r{};
            r.srcSubresource = {aspectsOf(desc.format), mip, 0, desc.layers};
            r.dstSubresource = r.srcSubresource;
            r.extent = {mipExtent(desc.width, mip), mipExtent(desc.height, mip),
                        volume ? mipExtent(desc.depth, mip) : 1};
            regions.push_back(r);
        }
        vkCmdCopyImage(cb, src, imageState(desc, ImageUse::TransferSrc).layout, dst,
                       imageState(desc, ImageUse::TransferDst).layout, static_cast<uint32_t>(regions.size()),
                       regions.data());
        barriers.toRest(src, desc, ImageUse::TransferSrc, whole);
        barriers.toRest(dst, desc, ImageUse::TransferDst, whole);
        barriers.record(cb);
    });
    return copy;
}

std::shared_ptr<const detail::SamplerObject> VKDevice::createSampler(const SamplerDesc& desc) {
    return std::make_shared<VKSampler>(*this, desc, anisotropy_);
}

std::shared_ptr<const detail::ShaderObject> VKDevice::createShader(const CompiledShader& compiled) {
    return std::make_shared<VKShader>(*this, compiled);
}

void VKDevice::checkShaderOwner(const Shader* shader, const std::string& pipeline) const {
    if (dynamic_cast<const VKShader*>(&shader->object()) == nullptr)
        fail(ErrorCode::InvalidArgument,
             "pipeline '" + pipeline + "': its shader belongs to another backend");
    if (&shader->object().device() != this)
        fail(ErrorCode::InvalidArgument, "pipeline '" + pipeline + "': its shader belongs to another device");
}

std::shared_ptr<const detail::PipelineObject> VKDevice::createPipeline(const GraphicsPipelineDesc& desc) {
    checkShaderOwner(desc.shader, desc.name);
    return std::make_shared<VKPipeline>(*this, desc);
}

std::shared_ptr<const detail::ComputePipelineObject>
VKDevice::createComputePipeline(const ComputePipelineDesc& desc) {
    checkShaderOwner(desc.shader, desc.name);
    return std::make_shared<VKComputePipeline>(*this, desc);
}

std::unique_ptr<detail::CommandListObject> VKDevice::createCommandList(const std::string& name) {
    return std::make_unique<VKCommandList>(*this, name);
}

std::unique_ptr<detail::GpuTimerObject> VKDevice::createGpuTimer(const std::string& name) {
    return std::make_unique<VKTimer>(*this, name);
}

void VKDevice::submit(detail::CommandListObject& commands) {
    static_cast<VKCommandList&>(commands).submit();
}

Texture& VKDevice::acquireSwapchainTexture() {
    return swapchain_->acquire();
}
void VKDevice::present() {
    swapchain_->present();
}

} // namespace facet::vk
