#include "vk_objects.hpp"

#include "facet/error.hpp"
#include "vk_common.hpp"
#include "vk_device.hpp"
#include "vk_sync.hpp"

#include <algorithm>
#include <cstring>

namespace facet::vk {
namespace {

VkBufferUsageFlags bufferUsage(BufferUsage usage) {
    VkBufferUsageFlags flags = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    if (hasAny(usage, BufferUsage::Vertex)) flags |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    if (hasAny(usage, BufferUsage::Index)) flags |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    if (hasAny(usage, BufferUsage::Uniform)) flags |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    if (hasAny(usage, BufferUsage::Storage)) flags |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    if (hasAny(usage, BufferUsage::Indirect)) flags |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
    return flags;
}

VkShaderStageFlags stageFlags(ShaderStageBits stages) {
    VkShaderStageFlags flags = 0;
    if (hasAny(stages, ShaderStageBits::Vertex)) flags |= VK_SHADER_STAGE_VERTEX_BIT;
    if (hasAny(stages, ShaderStageBits::Fragment)) flags |= VK_SHADER_STAGE_FRAGMENT_BIT;
    if (hasAny(stages, ShaderStageBits::Compute)) flags |= VK_SHADER_STAGE_COMPUTE_BIT;
    return flags;
}

} // namespace

LevelRegion levelRegion(const TextureDesc& desc, uint32_t mip, uint32_t layer, VkImageAspectFlags aspect) {
    // A 3D image has one array layer: its slices are depths.
    const bool volume = desc.type == TextureType::Texture3D;
    return {{aspect, mip, volume ? 0 : layer, 1},
            {0, 0, volume ? int32_t(layer) : 0},
            {mipExtent(desc.width, mip), mipExtent(desc.height, mip), 1}};
}

VkBufferImageCopy bufferRegion(const TextureDesc& desc, uint32_t mip, uint32_t layer,
                               VkImageAspectFlags aspect, VkDeviceSize bufferOffset) {
    const LevelRegion r = levelRegion(desc, mip, layer, aspect);
    VkBufferImageCopy region{};
    region.bufferOffset = bufferOffset;
    region.imageSubresource = r.subresource;
    region.imageOffset = r.offset;
    region.imageExtent = r.extent;
    return region;
}

uint64_t levelBytes(const TextureDesc& desc, uint32_t mip) {
    return uint64_t(mipExtent(desc.width, mip)) * mipExtent(desc.height, mip) *
           formatInfo(desc.format).bytesPerTexel;
}

// ---- VKBuffer

VKBuffer::VKBuffer(VKDevice& device, const BufferDesc& desc, bool hostVisible)
    : BufferObject(device, desc), vkDevice_(device) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = desc.size;
    info.usage = bufferUsage(desc.usage);
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(device.handle(), &info, nullptr, &buffer_), "vkCreateBuffer");
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device.handle(), buffer_, &requirements);
    try {
        allocation_ = device.memory().allocate(requirements, hostVisible);
        check(vkBindBufferMemory(device.handle(), buffer_, allocation_.memory, allocation_.offset),
              "vkBindBufferMemory");
    } catch (...) {
        device.memory().free(allocation_);
        vkDestroyBuffer(device.handle(), buffer_, nullptr);
        throw;
    }
    device.name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<uint64_t>(buffer_), name());
}

void VKBuffer::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater([&device, buffer = buffer_, allocation = allocation_] {
        vkDestroyBuffer(device.handle(), buffer, nullptr);
        device.memory().free(allocation);
    });
}

void VKBuffer::upload(uint64_t offset, const void* data, uint64_t size) {
    // Staged and copied on the queue, so the write lands after every command list submitted before it.
    auto staging = std::make_shared<VKBuffer>(
        vkDevice_, BufferDesc{size, BufferUsage::TransferSrc, "upload staging"}, true);
    std::memcpy(staging->mapped(), data, size);
    const VkBuffer src = staging->handle(), dst = buffer_;
    vkDevice_.submitImmediate([&](VkCommandBuffer cb) {
        const VkBufferCopy region{0, offset, size};
        vkCmdCopyBuffer(cb, src, dst, 1, &region);
    });
}

