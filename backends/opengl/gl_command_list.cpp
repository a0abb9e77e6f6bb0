#include "gl_command_list.hpp"

#include "facet/error.hpp"
#include "gl_device.hpp"
#include "gl_formats.hpp"
#include "gl_objects.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace facet::gl {
namespace {

const GLBuffer& glBuffer(const detail::BufferObject& b) {
    return static_cast<const GLBuffer&>(b);
}
const GLTexture& glTexture(const detail::TextureObject& t) {
    return static_cast<const GLTexture&>(t);
}

// What must be made visible after incoherent (storage) writes, for the accesses that follow.
GLbitfield memoryBarrierBits(detail::Accesses access) {
    using detail::Accesses;
    GLbitfield bits = 0;
    if (any(access, Accesses::IndirectRead)) bits |= GL_COMMAND_BARRIER_BIT;
    if (any(access, Accesses::IndexRead)) bits |= GL_ELEMENT_ARRAY_BARRIER_BIT;
    if (any(access, Accesses::VertexRead)) bits |= GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT;
    if (any(access, Accesses::UniformRead)) bits |= GL_UNIFORM_BARRIER_BIT;
    if (any(access, Accesses::SampledRead)) bits |= GL_TEXTURE_FETCH_BARRIER_BIT;
    if (any(access, Accesses::StorageRead | Accesses::StorageWrite))
        bits |= GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                GL_ATOMIC_COUNTER_BARRIER_BIT;
    if (any(access, Accesses::TransferRead | Accesses::TransferWrite))
        bits |= GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT;
    if (any(access, Accesses::AttachmentRead | Accesses::AttachmentWrite)) bits |= GL_FRAMEBUFFER_BARRIER_BIT;
    return bits;
}

constexpr detail::Stages kShaderStages =
    detail::Stages::VertexShader | detail::Stages::FragmentShader | detail::Stages::ComputeShader;

} // namespace

GLCommandList::GLCommandList(GLDevice& device, const std::string& name)
    : CommandListObject(device, name), device_(device) {}

void GLCommandList::releaseApiObject() noexcept {
    device_.leaveRenderPass(*this);
}

void GLCommandList::reset() {
    device_.leaveRenderPass(*this);
    pipeline_ = nullptr;
    computePipeline_ = nullptr;
    wroteStorage_ = false;
    vertexBuffers_ = {};
    uniformBuffers_ = {};
    storageBuffers_ = {};
    textures_ = {};
    storageImages_ = {};
    indexBuffer_ = {};
    vertexBuffersDirty_ = 0;
    indexBufferDirty_ = resourcesDirty_ = pushDirty_ = false;
}

void GLCommandList::beginRenderPass(const RenderPassDesc& pass) {
    device_.enterRenderPass(*this);
    try {
        openRenderPass(pass);
    } catch (...) {
        device_.leaveRenderPass(*this);
        throw;
    }
}

