#include "vk_command_list.hpp"

#include "facet/error.hpp"
#include "vk_common.hpp"
#include "vk_device.hpp"
#include "vk_objects.hpp"
#include "vk_sync.hpp"

#include <bit>
#include <cstring>

namespace facet::vk {
namespace {

const VKBuffer& vkBuffer(const detail::BufferObject& b) {
    return static_cast<const VKBuffer&>(b);
}
const VKTexture& vkTexture(const detail::TextureObject& t) {
    return static_cast<const VKTexture&>(t);
}

VkAttachmentLoadOp loadOp(LoadOp op) {
    switch (op) {
    case LoadOp::Load:
        return VK_ATTACHMENT_LOAD_OP_LOAD;
    case LoadOp::Clear:
        return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case LoadOp::DontCare:
        return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    return VK_ATTACHMENT_LOAD_OP_LOAD;
}

VkAttachmentStoreOp storeOp(StoreOp op) {
    return op == StoreOp::Store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
}

VkPipelineStageFlags2 vkStages(detail::Stages stages) {
    using detail::Stages;
    VkPipelineStageFlags2 flags = 0;
    if (any(stages, Stages::DrawIndirect)) flags |= VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
    if (any(stages, Stages::VertexInput)) flags |= VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT;
    if (any(stages, Stages::VertexShader)) flags |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
    if (any(stages, Stages::FragmentShader)) flags |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    if (any(stages, Stages::ComputeShader)) flags |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    if (any(stages, Stages::Transfer)) flags |= VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    if (any(stages, Stages::Attachments))
        flags |= VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    return flags;
}

VkAccessFlags2 vkAccesses(detail::Accesses access) {
    using detail::Accesses;
    VkAccessFlags2 flags = 0;
    if (any(access, Accesses::IndirectRead)) flags |= VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
    if (any(access, Accesses::IndexRead)) flags |= VK_ACCESS_2_INDEX_READ_BIT;
    if (any(access, Accesses::VertexRead)) flags |= VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
    if (any(access, Accesses::UniformRead)) flags |= VK_ACCESS_2_UNIFORM_READ_BIT;
    if (any(access, Accesses::SampledRead)) flags |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    if (any(access, Accesses::StorageRead)) flags |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    if (any(access, Accesses::StorageWrite)) flags |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    if (any(access, Accesses::TransferRead)) flags |= VK_ACCESS_2_TRANSFER_READ_BIT;
    if (any(access, Accesses::TransferWrite)) flags |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
    if (any(access, Accesses::AttachmentRead))
        flags |= VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    if (any(access, Accesses::AttachmentWrite))
        flags |= VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    return flags;
}

// Facet's viewport has its origin at the top-left and NDC +y up: a negative height flips Vulkan's y.
VkViewport flipped(float x, float y, float width, float height, float minDepth, float maxDepth) {
    return VkViewport{x, y + height, width, -height, minDepth, maxDepth};
}

} // namespace

VKCommandList::VKCommandList(VKDevice& device, const std::string& name)
    : CommandListObject(device, name), device_(device) {
    commands_ = device.allocateCommandBuffer();
    device.name(VK_OBJECT_TYPE_COMMAND_BUFFER, reinterpret_cast<uint64_t>(commands_), this->name());
    begin();
}

void VKCommandList::releaseApiObject() noexcept {
    // A recording command buffer is freed or reset as it is: ending it could be invalid, as inside a render
    // pass that an error left open (VUID-vkEndCommandBuffer-commandBuffer-00060).
    if (recording_) device_.commandListClosed();
    VKDevice& device = device_;
    device_.destroyLater([&device, commands = commands_, pools = pools_] {
        device.freeCommandBuffer(commands);
        for (VkDescriptorPool p : pools) vkDestroyDescriptorPool(device.handle(), p, nullptr);
    });
}

void VKCommandList::begin() {
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(commands_, &info), "vkBeginCommandBuffer");
    // Orders this list after everything submitted before it. Within the list, transfers and render passes
    // move the images they touch out of their resting layouts and back (vk_sync.hpp), and the hazards of
    // dispatches and storage writes get the barriers Facet's tracking places.
    fullBarrier(commands_);
    recording_ = true;
    device_.commandListOpened();
    pipeline_ = nullptr;
    computePipeline_ = nullptr;
    setsShader_ = {};
    vertexBuffersDirty_ = 0;
    boundVertexBuffers_ = {};
    indexBuffer_ = boundIndexBuffer_ = VK_NULL_HANDLE;
    indexDirty_ = false;
    pushDirty_ = {};
    setDirty_ = {};
    offsetsDirty_ = {};
    boundSets_ = {};
    uniformBuffers_ = {};
    storageBuffers_ = {};
    textures_ = {};
    storageImages_ = {};
}

void VKCommandList::submit() {
    check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer");
    recording_ = false;
    device_.commandListClosed();
    lastSerial_ = device_.submitCommands(commands_);
}

void VKCommandList::reset() {
    if (recording_) {
        recording_ = false;
        device_.commandListClosed();
    }
    device_.waitForSerial(lastSerial_);
    check(vkResetCommandBuffer(commands_, 0), "vkResetCommandBuffer");
    for (VkDescriptorPool p : pools_) vkResetDescriptorPool(device_.handle(), p, 0);
    currentPool_ = 0;
    begin();
}

VkDescriptorSet VKCommandList::allocateSet(VkDescriptorSetLayout layout) {
    while (true) {
        if (currentPool_ == pools_.size()) {
            const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1024},
                                                  {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1024},
                                                  {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1024},
                                                  {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 256},
                                                  {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 256}};
            VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
            info.maxSets = 512;
            info.poolSizeCount = static_cast<uint32_t>(std::size(sizes));
            info.pPoolSizes = sizes;
            VkDescriptorPool pool = VK_NULL_HANDLE;
            check(vkCreateDescriptorPool(device_.handle(), &info, nullptr, &pool), "vkCreateDescriptorPool");
            pools_.push_back(pool);
        }
        VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        info.descriptorPool = pools_[currentPool_];
        info.descriptorSetCount = 1;
        info.pSetLayouts = &layout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        const VkResult result = vkAllocateDescriptorSets(device_.handle(), &info, &set);
        if (result == VK_SUCCESS) return set;
        if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)
            vkFailure(result, "vkAllocateDescriptorSets");
        ++currentPool_; // this pool is full: grow into the next
    }
}