void VKBuffer::read(uint64_t offset, void* out, uint64_t size) const {
    VKBuffer staging(vkDevice_, BufferDesc{size, BufferUsage::TransferDst, "read-back staging"}, true);
    const VkBuffer src = buffer_, dst = staging.handle();
    const uint64_t serial = vkDevice_.submitImmediate([&](VkCommandBuffer cb) {
        const VkBufferCopy region{offset, 0, size};
        vkCmdCopyBuffer(cb, src, dst, 1, &region);
    });
    vkDevice_.waitForSerial(serial);
    std::memcpy(out, staging.mapped(), size);
}

// ---- VKTexture

VKTexture::VKTexture(VKDevice& device, const TextureDesc& desc)
    : TextureObject(device, desc), vkDevice_(device),
      restingLayout_(imageState(desc, ImageUse::Resting).layout) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    const bool volume = desc.type == TextureType::Texture3D;
    info.imageType = volume ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
    if (desc.type == TextureType::Cube || desc.type == TextureType::CubeArray)
        info.flags |= VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    // Rendering into one slice of a 3D image goes through a 2D view of it.
    if (volume && hasAny(desc.usage, TextureUsage::RenderTarget))
        info.flags |= VK_IMAGE_CREATE_2D_ARRAY_COMPATIBLE_BIT;
    info.format = vkFormat(desc.format);
    info.extent = {desc.width, desc.height, desc.depth};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = vkSamples(desc.samples);
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (hasAny(desc.usage, TextureUsage::Sampled)) info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    if (hasAny(desc.usage, TextureUsage::Storage)) info.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    if (hasAny(desc.usage, TextureUsage::RenderTarget))
        info.usage |= isDepthFormat(desc.format) ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                                                 : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    const VkResult created = vkCreateImage(device.handle(), &info, nullptr, &image_);
    if (created == VK_ERROR_FORMAT_NOT_SUPPORTED)
        fail(ErrorCode::Unsupported, "texture '" + desc.name + "': the Vulkan device cannot make a " +
                                         std::string(toString(desc.format)) + " image with these usages");
    check(created, "vkCreateImage");
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device.handle(), image_, &requirements);
    try {
        allocation_ = device.memory().allocate(requirements, false);
        check(vkBindImageMemory(device.handle(), image_, allocation_.memory, allocation_.offset),
              "vkBindImageMemory");
        createViews();
    } catch (...) {
        device.memory().free(allocation_);
        vkDestroyImage(device.handle(), image_, nullptr);
        throw;
    }
    device.name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<uint64_t>(image_), name());
    const VkImage image = image_;
    const VkImageAspectFlags aspects = aspectsOf(desc.format);
    const VkImageLayout resting = restingLayout_;
    device.submitImmediate([&](VkCommandBuffer cb) {
        transitionLayout(cb, image, aspects, VK_IMAGE_LAYOUT_UNDEFINED, resting);
    });
}

VKTexture::VKTexture(VKDevice& device, const TextureDesc& desc, VkImage swapchainImage)
    : TextureObject(device, desc), vkDevice_(device), image_(swapchainImage), ownsImage_(false),
      restingLayout_(imageState(desc, ImageUse::Resting).layout) {}