void GLCommandList::openRenderPass(const RenderPassDesc& pass) {
    FramebufferKey key;
    for (size_t i = 0; i < pass.colors.size(); ++i) {
        const ColorAttachment& c = pass.colors[i];
        key.attachments[i] = {glTexture(c.texture->object()).handle(), c.mip, c.layer};
    }
    GLenum depthPoint = GL_DEPTH_ATTACHMENT;
    if (pass.depth.texture) {
        key.attachments[kMaxColorAttachments] = {glTexture(pass.depth.texture->object()).handle(),
                                                 pass.depth.mip, pass.depth.layer};
        if (formatInfo(pass.depth.texture->format()).hasStencil) depthPoint = GL_DEPTH_STENCIL_ATTACHMENT;
    }
    framebuffer_ = device_.framebuffer(key, static_cast<GLsizei>(pass.colors.size()), depthPoint);
    stencilReference_ = 0;

    const Texture& first = pass.colors.empty() ? *pass.depth.texture : *pass.colors[0].texture;
    const uint32_t mip = pass.colors.empty() ? pass.depth.mip : pass.colors[0].mip;
    width_ = first.width(mip);
    height_ = first.height(mip);

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    // Clears obey the write masks and the scissor: open them up first. The next pipeline bind resets them.
    glScissor(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_));
    glViewport(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_));
    glDepthRangef(0.0f, 1.0f);
    discardCount_ = 0;
    resolveCount_ = 0;
    for (size_t i = 0; i < pass.colors.size(); ++i) {
        const ColorAttachment& c = pass.colors[i];
        const auto index = static_cast<GLint>(i);
        glColorMaski(static_cast<GLuint>(i), GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        if (c.load == LoadOp::Clear && formatInfo(c.texture->format()).isInteger) {
            // Whole numbers in [0, 2^24]: CommandList::beginRenderPass checked them.
            const std::array<GLuint, 4> integers = detail::integerClear(c.clearColor, c.texture->format());
            glClearNamedFramebufferuiv(framebuffer_, GL_COLOR, index, integers.data());
        } else if (c.load == LoadOp::Clear) {
            glClearNamedFramebufferfv(framebuffer_, GL_COLOR, index, c.clearColor.data());
        }
        if (c.load == LoadOp::DontCare) {
            const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
            glInvalidateNamedFramebufferData(framebuffer_, 1, &attachment);
        }
        if (c.store == StoreOp::DontCare)
            discards_[static_cast<size_t>(discardCount_++)] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
        if (c.resolveTarget) {
            FramebufferKey source, target;
            source.attachments[0] = key.attachments[i];
            target.attachments[0] = {glTexture(c.resolveTarget->object()).handle(), 0, 0};
            resolves_[resolveCount_++] = {device_.framebuffer(source, 1, GL_DEPTH_ATTACHMENT),
                                          device_.framebuffer(target, 1, GL_DEPTH_ATTACHMENT)};
        }
    }
    if (pass.depth.texture) {
        const bool stencil = depthPoint == GL_DEPTH_STENCIL_ATTACHMENT;
        glDepthMask(GL_TRUE);
        if (pass.depth.load == LoadOp::Clear) {
            if (stencil) {
                glStencilMask(0xff);
                glClearNamedFramebufferfi(framebuffer_, GL_DEPTH_STENCIL, 0, pass.depth.clearDepth,
                                          pass.depth.clearStencil);
            } else {
                glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &pass.depth.clearDepth);
            }
        }
        if (pass.depth.store == StoreOp::DontCare && !pass.depth.readOnly)
            discards_[static_cast<size_t>(discardCount_++)] = depthPoint;
    }
    pipeline_ = nullptr;
}