VkImageLayout VKCommandList::attach(const Texture& texture, uint32_t mip, uint32_t layer, ImageUse use) {
    const TextureDesc& desc = texture.desc();
    const VkImage image = vkTexture(texture.object()).image();
    const VkImageSubresourceRange range = levelRange(desc, mip, layer);
    passBarriers_.toUse(image, desc, use, range);
    // The states, not the texture: it may be destroyed before the pass ends (its image lives on until then).
    passAttachments_[passAttachmentCount_++] = {image, imageState(desc, use),
                                                imageState(desc, ImageUse::Resting), range};
    return imageState(desc, use).layout;
}

void VKCommandList::beginRenderPass(const RenderPassDesc& pass) {
    std::array<VkRenderingAttachmentInfo, kMaxColorAttachments> colors{};
    uint32_t colorCount = 0;
    passAttachmentCount_ = 0;
    for (const ColorAttachment& c : pass.colors) {
        VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        a.imageView = vkTexture(c.texture->object()).attachmentView(c.mip, c.layer);
        a.imageLayout = attach(*c.texture, c.mip, c.layer, ImageUse::ColorAttachment);
        a.loadOp = loadOp(c.load);
        a.storeOp = storeOp(c.store);
        if (formatInfo(c.texture->format()).isInteger)
            std::memcpy(a.clearValue.color.uint32,
                        detail::integerClear(c.clearColor, c.texture->format()).data(),
                        sizeof a.clearValue.color.uint32);
        else
            std::memcpy(a.clearValue.color.float32, c.clearColor.data(), sizeof(float) * 4);
        if (c.resolveTarget) {
            a.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
            a.resolveImageView = vkTexture(c.resolveTarget->object()).attachmentView(0, 0);
            a.resolveImageLayout = attach(*c.resolveTarget, 0, 0, ImageUse::ColorAttachment);
        }
        colors[colorCount++] = a;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    const bool hasDepth = pass.depth.texture != nullptr;
    const bool hasStencil = hasDepth && formatInfo(pass.depth.texture->format()).hasStencil;
    if (hasDepth) {
        depth.imageView =
            vkTexture(pass.depth.texture->object()).attachmentView(pass.depth.mip, pass.depth.layer);
        depth.imageLayout = attach(*pass.depth.texture, pass.depth.mip, pass.depth.layer,
                                   pass.depth.readOnly ? ImageUse::DepthReadOnly : ImageUse::DepthAttachment);
        depth.loadOp = loadOp(pass.depth.load);
        // A read-only attachment is not stored: STORE would count as a write, which nothing orders.
        depth.storeOp = pass.depth.readOnly ? VK_ATTACHMENT_STORE_OP_NONE : storeOp(pass.depth.store);
        depth.clearValue.depthStencil = {pass.depth.clearDepth, pass.depth.clearStencil};
    }
    const Texture& first = pass.colors.empty() ? *pass.depth.texture : *pass.colors[0].texture;
    const uint32_t mip = pass.colors.empty() ? pass.depth.mip : pass.colors[0].mip;
    passWidth_ = first.width(mip);
    passHeight_ = first.height(mip);
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {passWidth_, passHeight_}};
    info.layerCount = 1;
    info.colorAttachmentCount = colorCount;
    info.pColorAttachments = colors.data();
    info.pDepthAttachment = hasDepth ? &depth : nullptr;
    info.pStencilAttachment = hasStencil ? &depth : nullptr;
    passBarriers_.record(commands_);
    vkCmdBeginRendering(commands_, &info);
    const VkViewport viewport = flipped(0, 0, float(passWidth_), float(passHeight_), 0, 1);
    vkCmdSetViewport(commands_, 0, 1, &viewport);
    const VkRect2D scissor{{0, 0}, {passWidth_, passHeight_}};
    vkCmdSetScissor(commands_, 0, 1, &scissor);
    pipeline_ = nullptr;
    stencilReference_ = 0;
    stencilDirty_ = true;
}

