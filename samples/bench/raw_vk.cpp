// The drawstress workload written directly against Vulkan 1.3 (dynamic rendering, synchronization2), as an
// application without Facet would: the Vulkan baseline of the RHI-overhead figures. Like raw_gl.cpp, this
// file talks to a graphics API on purpose.
#include "drawstress.hpp"
#include "raw_vulkan.hpp"

#include <cstring>
#include <string>
#include <vulkan/vulkan.h>

namespace facet::bench {

using namespace raw;

DrawstressResult runDrawstressRawVulkan(const DrawstressWorkload& w, uint32_t warmup, uint32_t frames,
                                        const CompiledShader& shader) {
    constexpr uint32_t width = DrawstressWorkload::kWidth, height = DrawstressWorkload::kHeight;
    RawVulkan vk;
    const UniformBlock& cameraBlock = shader.reflection.uniformBlocks.at(0);
    const SampledImage& imageBinding = shader.reflection.sampledImages.at(0);
    const PushConstantBlock& perDraw = shader.reflection.pushConstants.value();

    const VkBuffer vertices =
        vk.createBuffer(w.vertices.size() * 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, w.vertices.data()).first;
    const VkBuffer indices =
        vk.createBuffer(w.indices.size() * 2, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, w.indices.data()).first;
    const auto [camera, cameraMapped] = vk.createBuffer(64, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, nullptr);
    const auto [readback, readbackMapped] =
        vk.createBuffer(VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr);
    const auto [color, colorView] = vk.createImage(
        VK_FORMAT_R8G8B8A8_UNORM, width, height,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    const auto [depth, depthView] =
        vk.createImage(VK_FORMAT_D32_SFLOAT, width, height, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT);

    // The three textures, uploaded once through a staging buffer.
    std::vector<uint8_t> texels;
    for (const auto& t : w.textures) texels.insert(texels.end(), t.begin(), t.end());
    const VkBuffer staging =
        vk.createBuffer(texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, texels.data()).first;
    std::array<VkImageView, 3> textureViews{};
    vk.begin();
    for (size_t t = 0; t < 3; ++t) {
        const auto [image, view] = vk.createImage(
            VK_FORMAT_R8G8B8A8_UNORM, 8, 8, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
            VK_IMAGE_ASPECT_COLOR_BIT);
        textureViews[t] = view;
        barrier(vk.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.bufferOffset = t * 256;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {8, 8, 1};
        vkCmdCopyBufferToImage(vk.cmd, staging, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        barrier(vk.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    vk.submitAndWait();

    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.maxLod = 0.0f;
    check(vkCreateSampler(vk.device, &sci, nullptr, &vk.samplers.emplace_back()), "vkCreateSampler");

    // One descriptor set per texture, written once: the camera and one of the three textures.
    const VkDescriptorSetLayoutBinding bindings[2] = {{cameraBlock.binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                                       1, vulkanStages(cameraBlock.stages), nullptr},
                                                      {imageBinding.binding,
                                                       VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                       vulkanStages(imageBinding.stages), nullptr}};
    VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dslci.bindingCount = 2;
    dslci.pBindings = bindings;
    check(vkCreateDescriptorSetLayout(vk.device, &dslci, nullptr, &vk.setLayouts.emplace_back()),
          "vkCreateDescriptorSetLayout");
    const VkDescriptorPoolSize poolSizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 3},
                                               {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3}};
    VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpci.maxSets = 3;
    dpci.poolSizeCount = 2;
    dpci.pPoolSizes = poolSizes;
    check(vkCreateDescriptorPool(vk.device, &dpci, nullptr, &vk.descriptorPools.emplace_back()),
          "vkCreateDescriptorPool");
    const VkDescriptorSetLayout setLayout = vk.setLayouts.back();
    const VkDescriptorSetLayout layouts[3] = {setLayout, setLayout, setLayout};
    VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsai.descriptorPool = vk.descriptorPools.back();
    dsai.descriptorSetCount = 3;
    dsai.pSetLayouts = layouts;
    std::array<VkDescriptorSet, 3> sets{};
    check(vkAllocateDescriptorSets(vk.device, &dsai, sets.data()), "vkAllocateDescriptorSets");
    for (size_t t = 0; t < 3; ++t) {
        const VkDescriptorBufferInfo bufferInfo{camera, 0, 64};
        const VkDescriptorImageInfo imageInfo{vk.samplers.back(), textureViews[t],
                                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                          {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
        writes[0].dstSet = writes[1].dstSet = sets[t];
        writes[0].dstBinding = cameraBlock.binding;
        writes[0].descriptorCount = 1;
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &bufferInfo;
        writes[1].dstBinding = imageBinding.binding;
        writes[1].descriptorCount = 1;
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[1].pImageInfo = &imageInfo;
        vkUpdateDescriptorSets(vk.device, 2, writes, 0, nullptr);
    }

    const VkPushConstantRange pushRange{vulkanStages(perDraw.stages), 0, perDraw.size};
    VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    plci.setLayoutCount = 1;
    plci.pSetLayouts = &setLayout;
    plci.pushConstantRangeCount = 1;
    plci.pPushConstantRanges = &pushRange;
    check(vkCreatePipelineLayout(vk.device, &plci, nullptr, &vk.pipelineLayouts.emplace_back()),
          "vkCreatePipelineLayout");
    const VkPipelineLayout pipelineLayout = vk.pipelineLayouts.back();

    const VkPipeline pipeline =
        vk.createGraphicsPipeline({.shader = &shader,
                                   .layout = pipelineLayout,
                                   .stride = 24,
                                   .attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                  {1, 0, VK_FORMAT_R32G32_SFLOAT, 12},
                                                  {2, 0, VK_FORMAT_R32_SFLOAT, 20}},
                                   .cullMode = VK_CULL_MODE_BACK_BIT,
                                   .frontFace = VK_FRONT_FACE_CLOCKWISE,
                                   .depthFormat = VK_FORMAT_D32_SFLOAT});

    // Facet's conventions, so that both sides draw the same pixels: a y-flipped viewport, clockwise fronts.
    const VkViewport viewport{0, float(height), float(width), -float(height), 0, 1};
    const VkRect2D scissor{{0, 0}, {width, height}};
    VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colorAttachment.imageView = colorView;
    colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colorAttachment.clearValue.color = {{0.1f, 0.1f, 0.1f, 1.0f}};
    VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depthAttachment.imageView = depthView;
    depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depthAttachment.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo renderingInfo{VK_STRUCTURE_TYPE_RENDERING_INFO};
    renderingInfo.renderArea = scissor;
    renderingInfo.layerCount = 1;
    renderingInfo.colorAttachmentCount = 1;
    renderingInfo.pColorAttachments = &colorAttachment;
    renderingInfo.pDepthAttachment = &depthAttachment;

    FrameClock clock(warmup, frames);
    while (clock.nextFrame()) {
        const uint32_t frame = clock.frame();
        const glm::mat4 vp = drawstressCamera(frame);
        std::memcpy(cameraMapped, &vp, sizeof vp); // the previous frame has finished: its fence was waited on
        vk.begin();
        barrier(vk.cmd, color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        barrier(vk.cmd, depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
        vkCmdBeginRendering(vk.cmd, &renderingInfo);
        vkCmdBindPipeline(vk.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdSetViewport(vk.cmd, 0, 1, &viewport);
        vkCmdSetScissor(vk.cmd, 0, 1, &scissor);
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(vk.cmd, 0, 1, &vertices, &zero);
        vkCmdBindIndexBuffer(vk.cmd, indices, 0, VK_INDEX_TYPE_UINT16);
        for (uint32_t i = 0; i < w.draws; ++i) {
            if (i % 1000 == 0)
                vkCmdBindDescriptorSets(vk.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 0, 1,
                                        &sets[(i / 1000) % 3], 0, nullptr);
            vkCmdPushConstants(vk.cmd, pipelineLayout, pushRange.stageFlags, 0, 16, &w.perDraw[i]);
            vkCmdDrawIndexed(vk.cmd, 36, 1, 0, 0, 0);
        }
        vkCmdEndRendering(vk.cmd);
        vk.submitAndWait();
    }
    // The final image, read back after the timed frames, so that the caller can check both sides drew alike.
    vk.begin();
    barrier(vk.cmd, color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
            VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(vk.cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    vk.submitAndWait();
    DrawstressResult result{clock.times(), std::vector<uint8_t>(size_t(width) * height * 4)};
    std::memcpy(result.image.data(), readbackMapped, result.image.size());
    return result;
}

} // namespace facet::bench