void VKTexture::createViews() {
    if (!hasAny(desc().usage, TextureUsage::Sampled)) return;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image_;
    view.viewType = vkViewType(desc().type);
    view.format = vkFormat(desc().format);
    // Depth formats are sampled through their depth aspect only.
    const VkImageAspectFlags aspect =
        isDepthFormat(desc().format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    view.subresourceRange = {aspect, 0, desc().mipLevels, 0, desc().layers};
    check(vkCreateImageView(vkDevice_.handle(), &view, nullptr, &sampledView_), "vkCreateImageView");
}

VkImageView VKTexture::attachmentView(uint32_t mip, uint32_t layer) const {
    auto it = attachmentViews_.find({mip, layer});
    if (it != attachmentViews_.end()) return it->second;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = vkFormat(desc().format);
    view.subresourceRange = {aspectsOf(desc().format), mip, 1, layer, 1};
    VkImageView handle = VK_NULL_HANDLE;
    check(vkCreateImageView(vkDevice_.handle(), &view, nullptr, &handle), "vkCreateImageView");
    attachmentViews_.emplace(std::make_pair(mip, layer), handle);
    return handle;
}

VkImageView VKTexture::storageView(uint32_t mip) const {
    auto it = storageViews_.find(mip);
    if (it != storageViews_.end()) return it->second;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image_;
    view.viewType = vkViewType(desc().type);
    view.format = vkFormat(desc().format);
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 1, 0, desc().layers};
    VkImageView handle = VK_NULL_HANDLE;
    check(vkCreateImageView(vkDevice_.handle(), &view, nullptr, &handle), "vkCreateImageView");
    storageViews_.emplace(mip, handle);
    return handle;
}

void VKTexture::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    std::vector<VkImageView> views;
    for (const auto& [key, v] : attachmentViews_) views.push_back(v);
    for (const auto& [key, v] : storageViews_) views.push_back(v);
    if (sampledView_) views.push_back(sampledView_);
    const VkImage image = ownsImage_ ? image_ : VK_NULL_HANDLE;
    vkDevice_.destroyLater([&device, views, image, allocation = allocation_] {
        for (VkImageView v : views) vkDestroyImageView(device.handle(), v, nullptr);
        if (image) {
            vkDestroyImage(device.handle(), image, nullptr);
            device.memory().free(allocation);
        }
    });
}