void VKCommandList::endRenderPass() {
    vkCmdEndRendering(commands_);
    for (uint32_t i = 0; i < passAttachmentCount_; ++i) {
        const PassAttachment& a = passAttachments_[i];
        passBarriers_.between(a.image, a.range, a.used, a.resting);
    }
    passAttachmentCount_ = 0;
    // What the pass's shaders read (untracked: Facet tracks a resource from its first write) must be read
    // before later commands write it, and what they stored must be visible to what follows.
    passBarriers_.afterShaders();
    passBarriers_.record(commands_);
}

void VKCommandList::setViewport(const Viewport& v) {
    const VkViewport viewport = flipped(v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth);
    vkCmdSetViewport(commands_, 0, 1, &viewport);
}

void VKCommandList::setStencilReference(uint32_t reference) {
    stencilReference_ = reference;
    stencilDirty_ = true;
}

void VKCommandList::clearTexture(detail::TextureObject& texture, const std::array<float, 4>& value,
                                 uint32_t mip, uint32_t layer) {
    const TextureDesc& d = texture.desc();
    const VkImage image = vkTexture(texture).image();
    // A 3D image's level is cleared whole: its slices are not layers (CommandList::clearTexture says so).
    const VkImageSubresourceRange range = levelRange(d, mip, layer);
    const VkImageLayout layout = imageState(d, ImageUse::TransferDst).layout;
    Barriers barriers;
    barriers.toUse(image, d, ImageUse::TransferDst, range);
    barriers.record(commands_);
    if (isDepthFormat(d.format)) {
        const VkClearDepthStencilValue clear{value[0], uint32_t(value[1]) & 0xff};
        vkCmdClearDepthStencilImage(commands_, image, layout, &clear, 1, &range);
    } else {
        VkClearColorValue clear{};
        if (formatInfo(d.format).isInteger)
            std::memcpy(clear.uint32, detail::integerClear(value, d.format).data(), sizeof clear.uint32);
        else
            std::memcpy(clear.float32, value.data(), sizeof clear.float32);
        vkCmdClearColorImage(commands_, image, layout, &clear, 1, &range);
    }
    barriers.toRest(image, d, ImageUse::TransferDst, range);
    barriers.record(commands_);
}