void GLCommandList::endRenderPass() {
    glDisable(GL_SCISSOR_TEST);
    for (uint32_t i = 0; i < resolveCount_; ++i)
        glBlitNamedFramebuffer(resolves_[i].source, resolves_[i].target, 0, 0, static_cast<GLint>(width_),
                               static_cast<GLint>(height_), 0, 0, static_cast<GLint>(width_),
                               static_cast<GLint>(height_), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glEnable(GL_SCISSOR_TEST);
    if (discardCount_) glInvalidateNamedFramebufferData(framebuffer_, discardCount_, discards_.data());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    framebuffer_ = 0;
    device_.leaveRenderPass(*this);
}

void GLCommandList::setViewport(const Viewport& v) {
    // With the upper-left clip origin, GL's window y counts from row 0, the top: no flip needed.
    glViewportIndexedf(0, v.x, v.y, v.width, v.height);
    glDepthRangef(v.minDepth, v.maxDepth);
}

void GLCommandList::setStencilReference(uint32_t reference) {
    stencilReference_ = reference;
    if (pipeline_) pipeline_->applyStencilReference(reference);
}

void GLCommandList::clearTexture(detail::TextureObject& texture, const std::array<float, 4>& value,
                                 uint32_t mip, uint32_t layer) {
    const GLTexture& t = glTexture(texture);
    const TextureDesc& d = texture.desc();
    const auto w = static_cast<GLsizei>(mipExtent(d.width, mip)),
               h = static_cast<GLsizei>(mipExtent(d.height, mip));
    // A 3D level is cleared whole, as Vulkan clears it.
    const bool volume = d.type == TextureType::Texture3D;
    const auto z = static_cast<GLint>(volume ? 0 : layer);
    const auto slices = static_cast<GLsizei>(volume ? mipExtent(d.depth, mip) : 1);
    auto clear = [&](GLenum format, GLenum type, const void* data) {
        glClearTexSubImage(t.handle(), static_cast<GLint>(mip), 0, 0, z, w, h, slices, format, type, data);
    };
    const FormatInfo& info = formatInfo(d.format);
    if (d.format == Format::D24_UNORM_S8_UINT) {
        struct {
            float depth;
            uint32_t stencil;
        } const depthStencil{value[0], uint32_t(value[1]) & 0xff};
        clear(GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, &depthStencil);
    } else if (info.isDepth) {
        clear(GL_DEPTH_COMPONENT, GL_FLOAT, value.data());
    } else if (info.isInteger) {
        const std::array<GLuint, 4> integers = detail::integerClear(value, d.format);
        clear(glFormat(d.format).format, GL_UNSIGNED_INT, integers.data());
    } else {
        // Texel data is stored as given: encode linear values for sRGB formats, as Vulkan's clear does.
        std::array<float, 4> texel = value;
        if (info.isSrgb)
            for (size_t c = 0; c < 3; ++c)
                texel[c] = texel[c] <= 0.0031308f ? texel[c] * 12.92f
                                                  : 1.055f * std::pow(texel[c], 1.0f / 2.4f) - 0.055f;
        clear(GL_RGBA, GL_FLOAT, texel.data());
    }
}

void GLCommandList::setScissor(const Rect& s) {
    glScissor(s.x, s.y, static_cast<GLsizei>(s.width), static_cast<GLsizei>(s.height));
}

void GLCommandList::bindPipeline(const detail::PipelineObject& pipeline) {
    const auto& p = static_cast<const GLPipeline&>(pipeline);
    if (&p == pipeline_) return;
    pipeline_ = &p;
    device_.bindings().program(p.glShader().program());
    p.applyState(stencilReference_);
    ++issued.pipelines;
    vertexBuffersDirty_ = ~0u;
    indexBufferDirty_ = true;
    resourcesDirty_ = true;
    pushDirty_ = true;
}

void GLCommandList::bindVertexBuffer(uint32_t slot, const detail::BufferObject& buffer, uint64_t offset) {
    vertexBuffers_[slot] = {glBuffer(buffer).handle(), static_cast<GLintptr>(offset), 0};
    vertexBuffersDirty_ |= 1u << slot;
}

void GLCommandList::bindIndexBuffer(const detail::BufferObject& buffer, IndexType type, uint64_t offset) {
    indexBuffer_ = {glBuffer(buffer).handle(), static_cast<GLintptr>(offset), 0};
    indexType_ = type == IndexType::UInt16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
    indexBufferDirty_ = true;
}

void GLCommandList::bindUniformBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                      uint64_t offset, uint64_t size) {
    uniformBuffers_[set][binding] = {glBuffer(buffer).handle(), static_cast<GLintptr>(offset),
                                     static_cast<GLsizeiptr>(size)};
    resourcesDirty_ = true;
}

void GLCommandList::bindStorageBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                      uint64_t offset, uint64_t size) {
    storageBuffers_[set][binding] = {glBuffer(buffer).handle(), static_cast<GLintptr>(offset),
                                     static_cast<GLsizeiptr>(size)};
    resourcesDirty_ = true;
}

void GLCommandList::bindTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                                const detail::SamplerObject& sampler) {
    textures_[set][binding] = {glTexture(texture).handle(), static_cast<const GLSampler&>(sampler).handle()};
    resourcesDirty_ = true;
}

void GLCommandList::bindStorageTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                                       uint32_t mip) {
    storageImages_[set][binding] = {glTexture(texture).handle(), static_cast<GLint>(mip)};
    resourcesDirty_ = true;
}

void GLCommandList::bindComputePipeline(const detail::ComputePipelineObject& pipeline) {
    computePipeline_ = &static_cast<const GLComputePipeline&>(pipeline);
}

void GLCommandList::pushConstants(const void* data, uint32_t size, uint32_t offset) {
    std::memcpy(pushData_.data() + offset, data, size);
    pushDirty_ = true;
}

