// facet-bench's compute workloads written directly against Vulkan 1.3, with the barrier a careful renderer
// places by hand between a dispatch and the render pass that reads its output: the Vulkan baseline of the
// compute figures.
#include "compute_bench.hpp"
#include "raw_vulkan.hpp"

namespace facet::bench {

using namespace raw;

namespace {

VkPipeline computePipeline(RawVulkan& vk, const CompiledShader& shader, VkPipelineLayout layout) {
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = vk.createModule(shader.stages.at(0).spirv);
    info.stage.pName = "main";
    info.layout = layout;
    check(
        vkCreateComputePipelines(vk.device, VK_NULL_HANDLE, 1, &info, nullptr, &vk.pipelines.emplace_back()),
        "vkCreateComputePipelines");
    return vk.pipelines.back();
}

VkPipelineLayout pipelineLayout(RawVulkan& vk, const VkDescriptorSetLayout* set,
                                const VkPushConstantRange* push) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = set ? 1 : 0;
    info.pSetLayouts = set;
    info.pushConstantRangeCount = push ? 1 : 0;
    info.pPushConstantRanges = push;
    check(vkCreatePipelineLayout(vk.device, &info, nullptr, &vk.pipelineLayouts.emplace_back()),
          "vkCreatePipelineLayout");
    return vk.pipelineLayouts.back();
}

} // namespace

ComputeResult runComputeRawVulkan(const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                                  const std::vector<CompiledShader>& shaders) {
    RawVulkan vk;
    ComputeResult result;
    FrameClock clock(warmup, frames);
    if (w.kind == ComputeWorkload::Kind::Dispatch) {
        const VkPipeline pipeline = computePipeline(vk, shaders.at(0), pipelineLayout(vk, nullptr, nullptr));
        while (clock.nextFrame()) {
            vk.begin();
            vkCmdBindPipeline(vk.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            for (uint32_t i = 0; i < w.count; ++i) vkCmdDispatch(vk.cmd, 1, 1, 1);
            vk.submitAndWait();
        }
        result.times = clock.times();
        return result;
    }
    // The chain: one storage buffer (and descriptor set) per link, the cell number as a push constant.
    const ShaderReflection& r = shaders.at(0).reflection;
    const VkDescriptorSetLayoutBinding binding{r.storageBlocks.at(0).binding,
                                               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                                               VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dslci.bindingCount = 1;
    dslci.pBindings = &binding;
    check(vkCreateDescriptorSetLayout(vk.device, &dslci, nullptr, &vk.setLayouts.emplace_back()),
          "vkCreateDescriptorSetLayout");
    const VkDescriptorSetLayout setLayout = vk.setLayouts.back();
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, r.pushConstants->size};
    const VkPipelineLayout computeLayout = pipelineLayout(vk, &setLayout, &push);
    const VkPipeline write = computePipeline(vk, shaders[0], computeLayout);
    const VkPipeline draw = vk.createGraphicsPipeline({.shader = &shaders.at(1),
                                                       .layout = pipelineLayout(vk, nullptr, nullptr),
                                                       .stride = 8,
                                                       .attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}}});
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, w.count};
    VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpci.maxSets = w.count;
    dpci.poolSizeCount = 1;
    dpci.pPoolSizes = &poolSize;
    check(vkCreateDescriptorPool(vk.device, &dpci, nullptr, &vk.descriptorPools.emplace_back()),
          "vkCreateDescriptorPool");
    std::vector<VkBuffer> quads;
    std::vector<VkDescriptorSet> sets(w.count);
    const std::vector<VkDescriptorSetLayout> layouts(w.count, setLayout);
    VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsai.descriptorPool = vk.descriptorPools.back();
    dsai.descriptorSetCount = w.count;
    dsai.pSetLayouts = layouts.data();
    check(vkAllocateDescriptorSets(vk.device, &dsai, sets.data()), "vkAllocateDescriptorSets");
    for (uint32_t k = 0; k < w.count; ++k) {
        quads.push_back(
            vk.createBuffer(48, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                            nullptr)
                .first);
        const VkDescriptorBufferInfo info{quads[k], 0, 48};
        VkWriteDescriptorSet wds{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        wds.dstSet = sets[k];
        wds.dstBinding = binding.binding;
        wds.descriptorCount = 1;
        wds.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        wds.pBufferInfo = &info;
        vkUpdateDescriptorSets(vk.device, 1, &wds, 0, nullptr);
    }
    const uint32_t size = ComputeWorkload::kChainTarget;
    const auto [colour, colourView] = vk.createImage(
        VK_FORMAT_R8G8B8A8_UNORM, size, size,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    const auto [readback, readbackMapped] =
        vk.createBuffer(VkDeviceSize(size) * size * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr);
    const VkViewport viewport{0, float(size), float(size), -float(size), 0, 1}; // Facet's y-up convention
    const VkRect2D area{{0, 0}, {size, size}};
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = colourView;
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.clearValue.color = {{0, 0, 0, 1}};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = area;
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &attachment;
    while (clock.nextFrame()) {
        vk.begin();
        barrier(vk.cmd, colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        for (uint32_t k = 0; k < w.count; ++k) {
            vkCmdBindPipeline(vk.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, write);
            vkCmdBindDescriptorSets(vk.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout, 0, 1, &sets[k], 0,
                                    nullptr);
            vkCmdPushConstants(vk.cmd, computeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &k);
            vkCmdDispatch(vk.cmd, 1, 1, 1);
            // The dispatch's quad to the vertex fetch, and the previous link's colour to this pass's load.
            memoryBarrier(vk.cmd,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
            attachment.loadOp = k == 0 ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
            vkCmdBeginRendering(vk.cmd, &rendering);
            vkCmdBindPipeline(vk.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw);
            vkCmdSetViewport(vk.cmd, 0, 1, &viewport);
            vkCmdSetScissor(vk.cmd, 0, 1, &area);
            const VkDeviceSize zero = 0;
            vkCmdBindVertexBuffers(vk.cmd, 0, 1, &quads[k], &zero);
            vkCmdDraw(vk.cmd, 6, 1, 0, 0);
            vkCmdEndRendering(vk.cmd);
        }
        vk.submitAndWait();
    }
    result.times = clock.times();
    vk.begin();
    barrier(vk.cmd, colour, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
            VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {size, size, 1};
    vkCmdCopyImageToBuffer(vk.cmd, colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    vk.submitAndWait();
    result.image.resize(size_t(size) * size * 4);
    std::memcpy(result.image.data(), readbackMapped, result.image.size());
    return result;
}

} // namespace facet::bench