void VKCommandList::setScissor(const Rect& s) {
    // Vulkan rejects negative offsets; clip the rectangle to the target instead.
    const int32_t x = std::max(s.x, 0), y = std::max(s.y, 0);
    const int64_t right = std::min<int64_t>(int64_t(s.x) + s.width, passWidth_);
    const int64_t bottom = std::min<int64_t>(int64_t(s.y) + s.height, passHeight_);
    const VkRect2D scissor{
        {x, y}, {uint32_t(std::max<int64_t>(right - x, 0)), uint32_t(std::max<int64_t>(bottom - y, 0))}};
    vkCmdSetScissor(commands_, 0, 1, &scissor);
}

void VKCommandList::bindPipeline(const detail::PipelineObject& pipeline) {
    const auto& p = static_cast<const VKPipeline&>(pipeline);
    if (&p == pipeline_) return;
    pipeline_ = &p;
    pipelineDirty_ = true;
}

void VKCommandList::bindVertexBuffer(uint32_t slot, const detail::BufferObject& buffer, uint64_t offset) {
    vertexBuffers_[slot] = {vkBuffer(buffer).handle(), offset};
    vertexBuffersDirty_ |= 1u << slot;
}

void VKCommandList::bindIndexBuffer(const detail::BufferObject& buffer, IndexType type, uint64_t offset) {
    indexBuffer_ = vkBuffer(buffer).handle();
    indexOffset_ = offset;
    indexType_ = type == IndexType::UInt16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32;
    indexDirty_ = true;
}

void VKCommandList::setsChanged(uint32_t set) {
    for (auto& dirty : setDirty_) dirty[set] = true;
}

void VKCommandList::bindUniformBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                      uint64_t offset, uint64_t size) {
    VkDescriptorBufferInfo& bound = uniformBuffers_[set][binding];
    const VkDescriptorBufferInfo next{vkBuffer(buffer).handle(), offset, size};
    if (bound.buffer != next.buffer || bound.range != next.range)
        setsChanged(set);
    else if (bound.offset != next.offset)
        for (auto& dirty : offsetsDirty_) dirty[set] = true;
    bound = next;
}

void VKCommandList::bindStorageBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                      uint64_t offset, uint64_t size) {
    VkDescriptorBufferInfo& bound = storageBuffers_[set][binding];
    const VkDescriptorBufferInfo next{vkBuffer(buffer).handle(), offset, size};
    if (bound.buffer == next.buffer && bound.offset == next.offset && bound.range == next.range) return;
    bound = next;
    setsChanged(set);
}

void VKCommandList::bindTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                                const detail::SamplerObject& sampler) {
    VkDescriptorImageInfo& bound = textures_[set][binding];
    const VkDescriptorImageInfo next{static_cast<const VKSampler&>(sampler).handle(),
                                     vkTexture(texture).sampledView(), vkTexture(texture).restingLayout()};
    if (bound.sampler == next.sampler && bound.imageView == next.imageView) return;
    bound = next;
    setsChanged(set);
}

void VKCommandList::bindStorageTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                                       uint32_t mip) {
    VkDescriptorImageInfo& bound = storageImages_[set][binding];
    const VkDescriptorImageInfo next{VK_NULL_HANDLE, vkTexture(texture).storageView(mip),
                                     VK_IMAGE_LAYOUT_GENERAL};
    if (bound.imageView == next.imageView) return;
    bound = next;
    setsChanged(set);
}