void GLCommandList::flushBindings(uint32_t firstInstance) {
    const GraphicsPipelineDesc& d = pipeline_->desc();
    const GLuint vao = pipeline_->vertexArray();
    GLBindingCache& cache = device_.bindings();
    GLPipeline::VertexArrayState& vaoState = pipeline_->vertexArrayState();
    if (vaoState.deletions != cache.deletions()) vaoState = {.deletions = cache.deletions()};
    for (uint32_t slots = vertexBuffersDirty_ & pipeline_->requiredVertexSlots(); slots; slots &= slots - 1) {
        const auto slot = static_cast<uint32_t>(std::countr_zero(slots));
        const BoundBuffer& b = vertexBuffers_[slot];
        if (vaoState.buffers[slot] == std::make_pair(b.buffer, b.offset)) continue;
        vaoState.buffers[slot] = {b.buffer, b.offset};
        glVertexArrayVertexBuffer(vao, slot, b.buffer, b.offset,
                                  static_cast<GLsizei>(d.vertexLayout.buffers[slot].stride));
        ++issued.vertexBuffers;
    }
    vertexBuffersDirty_ = 0;
    if (indexBufferDirty_ && indexBuffer_.buffer && vaoState.elements != indexBuffer_.buffer) {
        glVertexArrayElementBuffer(vao, indexBuffer_.buffer);
        vaoState.elements = indexBuffer_.buffer;
        ++issued.indexBuffers;
    }
    indexBufferDirty_ = false;

    const ShaderReflection& reflection = pipeline_->reflection();
    if (resourcesDirty_) {
        flushResources(reflection);
        resourcesDirty_ = false;
    }
    if (pushDirty_ && reflection.pushConstants) {
        pushConstantsTo(pipeline_->glShader(), reflection);
        pushDirty_ = false;
    }
    pipeline_->glShader().setBaseInstance(static_cast<GLint>(firstInstance));
    wroteStorage_ = wroteStorage_ || pipeline_->bindings().writesStorage();
}

void GLCommandList::pushConstantsTo(const GLShader& shader, const ShaderReflection& reflection) {
    if (shader.pushesUniforms())
        shader.setPushConstants(pushData_.data());
    else
        device_.bindPushConstants(reflection.pushConstants->glBinding, pushData_.data(),
                                  reflection.pushConstants->size);
}

void GLCommandList::flushResources(const ShaderReflection& reflection) {
    GLBindingCache& cache = device_.bindings();
    for (const UniformBlock& block : reflection.uniformBlocks) {
        const BoundBuffer& b = uniformBuffers_[block.set][block.binding];
        if (!cache.uniformBuffer(block.glBinding, b.buffer, b.offset, b.size)) continue;
        glBindBufferRange(GL_UNIFORM_BUFFER, block.glBinding, b.buffer, b.offset, b.size);
        ++issued.uniformBuffers;
    }
    for (const StorageBlock& block : reflection.storageBlocks) {
        const BoundBuffer& b = storageBuffers_[block.set][block.binding];
        if (!cache.storageBuffer(block.glBinding, b.buffer, b.offset, b.size)) continue;
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, block.glBinding, b.buffer, b.offset, b.size);
        ++issued.storageBuffers;
    }
    for (const SampledImage& image : reflection.sampledImages) {
        const BoundTexture& t = textures_[image.set][image.binding];
        const bool texture = cache.texture(image.glBinding, t.texture);
        const bool sampler = cache.sampler(image.glBinding, t.sampler);
        if (texture) glBindTextureUnit(image.glBinding, t.texture);
        if (sampler) glBindSampler(image.glBinding, t.sampler);
        if (texture || sampler) ++issued.textures;
    }
    for (const StorageImage& image : reflection.storageImages) {
        const BoundImage& t = storageImages_[image.set][image.binding];
        if (!cache.image(image.glBinding, t.texture, t.mip)) continue;
        // Every layer of an array; the shader's qualifiers, not the unit, restrict the access.
        const GLboolean layered = image.dimension == ImageDimension::Texture2D ? GL_FALSE : GL_TRUE;
        glBindImageTexture(image.glBinding, t.texture, t.mip, layered, 0, GL_READ_WRITE,
                           glFormat(image.format).internalFormat);
        ++issued.storageTextures;
    }
}