void VKTexture::upload(uint32_t mip, uint32_t layer, const void* data, uint64_t size) {
    auto staging = std::make_unique<VKBuffer>(
        vkDevice_, BufferDesc{size, BufferUsage::TransferSrc, "texture staging"}, true);
    std::memcpy(staging->mapped(), data, size);
    const VkBuffer src = staging->handle();
    const VkImage dst = image_;
    const VkBufferImageCopy region =
        bufferRegion(desc(), mip, layer,
                     isDepthFormat(desc().format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT);
    const VkImageSubresourceRange range = levelRange(desc(), mip, layer);
    vkDevice_.submitImmediate([&](VkCommandBuffer cb) {
        Barriers barriers;
        barriers.toUse(dst, desc(), ImageUse::TransferDst, range);
        barriers.record(cb);
        vkCmdCopyBufferToImage(cb, src, dst, imageState(desc(), ImageUse::TransferDst).layout, 1, &region);
        barriers.toRest(dst, desc(), ImageUse::TransferDst, range);
        barriers.record(cb);
    });
}

TextureData VKTexture::read(uint32_t mip, uint32_t layer) const {
    TextureData data;
    data.format = desc().format;
    data.width = mipExtent(desc().width, mip);
    data.height = mipExtent(desc().height, mip);
    const uint64_t bytes = levelBytes(desc(), mip);
    const uint64_t texels = uint64_t(data.width) * data.height;
    const bool depthStencil = desc().format == Format::D24_UNORM_S8_UINT;
    // D24S8: the depth aspect arrives as 32-bit words (depth in the low 24 bits), the stencil as bytes after
    // it.
    VKBuffer staging(
        vkDevice_,
        BufferDesc{bytes + (depthStencil ? texels : 0), BufferUsage::TransferDst, "texture read-back"}, true);
    const VkBuffer dst = staging.handle();
    const VkImage src = image_;
    std::vector<VkBufferImageCopy> regions;
    if (depthStencil) {
        regions.push_back(bufferRegion(desc(), mip, layer, VK_IMAGE_ASPECT_DEPTH_BIT));
        regions.push_back(bufferRegion(desc(), mip, layer, VK_IMAGE_ASPECT_STENCIL_BIT, bytes));
    } else {
        regions.push_back(bufferRegion(desc(), mip, layer,
                                       isDepthFormat(desc().format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                    : VK_IMAGE_ASPECT_COLOR_BIT));
    }
    const VkImageSubresourceRange range = levelRange(desc(), mip, layer);
    const uint64_t serial = vkDevice_.submitImmediate([&](VkCommandBuffer cb) {
        Barriers barriers;
        barriers.toUse(src, desc(), ImageUse::TransferSrc, range);
        barriers.record(cb);
        vkCmdCopyImageToBuffer(cb, src, imageState(desc(), ImageUse::TransferSrc).layout, dst,
                               static_cast<uint32_t>(regions.size()), regions.data());
        barriers.toRest(src, desc(), ImageUse::TransferSrc, range);
        barriers.record(cb);
    });
    vkDevice_.waitForSerial(serial);
    data.bytes.resize(bytes);
    std::memcpy(data.bytes.data(), staging.mapped(), bytes);
    if (depthStencil) {
        for (uint64_t i = 0; i < texels; ++i) {
            uint32_t v;
            std::memcpy(&v, &data.bytes[i * 4], 4);
            v = (v & 0xffffffu) | (uint32_t(std::to_integer<uint8_t>(staging.mapped()[bytes + i])) << 24);
            std::memcpy(&data.bytes[i * 4], &v, 4);
        }
    }
    return data;
}

// ---- VKSampler

VKSampler::VKSampler(VKDevice& device, const SamplerDesc& desc, bool anisotropy)
    : SamplerObject(device, desc), vkDevice_(device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = desc.magFilter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.minFilter = desc.minFilter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.mipmapMode =
        desc.mipFilter == MipFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = vkWrap(desc.wrapU);
    info.addressModeV = vkWrap(desc.wrapV);
    info.addressModeW = vkWrap(desc.wrapW);
    info.minLod = desc.minLod;
    // Without a mip filter only the base level is read: the spec's way is a maximum LOD of 0.25.
    info.maxLod = desc.mipFilter == MipFilter::None ? 0.25f : desc.maxLod;
    if (desc.mipFilter == MipFilter::None) info.minLod = 0.0f;
    const float maxAnisotropy = device.capabilities().limits.maxSamplerAnisotropy;
    info.anisotropyEnable = anisotropy && desc.maxAnisotropy > 1.0f ? VK_TRUE : VK_FALSE;
    info.maxAnisotropy = std::min(desc.maxAnisotropy, maxAnisotropy);
    const VkBorderColor borders[] = {VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK,
                                     VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK, VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE};
    info.borderColor = borders[static_cast<size_t>(desc.borderColor)];
    info.compareEnable = desc.compare.has_value();
    info.compareOp = desc.compare ? vkCompare(*desc.compare) : VK_COMPARE_OP_NEVER;
    check(vkCreateSampler(device.handle(), &info, nullptr, &sampler_), "vkCreateSampler");
    device.name(VK_OBJECT_TYPE_SAMPLER, reinterpret_cast<uint64_t>(sampler_), name());
}

void VKSampler::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater(
        [&device, sampler = sampler_] { vkDestroySampler(device.handle(), sampler, nullptr); });
}

// ---- VKShader

VKShader::VKShader(VKDevice& device, const CompiledShader& compiled)
    : ShaderObject(device, compiled), vkDevice_(device) {
    auto cleanup = [&] { releaseApiObject(); };
    try {
        for (const ShaderStageCode& stage : compiled.stages) {
            VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
            info.codeSize = stage.spirv.size() * 4;
            info.pCode = stage.spirv.data();
            VkShaderModule module = VK_NULL_HANDLE;
            check(vkCreateShaderModule(device.handle(), &info, nullptr, &module), "vkCreateShaderModule");
            const VkShaderStageFlagBits bit = stage.stage == ShaderStage::Vertex ? VK_SHADER_STAGE_VERTEX_BIT
                                              : stage.stage == ShaderStage::Fragment
                                                  ? VK_SHADER_STAGE_FRAGMENT_BIT
                                                  : VK_SHADER_STAGE_COMPUTE_BIT;
            modules_.emplace_back(bit, module);
        }
        const ShaderReflection& r = reflection();
        dynamicUniforms_ = r.uniformBlocks.size() <= device.maxDynamicUniformBuffers();
        const VkDescriptorType uniformType =
            dynamicUniforms_ ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        std::array<std::vector<VkDescriptorSetLayoutBinding>, kMaxSets> bindings;
        auto add = [&](const auto& resources, VkDescriptorType type) {
            for (const auto& res : resources) {
                bindings[res.set].push_back({res.binding, type, 1, stageFlags(res.stages), nullptr});
                setCount_ = std::max(setCount_, res.set + 1);
            }
        };
        add(r.uniformBlocks, uniformType);
        add(r.sampledImages, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
        add(r.storageBlocks, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
        add(r.storageImages, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
        for (uint32_t set = 0; set < setCount_; ++set) {
            VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
            info.bindingCount = static_cast<uint32_t>(bindings[set].size());
            info.pBindings = bindings[set].data();
            check(vkCreateDescriptorSetLayout(device.handle(), &info, nullptr, &setLayouts_[set]),
                  "vkCreateDescriptorSetLayout");
        }
        VkPushConstantRange range{};
        if (r.pushConstants) {
            pushStages_ = stageFlags(r.pushConstants->stages);
            range = {pushStages_, 0, r.pushConstants->size};
        }
        // FNV-1a over the push-constant range, then each set's bindings in order.
        uint64_t hash = 14695981039346656037ull;
        auto mix = [&hash](uint64_t v) { hash = (hash ^ v) * 1099511628211ull; };
        mix(range.stageFlags), mix(range.size);
        for (uint32_t set = 0; set < kMaxSets; ++set) {
            std::sort(bindings[set].begin(), bindings[set].end(),
                      [](const auto& a, const auto& b) { return a.binding < b.binding; });
            mix(0x5e7u + set);
            for (const VkDescriptorSetLayoutBinding& b : bindings[set])
                mix(b.binding), mix(uint64_t(b.descriptorType)), mix(b.stageFlags);
            layoutPrefix_[set] = hash;
        }
        VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        info.setLayoutCount = setCount_;
        info.pSetLayouts = setLayouts_.data();
        info.pushConstantRangeCount = r.pushConstants ? 1 : 0;
        info.pPushConstantRanges = &range;
        check(vkCreatePipelineLayout(device.handle(), &info, nullptr, &layout_), "vkCreatePipelineLayout");
    } catch (...) {
        cleanup();
        modules_.clear();
        throw;
    }
}

void VKShader::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater([&device, modules = modules_, sets = setLayouts_, layout = layout_] {
        for (const auto& [stage, module] : modules) vkDestroyShaderModule(device.handle(), module, nullptr);
        for (VkDescriptorSetLayout s : sets)
            if (s) vkDestroyDescriptorSetLayout(device.handle(), s, nullptr);
        if (layout) vkDestroyPipelineLayout(device.handle(), layout, nullptr);
    });
}

// ---- VKPipeline

VKPipeline::VKPipeline(VKDevice& device, const GraphicsPipelineDesc& desc)
    : PipelineObject(device, desc), vkDevice_(device),
      shader_(static_cast<const VKShader&>(PipelineObject::shader().object())) {
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    for (const auto& [stage, module] : shader_.modules()) {
        VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        s.stage = stage;
        s.module = module;
        s.pName = "main";
        stages.push_back(s);
    }
    std::vector<VkVertexInputBindingDescription> buffers;
    std::vector<VkVertexInputBindingDivisorDescriptionEXT> divisors;
    // Only slots an attribute reads exist for Vulkan, as for Facet: the others need no buffer bound.
    for (uint32_t slot = 0; slot < desc.vertexLayout.buffers.size(); ++slot) {
        if (!(requiredVertexSlots() & (1u << slot))) continue;
        const VertexBufferLayout& b = desc.vertexLayout.buffers[slot];
        buffers.push_back(
            {slot, b.stride, b.perInstance ? VK_VERTEX_INPUT_RATE_INSTANCE : VK_VERTEX_INPUT_RATE_VERTEX});
        if (b.perInstance && b.stepRate != 1) divisors.push_back({slot, b.stepRate});
    }
    VkPipelineVertexInputDivisorStateCreateInfoEXT divisorState{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_DIVISOR_STATE_CREATE_INFO_EXT};
    divisorState.vertexBindingDivisorCount = static_cast<uint32_t>(divisors.size());
    divisorState.pVertexBindingDivisors = divisors.data();
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (const VertexAttribute& a : desc.vertexLayout.attributes)
        attributes.push_back({a.location, a.bufferSlot, vkVertexFormat(a.format), a.offset});
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = static_cast<uint32_t>(buffers.size());
    vertexInput.pVertexBindingDescriptions = buffers.data();
    vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();
    if (!divisors.empty()) vertexInput.pNext = &divisorState;
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = vkTopology(desc.topology);
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode == CullMode::None    ? VK_CULL_MODE_NONE
                      : desc.cullMode == CullMode::Front ? VK_CULL_MODE_FRONT_BIT
                                                         : VK_CULL_MODE_BACK_BIT;
    // The viewport's negative height makes framebuffer winding match NDC winding (y up).
    raster.frontFace = desc.frontFace == FrontFace::CounterClockwise ? VK_FRONT_FACE_COUNTER_CLOCKWISE
                                                                     : VK_FRONT_FACE_CLOCKWISE;
    raster.lineWidth = 1.0f;
    raster.depthClampEnable = desc.depth.clamp;
    raster.depthBiasEnable = desc.depth.biasConstant != 0.0f || desc.depth.biasSlope != 0.0f;
    raster.depthBiasConstantFactor = desc.depth.biasConstant;
    raster.depthBiasSlopeFactor = desc.depth.biasSlope;
    raster.depthBiasClamp = desc.depth.biasClamp;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = vkSamples(desc.samples);
    multisample.alphaToCoverageEnable = desc.alphaToCoverage;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    const bool hasDepth = desc.depthFormat != Format::Undefined;
    depth.depthTestEnable = hasDepth && (desc.depth.testEnable || desc.depth.writeEnable);
    depth.depthWriteEnable = hasDepth && desc.depth.writeEnable;
    depth.depthCompareOp = desc.depth.testEnable ? vkCompare(desc.depth.compare) : VK_COMPARE_OP_ALWAYS;
    depth.stencilTestEnable = desc.stencil.enable;
    auto stencilFace = [&](const StencilFace& f) {
        return VkStencilOpState{vkStencilOp(f.fail),
                                vkStencilOp(f.pass),
                                vkStencilOp(f.depthFail),
                                vkCompare(f.compare),
                                desc.stencil.readMask,
                                desc.stencil.writeMask,
                                0};
    };
    depth.front = stencilFace(desc.stencil.front);
    depth.back = stencilFace(desc.stencil.back);
    std::vector<VkPipelineColorBlendAttachmentState> blends;
    for (size_t i = 0; i < desc.colorFormats.size(); ++i) {
        const BlendState b = i < desc.blend.size() ? desc.blend[i] : BlendState{};
        VkPipelineColorBlendAttachmentState s{};
        s.blendEnable = b.enable;
        s.srcColorBlendFactor = vkBlendFactor(b.srcColor);
        s.dstColorBlendFactor = vkBlendFactor(b.dstColor);
        s.colorBlendOp = vkBlendOp(b.colorOp);
        s.srcAlphaBlendFactor = vkBlendFactor(b.srcAlpha);
        s.dstAlphaBlendFactor = vkBlendFactor(b.dstAlpha);
        s.alphaBlendOp = vkBlendOp(b.alphaOp);
        s.colorWriteMask = (hasAny(b.writeMask, ColorMask::R) ? VK_COLOR_COMPONENT_R_BIT : 0) |
                           (hasAny(b.writeMask, ColorMask::G) ? VK_COLOR_COMPONENT_G_BIT : 0) |
                           (hasAny(b.writeMask, ColorMask::B) ? VK_COLOR_COMPONENT_B_BIT : 0) |
                           (hasAny(b.writeMask, ColorMask::A) ? VK_COLOR_COMPONENT_A_BIT : 0);
        blends.push_back(s);
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<uint32_t>(blends.size());
    blend.pAttachments = blends.data();
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                            VK_DYNAMIC_STATE_STENCIL_REFERENCE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = desc.stencil.enable ? 3 : 2;
    dynamic.pDynamicStates = dynamicStates;
    std::vector<VkFormat> colorFormats;
    for (Format f : desc.colorFormats) colorFormats.push_back(vkFormat(f));
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<uint32_t>(colorFormats.size());
    rendering.pColorAttachmentFormats = colorFormats.data();
    rendering.depthAttachmentFormat = hasDepth ? vkFormat(desc.depthFormat) : VK_FORMAT_UNDEFINED;
    rendering.stencilAttachmentFormat =
        formatInfo(desc.depthFormat).hasStencil ? vkFormat(desc.depthFormat) : VK_FORMAT_UNDEFINED;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = static_cast<uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = shader_.layout();
    check(vkCreateGraphicsPipelines(device.handle(), device.pipelineCache(), 1, &info, nullptr, &pipeline_),
          "vkCreateGraphicsPipelines");
    device.name(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), name());
}

void VKPipeline::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater(
        [&device, pipeline = pipeline_] { vkDestroyPipeline(device.handle(), pipeline, nullptr); });
}

// ---- VKComputePipeline

VKComputePipeline::VKComputePipeline(VKDevice& device, const ComputePipelineDesc& desc)
    : ComputePipelineObject(device, desc), vkDevice_(device),
      shader_(static_cast<const VKShader&>(ComputePipelineObject::shader().object())) {
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = shader_.modules().front().second;
    info.stage.pName = "main";
    info.layout = shader_.layout();
    check(vkCreateComputePipelines(device.handle(), device.pipelineCache(), 1, &info, nullptr, &pipeline_),
          "vkCreateComputePipelines");
    device.name(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), name());
}

void VKComputePipeline::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater(
        [&device, pipeline = pipeline_] { vkDestroyPipeline(device.handle(), pipeline, nullptr); });
}