void VKCommandList::bindComputePipeline(const detail::ComputePipelineObject& pipeline) {
    const auto& p = static_cast<const VKComputePipeline&>(pipeline);
    if (&p == computePipeline_) return;
    computePipeline_ = &p;
    computePipelineDirty_ = true;
}

void VKCommandList::pushConstants(const void* data, uint32_t size, uint32_t offset) {
    // Values that did not change are not pushed again (a pipeline bind still pushes them once).
    if (std::memcmp(pushData_.data() + offset, data, size) == 0) return;
    std::memcpy(pushData_.data() + offset, data, size);
    pushDirty_ = {true, true};
}

void VKCommandList::flushSets(BindPoint point, const VKShader& shader, const ShaderReflection& reflection) {
    const VkPipelineBindPoint bindPoint =
        point == kGraphics ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE;
    auto& setDirty = setDirty_[point];
    auto& offsetsDirty = offsetsDirty_[point];
    auto& boundSets = boundSets_[point];
    const bool dynamic = shader.dynamicUniforms();
    for (uint32_t set = 0; set < shader.setCount(); ++set) {
        const bool newSet = setDirty[set] || (offsetsDirty[set] && !dynamic) || !boundSets[set];
        if (!newSet && !offsetsDirty[set]) continue;
        std::array<uint32_t, kMaxBindingsPerSet> offsets{};
        uint32_t offsetCount = 0;
        if (dynamic)
            for (const UniformBlock& b : reflection.uniformBlocks)
                if (b.set == set) offsets[offsetCount++] = uint32_t(uniformBuffers_[set][b.binding].offset);
        if (newSet) {
            boundSets[set] = allocateSet(shader.setLayout(set));
            std::array<VkDescriptorBufferInfo, kMaxBindingsPerSet> buffers{};
            std::array<VkWriteDescriptorSet, kMaxBindingsPerSet> writes{};
            uint32_t writeCount = 0;
            auto write = [&](uint32_t binding, VkDescriptorType type) -> VkWriteDescriptorSet& {
                VkWriteDescriptorSet& w = writes[writeCount++];
                w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                w.dstSet = boundSets[set];
                w.dstBinding = binding;
                w.descriptorCount = 1;
                w.descriptorType = type;
                return w;
            };
            for (const UniformBlock& b : reflection.uniformBlocks) {
                if (b.set != set) continue;
                VkDescriptorBufferInfo& info = buffers[writeCount];
                info = uniformBuffers_[set][b.binding];
                if (dynamic) info.offset = 0;
                write(b.binding,
                      dynamic ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
                    .pBufferInfo = &info;
                ++issued.uniformBuffers;
            }
            for (const StorageBlock& b : reflection.storageBlocks) {
                if (b.set != set) continue;
                VkDescriptorBufferInfo& info = buffers[writeCount];
                info = storageBuffers_[set][b.binding];
                write(b.binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER).pBufferInfo = &info;
                ++issued.storageBuffers;
            }
            for (const SampledImage& i : reflection.sampledImages) {
                if (i.set != set) continue;
                write(i.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER).pImageInfo =
                    &textures_[set][i.binding];
                ++issued.textures;
            }
            for (const StorageImage& i : reflection.storageImages) {
                if (i.set != set) continue;
                write(i.binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE).pImageInfo =
                    &storageImages_[set][i.binding];
                ++issued.storageTextures;
            }
            vkUpdateDescriptorSets(device_.handle(), writeCount, writes.data(), 0, nullptr);
        } else {
            issued.uniformBuffers += offsetCount; // the same set, new dynamic offsets
        }
        vkCmdBindDescriptorSets(commands_, bindPoint, shader.layout(), set, 1, &boundSets[set], offsetCount,
                                offsets.data());
        ++issued.descriptorSets;
        setDirty[set] = offsetsDirty[set] = false;
    }
    if (pushDirty_[point] && reflection.pushConstants) {
        vkCmdPushConstants(commands_, shader.layout(), shader.pushConstantStages(), 0,
                           reflection.pushConstants->size, pushData_.data());
        pushDirty_[point] = false;
    }
}

void VKCommandList::bindPipelineAt(BindPoint point, VkPipeline pipeline, const VKShader& shader) {
    vkCmdBindPipeline(commands_,
                      point == kGraphics ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE,
                      pipeline);
    ++issued.pipelines;
    // Sets bound under an incompatible layout are disturbed; those under a compatible one stay valid.
    for (uint32_t set = 0; set < VKShader::kMaxSets; ++set)
        if (!setsShader_[point] || setsShader_[point]->layoutPrefix(set) != shader.layoutPrefix(set))
            setDirty_[point][set] = true;
    setsShader_[point] = &shader;
    pushDirty_[point] = true;
}

void VKCommandList::flushBindings() {
    const VKShader& shader = pipeline_->vkShader();
    if (pipelineDirty_) {
        bindPipelineAt(kGraphics, pipeline_->handle(), shader);
        stencilDirty_ = true;
        pipelineDirty_ = false;
    }
    if (stencilDirty_ && pipeline_->desc().stencil.enable) {
        vkCmdSetStencilReference(commands_, VK_STENCIL_FACE_FRONT_AND_BACK, stencilReference_);
        stencilDirty_ = false;
    }
    flushSets(kGraphics, shader, pipeline_->reflection());
    for (uint32_t slots = vertexBuffersDirty_; slots; slots &= slots - 1) {
        const auto slot = static_cast<uint32_t>(std::countr_zero(slots));
        if (boundVertexBuffers_[slot] == vertexBuffers_[slot]) continue;
        boundVertexBuffers_[slot] = vertexBuffers_[slot];
        vkCmdBindVertexBuffers(commands_, slot, 1, &vertexBuffers_[slot].first, &vertexBuffers_[slot].second);
        ++issued.vertexBuffers;
    }
    vertexBuffersDirty_ = 0;
    if (indexDirty_ && indexBuffer_ &&
        (indexBuffer_ != boundIndexBuffer_ || indexOffset_ != boundIndexOffset_ ||
         indexType_ != boundIndexType_)) {
        vkCmdBindIndexBuffer(commands_, indexBuffer_, indexOffset_, indexType_);
        boundIndexBuffer_ = indexBuffer_, boundIndexOffset_ = indexOffset_, boundIndexType_ = indexType_;
        ++issued.indexBuffers;
    }
    indexDirty_ = false;
}

void VKCommandList::flushCompute() {
    const VKShader& shader = computePipeline_->vkShader();
    if (computePipelineDirty_) {
        bindPipelineAt(kCompute, computePipeline_->handle(), shader);
        computePipelineDirty_ = false;
    }
    flushSets(kCompute, shader, computePipeline_->reflection());
}

void VKCommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                         uint32_t firstInstance) {
    flushBindings();
    vkCmdDraw(commands_, vertexCount, instanceCount, firstVertex, firstInstance);
}

void VKCommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                int32_t vertexOffset, uint32_t firstInstance) {
    flushBindings();
    vkCmdDrawIndexed(commands_, indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void VKCommandList::drawIndirect(const detail::IndirectDraw& d) {
    flushBindings();
    const VkBuffer arguments = vkBuffer(*d.arguments).handle();
    if (d.count) {
        const VkBuffer count = vkBuffer(*d.count).handle();
        if (d.indexed)
            vkCmdDrawIndexedIndirectCount(commands_, arguments, d.offset, count, d.countOffset, d.drawCount,
                                          d.stride);
        else
            vkCmdDrawIndirectCount(commands_, arguments, d.offset, count, d.countOffset, d.drawCount,
                                   d.stride);
    } else if (d.indexed) {
        vkCmdDrawIndexedIndirect(commands_, arguments, d.offset, d.drawCount, d.stride);
    } else {
        vkCmdDrawIndirect(commands_, arguments, d.offset, d.drawCount, d.stride);
    }
}

void VKCommandList::dispatch(uint32_t x, uint32_t y, uint32_t z) {
    flushCompute();
    vkCmdDispatch(commands_, x, y, z);
}

void VKCommandList::dispatchIndirect(const detail::BufferObject& arguments, uint64_t offset) {
    flushCompute();
    vkCmdDispatchIndirect(commands_, vkBuffer(arguments).handle(), offset);
}

void VKCommandList::barrier(const detail::Barrier& b) {
    VkMemoryBarrier2 memory{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    memory.srcStageMask = vkStages(b.srcStages);
    memory.srcAccessMask = vkAccesses(b.srcAccess);
    memory.dstStageMask = vkStages(b.dstStages);
    memory.dstAccessMask = vkAccesses(b.dstAccess);
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &memory;
    vkCmdPipelineBarrier2(commands_, &dependency);
}

void VKCommandList::fillBuffer(detail::BufferObject& buffer, uint64_t offset, uint64_t size, uint32_t value) {
    Barriers barriers;
    barriers.beforeBufferTransfer();
    barriers.record(commands_);
    vkCmdFillBuffer(commands_, vkBuffer(buffer).handle(), offset, size, value);
    barriers.afterBufferTransfer();
    barriers.record(commands_);
}

void VKCommandList::pushDebugGroup(const std::string& label) {
    device_.beginLabel(commands_, label);
}
void VKCommandList::popDebugGroup() {
    device_.endLabel(commands_);
}
void VKCommandList::insertDebugLabel(const std::string& label) {
    device_.insertLabel(commands_, label);
}

void VKCommandList::copyBuffer(const detail::BufferObject& src, uint64_t srcOffset, detail::BufferObject& dst,
                               uint64_t dstOffset, uint64_t size) {
    Barriers barriers;
    barriers.beforeBufferTransfer();
    barriers.record(commands_);
    const VkBufferCopy region{srcOffset, dstOffset, size};
    vkCmdCopyBuffer(commands_, vkBuffer(src).handle(), vkBuffer(dst).handle(), 1, &region);
    barriers.afterBufferTransfer();
    barriers.record(commands_);
}

void VKCommandList::copyBufferToTexture(const detail::BufferObject& src, uint64_t srcOffset,
                                        detail::TextureObject& dst, uint32_t mip, uint32_t layer) {
    const VkImage image = vkTexture(dst).image();
    const VkImageSubresourceRange range = levelRange(dst.desc(), mip, layer);
    Barriers barriers;
    barriers.beforeBufferTransfer();
    barriers.toUse(image, dst.desc(), ImageUse::TransferDst, range);
    barriers.record(commands_);
    const VkBufferImageCopy region =
        bufferRegion(dst.desc(), mip, layer, VK_IMAGE_ASPECT_COLOR_BIT, srcOffset);
    vkCmdCopyBufferToImage(commands_, vkBuffer(src).handle(), image,
                           imageState(dst.desc(), ImageUse::TransferDst).layout, 1, &region);
    barriers.afterBufferTransfer();
    barriers.toRest(image, dst.desc(), ImageUse::TransferDst, range);
    barriers.record(commands_);
}

void VKCommandList::copyTextureToBuffer(const detail::TextureObject& src, uint32_t mip, uint32_t layer,
                                        detail::BufferObject& dst, uint64_t dstOffset) {
    const VkImage image = vkTexture(src).image();
    const VkImageSubresourceRange range = levelRange(src.desc(), mip, layer);
    Barriers barriers;
    barriers.beforeBufferTransfer();
    barriers.toUse(image, src.desc(), ImageUse::TransferSrc, range);
    barriers.record(commands_);
    const VkBufferImageCopy region =
        bufferRegion(src.desc(), mip, layer, VK_IMAGE_ASPECT_COLOR_BIT, dstOffset);
    vkCmdCopyImageToBuffer(commands_, image, imageState(src.desc(), ImageUse::TransferSrc).layout,
                           vkBuffer(dst).handle(), 1, &region);
    barriers.afterBufferTransfer();
    barriers.toRest(image, src.desc(), ImageUse::TransferSrc, range);
    barriers.record(commands_);
}

void VKCommandList::copyTexture(const detail::TextureObject& src, uint32_t srcMip, uint32_t srcLayer,
                                detail::TextureObject& dst, uint32_t dstMip, uint32_t dstLayer) {
    const VkImage sourceImage = vkTexture(src).image(), targetImage = vkTexture(dst).image();
    const VkImageSubresourceRange srcRange = levelRange(src.desc(), srcMip, srcLayer);
    const VkImageSubresourceRange dstRange = levelRange(dst.desc(), dstMip, dstLayer);
    Barriers barriers;
    barriers.toUse(sourceImage, src.desc(), ImageUse::TransferSrc, srcRange);
    barriers.toUse(targetImage, dst.desc(), ImageUse::TransferDst, dstRange);
    barriers.record(commands_);
    const LevelRegion from = levelRegion(src.desc(), srcMip, srcLayer, aspectsOf(src.desc().format));
    const LevelRegion to = levelRegion(dst.desc(), dstMip, dstLayer, aspectsOf(dst.desc().format));
    VkImageCopy region{};
    region.srcSubresource = from.subresource;
    region.srcOffset = from.offset;
    region.dstSubresource = to.subresource;
    region.dstOffset = to.offset;
    region.extent = from.extent;
    vkCmdCopyImage(commands_, sourceImage, imageState(src.desc(), ImageUse::TransferSrc).layout, targetImage,
                   imageState(dst.desc(), ImageUse::TransferDst).layout, 1, &region);
    barriers.toRest(sourceImage, src.desc(), ImageUse::TransferSrc, srcRange);
    barriers.toRest(targetImage, dst.desc(), ImageUse::TransferDst, dstRange);
    barriers.record(commands_);
}

void VKCommandList::generateMips(detail::TextureObject& texture) {
    const TextureDesc& d = texture.desc();
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(device_.physical(), vkFormat(d.format), &props);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if ((props.optimalTilingFeatures & needed) != needed)
        fail(ErrorCode::Unsupported, "generateMips on '" + texture.name() +
                                         "': the Vulkan device cannot filter " +
                                         std::string(toString(d.format)) + " images");
    const VkImage image = vkTexture(texture).image();
    auto corner = [&](uint32_t mip) {
        return VkOffset3D{int32_t(mipExtent(d.width, mip)), int32_t(mipExtent(d.height, mip)),
                          d.type == TextureType::Texture3D ? int32_t(mipExtent(d.depth, mip)) : 1};
    };
    auto levels = [](uint32_t first, uint32_t count) {
        return VkImageSubresourceRange{VK_IMAGE_ASPECT_COLOR_BIT, first, count, 0, VK_REMAINING_ARRAY_LAYERS};
    };
    const ImageState source = imageState(d, ImageUse::TransferSrc);
    const ImageState destination = imageState(d, ImageUse::TransferDst);
    const ImageState resting = imageState(d, ImageUse::Resting);
    // Every level starts as a destination; each becomes the source of the next once it is written.
    Barriers barriers;
    barriers.toUse(image, d, ImageUse::TransferDst, levels(0, d.mipLevels));
    barriers.record(commands_);
    for (uint32_t mip = 1; mip < d.mipLevels; ++mip) {
        barriers.between(image, levels(mip - 1, 1), destination, source);
        barriers.record(commands_);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip - 1, 0, d.layers};
        blit.srcOffsets[1] = corner(mip - 1);
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, d.layers};
        blit.dstOffsets[1] = corner(mip);
        vkCmdBlitImage(commands_, image, source.layout, image, destination.layout, 1, &blit,
                       VK_FILTER_LINEAR);
    }
    barriers.between(image, levels(0, d.mipLevels - 1), source, resting);
    barriers.between(image, levels(d.mipLevels - 1, 1), destination, resting);
    barriers.record(commands_);
}

void VKCommandList::beginTimer(detail::GpuTimerObject& timer) {
    static_cast<VKTimer&>(timer).begin(commands_);
}
void VKCommandList::endTimer(detail::GpuTimerObject& timer) {
    static_cast<VKTimer&>(timer).end(commands_);
}

} // namespace facet::vk