void GLCommandList::flushCompute() {
    if (device_.bindings().program(computePipeline_->program())) {
        glUseProgram(computePipeline_->program());
        ++issued.pipelines;
    }
    flushResources(computePipeline_->reflection());
    if (computePipeline_->reflection().pushConstants)
        pushConstantsTo(computePipeline_->glShader(), computePipeline_->reflection());
    // The graphics program and its bindings are restored by the next draw.
    resourcesDirty_ = pushDirty_ = true;
    wroteStorage_ = wroteStorage_ || computePipeline_->bindings().writesStorage();
}

void GLCommandList::dispatch(uint32_t x, uint32_t y, uint32_t z) {
    flushCompute();
    glDispatchCompute(x, y, z);
}

void GLCommandList::dispatchIndirect(const detail::BufferObject& arguments, uint64_t offset) {
    flushCompute();
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, glBuffer(arguments).handle());
    glDispatchComputeIndirect(static_cast<GLintptr>(offset));
}

void GLCommandList::drawIndirect(const detail::IndirectDraw& d) {
    if (pipeline_->glShader().baseInstanceLocation() >= 0)
        fail(ErrorCode::Unsupported,
             "pipeline '" + pipeline_->name() +
                 "' reads gl_InstanceIndex, which indirect draws on this OpenGL driver "
                 "cannot offset (it lacks GL_ARB_shader_draw_parameters)");
    flushBindings(0);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, glBuffer(*d.arguments).handle());
    const auto* offset = reinterpret_cast<const void*>(static_cast<uintptr_t>(d.offset));
    const auto count = static_cast<GLsizei>(d.drawCount), stride = static_cast<GLsizei>(d.stride);
    if (d.count) {
        glBindBuffer(GL_PARAMETER_BUFFER_ARB, glBuffer(*d.count).handle());
        const auto countOffset = static_cast<GLintptr>(d.countOffset);
        if (d.indexed)
            glMultiDrawElementsIndirectCountARB(pipeline_->topology(), indexType_, offset, countOffset, count,
                                                stride);
        else
            glMultiDrawArraysIndirectCountARB(pipeline_->topology(), offset, countOffset, count, stride);
    } else if (d.indexed) {
        glMultiDrawElementsIndirect(pipeline_->topology(), indexType_, offset, count, stride);
    } else {
        glMultiDrawArraysIndirect(pipeline_->topology(), offset, count, stride);
    }
}

void GLCommandList::barrier(const detail::Barrier& b) {
    // OpenGL orders everything but shader storage and image writes by itself; reads that such writes must
    // wait for get a barrier too, as nothing else orders them.
    const bool incoherentWrite = any(b.srcAccess, detail::Accesses::StorageWrite);
    const bool shaderReads = b.srcAccess == detail::Accesses::None && any(b.srcStages, kShaderStages);
    if (!incoherentWrite && !shaderReads) return;
    const GLbitfield bits = memoryBarrierBits(b.dstAccess);
    if (bits) glMemoryBarrier(bits);
}

void GLCommandList::fillBuffer(detail::BufferObject& buffer, uint64_t offset, uint64_t size, uint32_t value) {
    glClearNamedBufferSubData(glBuffer(buffer).handle(), GL_R32UI, static_cast<GLintptr>(offset),
                              static_cast<GLsizeiptr>(size), GL_RED_INTEGER, GL_UNSIGNED_INT, &value);
}

void GLCommandList::pushDebugGroup(const std::string& label) {
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(label.size()), label.c_str());
}
void GLCommandList::popDebugGroup() {
    glPopDebugGroup();
}
void GLCommandList::insertDebugLabel(const std::string& label) {
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 0, GL_DEBUG_SEVERITY_NOTIFICATION,
                         static_cast<GLsizei>(label.size()), label.c_str());
}

void GLCommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                         uint32_t firstInstance) {
    flushBindings(firstInstance);
    glDrawArraysInstancedBaseInstance(pipeline_->topology(), static_cast<GLint>(firstVertex),
                                      static_cast<GLsizei>(vertexCount), static_cast<GLsizei>(instanceCount),
                                      firstInstance);
}

void GLCommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                int32_t vertexOffset, uint32_t firstInstance) {
    flushBindings(firstInstance);
    const uintptr_t indexSize = indexType_ == GL_UNSIGNED_SHORT ? 2 : 4;
    const auto* start =
        reinterpret_cast<const void*>(static_cast<uintptr_t>(indexBuffer_.offset) + firstIndex * indexSize);
    glDrawElementsInstancedBaseVertexBaseInstance(pipeline_->topology(), static_cast<GLsizei>(indexCount),
                                                  indexType_, start, static_cast<GLsizei>(instanceCount),
                                                  vertexOffset, firstInstance);
}

void GLCommandList::copyBuffer(const detail::BufferObject& src, uint64_t srcOffset, detail::BufferObject& dst,
                               uint64_t dstOffset, uint64_t size) {
    glCopyNamedBufferSubData(glBuffer(src).handle(), glBuffer(dst).handle(), static_cast<GLintptr>(srcOffset),
                             static_cast<GLintptr>(dstOffset), static_cast<GLsizeiptr>(size));
}

void GLCommandList::copyBufferToTexture(const detail::BufferObject& src, uint64_t srcOffset,
                                        detail::TextureObject& dst, uint32_t mip, uint32_t layer) {
    const GLTexture& t = glTexture(dst);
    const GLFormat& f = glFormat(dst.desc().format);
    const auto w = static_cast<GLsizei>(mipExtent(dst.desc().width, mip));
    const auto h = static_cast<GLsizei>(mipExtent(dst.desc().height, mip));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, glBuffer(src).handle());
    const auto* offset = reinterpret_cast<const void*>(static_cast<uintptr_t>(srcOffset));
    if (t.layered())
        glTextureSubImage3D(t.handle(), static_cast<GLint>(mip), 0, 0, static_cast<GLint>(layer), w, h, 1,
                            f.format, f.type, offset);
    else
        glTextureSubImage2D(t.handle(), static_cast<GLint>(mip), 0, 0, w, h, f.format, f.type, offset);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

void GLCommandList::copyTextureToBuffer(const detail::TextureObject& src, uint32_t mip, uint32_t layer,
                                        detail::BufferObject& dst, uint64_t dstOffset) {
    const GLFormat& f = glFormat(src.desc().format);
    const uint32_t w = mipExtent(src.desc().width, mip), h = mipExtent(src.desc().height, mip);
    const auto bytes = static_cast<GLsizei>(uint64_t(w) * h * formatInfo(src.desc().format).bytesPerTexel);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, glBuffer(dst).handle());
    glGetTextureSubImage(glTexture(src).handle(), static_cast<GLint>(mip), 0, 0, static_cast<GLint>(layer),
                         static_cast<GLsizei>(w), static_cast<GLsizei>(h), 1, f.format, f.type, bytes,
                         reinterpret_cast<void*>(static_cast<uintptr_t>(dstOffset)));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void GLCommandList::copyTexture(const detail::TextureObject& src, uint32_t srcMip, uint32_t srcLayer,
                                detail::TextureObject& dst, uint32_t dstMip, uint32_t dstLayer) {
    const GLTexture& s = glTexture(src);
    const GLTexture& d = glTexture(dst);
    glCopyImageSubData(s.handle(), s.target(), static_cast<GLint>(srcMip), 0, 0, static_cast<GLint>(srcLayer),
                       d.handle(), d.target(), static_cast<GLint>(dstMip), 0, 0, static_cast<GLint>(dstLayer),
                       static_cast<GLsizei>(mipExtent(src.desc().width, srcMip)),
                       static_cast<GLsizei>(mipExtent(src.desc().height, srcMip)), 1);
}

void GLCommandList::generateMips(detail::TextureObject& texture) {
    glGenerateTextureMipmap(glTexture(texture).handle());
}

void GLCommandList::beginTimer(detail::GpuTimerObject& timer) {
    static_cast<GLTimer&>(timer).begin();
}
void GLCommandList::endTimer(detail::GpuTimerObject& timer) {
    static_cast<GLTimer&>(timer).end();
}

} // namespace facet::gl