// ---- VKTimer

VKTimer::VKTimer(VKDevice& device, const std::string& name)
    : GpuTimerObject(device, name), vkDevice_(device) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2;
    check(vkCreateQueryPool(device.handle(), &info, nullptr, &pool_), "vkCreateQueryPool");
    vkResetQueryPool(device.handle(), pool_, 0, 2);
}

void VKTimer::releaseApiObject() noexcept {
    VKDevice& device = vkDevice_;
    vkDevice_.destroyLater([&device, pool = pool_] { vkDestroyQueryPool(device.handle(), pool, nullptr); });
}

void VKTimer::begin(VkCommandBuffer commands) {
    vkResetQueryPool(vkDevice_.handle(), pool_, 0, 2);
    vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, 0);
    begun_ = true;
    ended_ = false;
}

void VKTimer::end(VkCommandBuffer commands) {
    if (!begun_) fail(ErrorCode::InvalidUsage, "endTimer on timer '" + name() + "' that was not begun");
    vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_, 1);
    ended_ = true;
}

double VKTimer::elapsedMilliseconds() const {
    if (!ended_) fail(ErrorCode::InvalidUsage, "timer '" + name() + "' has not measured anything yet");
    uint64_t values[2] = {};
    VkResult result = vkGetQueryPoolResults(vkDevice_.handle(), pool_, 0, 2, sizeof values, values,
                                            sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (result == VK_NOT_READY) {
        vkDevice_.waitIdle();
        result = vkGetQueryPoolResults(vkDevice_.handle(), pool_, 0, 2, sizeof values, values,
                                       sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    }
    if (result == VK_NOT_READY)
        fail(ErrorCode::InvalidUsage,
             "timer '" + name() + "': the command list that measured it was not submitted");
    check(result, "vkGetQueryPoolResults");
    return values[1] >= values[0] ? double(values[1] - values[0]) * vkDevice_.timestampPeriod() * 1e-6 : 0.0;
}

} // namespace facet::vk
