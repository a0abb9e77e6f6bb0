#include "facet/command_list.hpp"

#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"

#include <bit>
#include <string>

namespace facet {
namespace {

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

void checkAttachment(const Texture* texture, uint32_t mip, uint32_t layer, const char* role) {
    if (!texture || !texture->valid())
        fail(ErrorCode::InvalidUsage, std::string("render pass ") + role + " is an empty texture handle");
    const TextureDesc& d = texture->desc();
    if (!hasAny(d.usage, TextureUsage::RenderTarget))
        fail(ErrorCode::InvalidUsage, std::string("render pass ") + role + " texture " + quoted(d.name) +
                                          " was created without TextureUsage::RenderTarget");
    if (mip >= d.mipLevels || layer >= d.layers)
        fail(ErrorCode::InvalidArgument, std::string("render pass ") + role + " texture " + quoted(d.name) +
                                             ": mip " + std::to_string(mip) + " layer " +
                                             std::to_string(layer) + " does not exist");
}

} // namespace

CommandList::CommandList() noexcept = default;
CommandList::CommandList(std::unique_ptr<detail::CommandListObject> object) : object_(std::move(object)) {}
CommandList::~CommandList() = default;
CommandList::CommandList(CommandList&&) noexcept = default;
CommandList& CommandList::operator=(CommandList&&) noexcept = default;

detail::CommandListObject& CommandList::object() const {
    if (!object_)
        fail(ErrorCode::InvalidUsage,
             "use of an empty CommandList handle (default-constructed or moved-from)");
    return *object_;
}

void CommandList::requireSameDevice(const detail::Object& resource) const {
    if (&resource.device() != &object().device())
        fail(ErrorCode::InvalidUsage, std::string(toString(resource.kind())) + " '" + resource.name() +
                                          "' belongs to another device than command list " +
                                          quoted(object_->name()));
}

void CommandList::requireRecording(const char* what) const {
    object().device();
    if (state_ == State::Submitted)
        fail(ErrorCode::InvalidUsage, std::string(what) + ": command list " + quoted(object_->name()) +
                                          " was already submitted; reset() it before recording again");
}

void CommandList::requireInPass(const char* what) const {
    requireRecording(what);
    if (!inPass_) fail(ErrorCode::InvalidUsage, std::string(what) + " outside a render pass");
}

void CommandList::requireOutsidePass(const char* what) const {
    requireRecording(what);
    if (inPass_) fail(ErrorCode::InvalidUsage, std::string(what) + " inside a render pass");
}

void CommandList::requireBoundAlive(const char* what) const {
    const detail::DeviceBackend& device = object().device();
    if (device.destructions() == checkedDestructions_) return;
    auto destroyed = [&](const std::string& binding) {
        fail(ErrorCode::InvalidUsage,
             std::string(what) + ": the " + binding + " was destroyed after it was bound; bind it again");
    };
    for (uint32_t slot = 0; slot < vertexSerials_.size(); ++slot)
        if ((boundVertexSlots_ >> slot & 1) && !device.isLive(vertexSerials_[slot]))
            destroyed("buffer at vertex slot " + std::to_string(slot));
    if (indexBufferBound_ && !device.isLive(indexSerial_)) destroyed("index buffer");
    for (uint32_t set = 0; set < boundResources_.size(); ++set)
        for (uint64_t bits = boundResources_[set]; bits; bits &= bits - 1) {
            const auto binding = static_cast<uint32_t>(std::countr_zero(bits));
            const uint64_t sampler = samplerSerials_[set][binding];
            if (!device.isLive(resourceSerials_[set][binding]) || (sampler && !device.isLive(sampler)))
                destroyed("resource at (set " + std::to_string(set) + ", binding " + std::to_string(binding) + ")");
        }
    checkedDestructions_ = device.destructions();
}

const detail::PipelineObject& CommandList::boundPipeline(const char* what) const {
    if (!pipeline_) fail(ErrorCode::InvalidUsage, std::string(what) + " without a bound pipeline");
    // Pushes and binds by name come once per draw: look the pipeline up only when something was destroyed.
    const detail::DeviceBackend& device = object().device();
    if (device.destructions() != checkedDestructions_ && !device.isLive(pipelineSerial_))
        fail(ErrorCode::InvalidUsage,
             std::string(what) + ": the pipeline was destroyed after it was bound; bind it again");
    return *pipeline_;
}

void CommandList::requireDrawable(const char* what) const {
    requireInPass(what);
    boundPipeline(what);
    requireBoundAlive(what);
    const uint32_t missingSlots = pipeline_->requiredVertexSlots() & ~boundVertexSlots_;
    if (missingSlots)
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + quoted(pipeline_->name()) +
                                          ": vertex buffer slot " +
                                          std::to_string(std::countr_zero(missingSlots)) + " is not bound");
    const auto& required = pipeline_->requiredResources();
    for (uint32_t set = 0; set < required.size(); ++set) {
        const uint64_t missing = required[set] & ~boundResources_[set];
        if (!missing) continue;
        const uint32_t binding = static_cast<uint32_t>(std::countr_zero(missing));
        std::string resource = "(set " + std::to_string(set) + ", binding " + std::to_string(binding) + ")";
        for (const UniformBlock& b : pipeline_->reflection().uniformBlocks)
            if (b.set == set && b.binding == binding)
                resource = "uniform block " + quoted(b.name) + " " + resource;
        for (const SampledImage& s : pipeline_->reflection().sampledImages)
            if (s.set == set && s.binding == binding) resource = "texture " + quoted(s.name) + " " + resource;
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + quoted(pipeline_->name()) +
                                          ": " + resource + " is not bound");
    }
}

void CommandList::markBound(uint32_t set, uint32_t binding, const detail::Object& resource,
                            const detail::Object* sampler) {
    if (set >= boundResources_.size() || binding >= 64)
        fail(ErrorCode::InvalidArgument, "binding (set " + std::to_string(set) + ", binding " +
                                             std::to_string(binding) +
                                             ") is beyond Facet's 4 sets of 64 bindings");
    boundResources_[set] |= 1ull << binding;
    resourceSerials_[set][binding] = resource.serial();
    samplerSerials_[set][binding] = sampler ? sampler->serial() : 0;
}

CommandStats CommandList::stats() const {
    return {draws_, requested_, object().issued};
}

void CommandList::reset() {
    object().device();
    object_->reset();
    object_->issued = {};
    requested_ = {};
    draws_ = 0;
    state_ = State::Recording;
    inPass_ = false;
    pipeline_ = nullptr;
    boundVertexSlots_ = 0;
    indexBufferBound_ = false;
    boundResources_ = {};
}

void CommandList::beginRenderPass(const RenderPassDesc& pass) {
    requireOutsidePass("beginRenderPass");
    if (pass.colors.empty() && !pass.depth.texture)
        fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "' has no attachments");
    if (pass.colors.size() > kMaxColorAttachments)
        fail(ErrorCode::InvalidArgument,
             "render pass '" + pass.label + "' has more than 8 colour attachments");

    uint32_t width = 0, height = 0, samples = 0;
    auto checkExtent = [&](const Texture& t, uint32_t mip) {
        const uint32_t w = t.width(mip), h = t.height(mip), s = t.desc().samples;
        if (samples == 0) {
            width = w, height = h, samples = s;
        } else if (w != width || h != height || s != samples) {
            fail(ErrorCode::InvalidArgument,
                 "render pass '" + pass.label + "': attachment " + quoted(t.desc().name) + " is " +
                     std::to_string(w) + "x" + std::to_string(h) + " with " + std::to_string(s) +
                     " sample(s), unlike the others (" + std::to_string(width) + "x" +
                     std::to_string(height) + ", " + std::to_string(samples) + ")");
        }
    };
    passColorCount_ = 0;
    for (const ColorAttachment& c : pass.colors) {
        checkAttachment(c.texture, c.mip, c.layer, "colour attachment");
        if (!isColorFormat(c.texture->format()))
            fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "': colour attachment " +
                                                 quoted(c.texture->desc().name) + " has the depth format " +
                                                 std::string(toString(c.texture->format())));
        checkExtent(*c.texture, c.mip);
        if (c.resolveTarget) {
            checkAttachment(c.resolveTarget, 0, 0, "resolve target");
            const TextureDesc& r = c.resolveTarget->desc();
            if (c.texture->desc().samples == 1 || r.samples != 1)
                fail(ErrorCode::InvalidArgument,
                     "render pass '" + pass.label +
                         "': a resolve target needs a multisampled attachment and "
                         "a single-sampled target (" +
                         quoted(r.name) + ")");
            if (r.format != c.texture->format() || r.width != c.texture->width(c.mip) ||
                r.height != c.texture->height(c.mip))
                fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "': resolve target " +
                                                     quoted(r.name) + " differs in format or size from " +
                                                     quoted(c.texture->desc().name));
        }
        passColorFormats_[passColorCount_++] = c.texture->format();
    }
    passDepthFormat_ = Format::Undefined;
    if (pass.depth.texture) {
        checkAttachment(pass.depth.texture, 0, pass.depth.layer, "depth attachment");
        if (!isDepthFormat(pass.depth.texture->format()))
            fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "': depth attachment " +
                                                 quoted(pass.depth.texture->desc().name) +
                                                 " has the colour format " +
                                                 std::string(toString(pass.depth.texture->format())));
        checkExtent(*pass.depth.texture, 0);
        passDepthFormat_ = pass.depth.texture->format();
    }
    passSamples_ = samples;
    object_->beginRenderPass(pass);
    inPass_ = true;
    pipeline_ = nullptr;
}

void CommandList::endRenderPass() {
    requireInPass("endRenderPass");
    object_->endRenderPass();
    inPass_ = false;
    pipeline_ = nullptr;
}

void CommandList::setViewport(const Viewport& viewport) {
    requireInPass("setViewport");
    if (!(viewport.width > 0 && viewport.height > 0))
        fail(ErrorCode::InvalidArgument, "setViewport: width and height must be positive");
    object_->setViewport(viewport);
}

void CommandList::setScissor(const Rect& scissor) {
    requireInPass("setScissor");
    object_->setScissor(scissor);
}

void CommandList::bindPipeline(const GraphicsPipeline& pipeline) {
    requireInPass("bindPipeline");
    const detail::PipelineObject& p = pipeline.object();
    requireSameDevice(p);
    const GraphicsPipelineDesc& d = p.desc();
    bool matches = d.colorFormats.size() == passColorCount_ && d.depthFormat == passDepthFormat_ &&
                   d.samples == passSamples_;
    for (uint32_t i = 0; matches && i < passColorCount_; ++i)
        matches = d.colorFormats[i] == passColorFormats_[i];
    if (!matches) {
        std::string pass;
        for (uint32_t i = 0; i < passColorCount_; ++i)
            pass += std::string(toString(passColorFormats_[i])) + " ";
        fail(ErrorCode::InvalidUsage, "pipeline " + quoted(p.name()) +
                                          " was made for other attachments than the open render pass (" +
                                          pass + "depth " + std::string(toString(passDepthFormat_)) + ", " +
                                          std::to_string(passSamples_) + " sample(s))");
    }
    pipeline_ = &p;
    pipelineSerial_ = p.serial();
    ++requested_.pipelines;
    object_->bindPipeline(p);
}

void CommandList::bindVertexBuffer(uint32_t slot, const Buffer& buffer, uint64_t offset) {
    requireInPass("bindVertexBuffer");
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, BufferUsage::Vertex))
        fail(ErrorCode::InvalidUsage,
             "buffer " + quoted(b.name()) + " bound as a vertex buffer lacks BufferUsage::Vertex");
    if (slot >= 16)
        fail(ErrorCode::InvalidArgument, "vertex buffer slot " + std::to_string(slot) + " is beyond 15");
    if (offset >= b.desc().size)
        fail(ErrorCode::InvalidArgument, "vertex buffer offset is beyond buffer " + quoted(b.name()));
    boundVertexSlots_ |= 1u << slot;
    vertexSerials_[slot] = b.serial();
    ++requested_.vertexBuffers;
    object_->bindVertexBuffer(slot, b, offset);
}

void CommandList::bindIndexBuffer(const Buffer& buffer, IndexType type, uint64_t offset) {
    requireInPass("bindIndexBuffer");
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, BufferUsage::Index))
        fail(ErrorCode::InvalidUsage,
             "buffer " + quoted(b.name()) + " bound as an index buffer lacks BufferUsage::Index");
    if (offset % (type == IndexType::UInt16 ? 2 : 4))
        fail(ErrorCode::InvalidArgument, "index buffer offset must be a multiple of the index size");
    indexBufferBound_ = true;
    indexSerial_ = b.serial();
    ++requested_.indexBuffers;
    object_->bindIndexBuffer(b, type, offset);
}

void CommandList::bindUniformBuffer(std::string_view name, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    requireInPass("bindUniformBuffer");
    const detail::PipelineObject& pipeline = boundPipeline("bindUniformBuffer by name");
    const UniformBlock* block = pipeline.reflection().findUniformBlock(name);
    if (!block)
        fail(ErrorCode::InvalidArgument, "pipeline " + quoted(pipeline.name()) +
                                             " has no uniform block named '" + std::string(name) + "'");
    bindUniformBuffer(block->set, block->binding, buffer, offset, size);
}

void CommandList::bindUniformBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    requireInPass("bindUniformBuffer");
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, BufferUsage::Uniform))
        fail(ErrorCode::InvalidUsage,
             "buffer " + quoted(b.name()) + " bound as a uniform buffer lacks BufferUsage::Uniform");
    const Limits& limits = b.device().capabilities().limits;
    if (offset % limits.uniformBufferOffsetAlignment)
        fail(ErrorCode::InvalidArgument, "uniform buffer offset " + std::to_string(offset) +
                                             " is not a multiple of " +
                                             std::to_string(limits.uniformBufferOffsetAlignment));
    if (offset >= b.desc().size)
        fail(ErrorCode::InvalidArgument, "uniform buffer offset is beyond buffer " + quoted(b.name()));
    if (size == 0) size = b.desc().size - offset;
    if (size > b.desc().size - offset)
        fail(ErrorCode::InvalidArgument, "uniform buffer range overruns buffer " + quoted(b.name()));
    markBound(set, binding, b);
    ++requested_.uniformBuffers;
    object_->bindUniformBuffer(set, binding, b, offset, size);
}

void CommandList::bindTexture(std::string_view name, const Texture& texture, const Sampler& sampler) {
    requireInPass("bindTexture");
    const detail::PipelineObject& pipeline = boundPipeline("bindTexture by name");
    const SampledImage* image = pipeline.reflection().findSampledImage(name);
    if (!image)
        fail(ErrorCode::InvalidArgument,
             "pipeline " + quoted(pipeline.name()) + " has no texture named '" + std::string(name) + "'");
    bindTexture(image->set, image->binding, texture, sampler);
}

void CommandList::bindTexture(uint32_t set, uint32_t binding, const Texture& texture,
                              const Sampler& sampler) {
    requireInPass("bindTexture");
    const detail::TextureObject& t = texture.object();
    const detail::SamplerObject& s = sampler.object();
    requireSameDevice(t);
    requireSameDevice(s);
    if (!hasAny(t.desc().usage, TextureUsage::Sampled))
        fail(ErrorCode::InvalidUsage,
             "texture " + quoted(t.name()) + " is bound for sampling but lacks TextureUsage::Sampled");
    markBound(set, binding, t, &s);
    ++requested_.textures;
    object_->bindTexture(set, binding, t, s);
}

void CommandList::pushConstants(const void* data, uint32_t size, uint32_t offset) {
    requireInPass("pushConstants");
    const detail::PipelineObject& pipeline = boundPipeline("pushConstants");
    const auto& block = pipeline.reflection().pushConstants;
    if (!block)
        fail(ErrorCode::InvalidUsage, "pipeline " + quoted(pipeline.name()) + " has no push-constant block");
    if (!data || offset + uint64_t(size) > block->size)
        fail(ErrorCode::InvalidArgument, "pushConstants of " + std::to_string(size) + " bytes at offset " +
                                             std::to_string(offset) + " overruns the " +
                                             std::to_string(block->size) + "-byte block of pipeline " +
                                             quoted(pipeline.name()));
    object_->pushConstants(data, size, offset);
}

void CommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                       uint32_t firstInstance) {
    requireDrawable("draw");
    ++draws_;
    object_->draw(vertexCount, instanceCount, firstVertex, firstInstance);
}

void CommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                              int32_t vertexOffset, uint32_t firstInstance) {
    requireDrawable("drawIndexed");
    if (!indexBufferBound_) fail(ErrorCode::InvalidUsage, "drawIndexed without a bound index buffer");
    ++draws_;
    object_->drawIndexed(indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void CommandList::copyBuffer(const Buffer& src, uint64_t srcOffset, Buffer& dst, uint64_t dstOffset,
                             uint64_t size) {
    requireOutsidePass("copyBuffer");
    const detail::BufferObject& s = src.object();
    detail::BufferObject& d = dst.object();
    requireSameDevice(s);
    requireSameDevice(d);
    if (srcOffset > s.desc().size || size > s.desc().size - srcOffset || dstOffset > d.desc().size ||
        size > d.desc().size - dstOffset)
        fail(ErrorCode::InvalidArgument, "copyBuffer of " + std::to_string(size) + " bytes overruns " +
                                             quoted(s.name()) + " or " + quoted(d.name()));
    if (&s == &d && srcOffset < dstOffset + size && dstOffset < srcOffset + size)
        fail(ErrorCode::InvalidArgument,
             "copyBuffer within " + quoted(s.name()) + " with overlapping ranges");
    object_->copyBuffer(s, srcOffset, d, dstOffset, size);
}

namespace {

uint64_t levelBytes(const TextureDesc& d, uint32_t mip) {
    return uint64_t(mipExtent(d.width, mip)) * mipExtent(d.height, mip) * formatInfo(d.format).bytesPerTexel;
}

void checkCopyable(const TextureDesc& d, uint32_t mip, uint32_t layer, const char* what) {
    if (mip >= d.mipLevels || layer >= d.layers)
        fail(ErrorCode::InvalidArgument, std::string(what) + ": texture '" + d.name + "' has no mip " +
                                             std::to_string(mip) + " layer " + std::to_string(layer));
}

} // namespace

void CommandList::copyBufferToTexture(const Buffer& src, uint64_t srcOffset, Texture& dst, uint32_t mip,
                                      uint32_t layer) {
    requireOutsidePass("copyBufferToTexture");
    const detail::BufferObject& s = src.object();
    detail::TextureObject& d = dst.object();
    requireSameDevice(s);
    requireSameDevice(d);
    checkCopyable(d.desc(), mip, layer, "copyBufferToTexture");
    if (d.desc().samples > 1 || isDepthFormat(d.desc().format))
        fail(ErrorCode::Unsupported, "copyBufferToTexture into " + quoted(d.name()) +
                                         ": only single-sampled colour textures can be filled from buffers");
    const uint64_t bytes = levelBytes(d.desc(), mip);
    if (srcOffset > s.desc().size || bytes > s.desc().size - srcOffset)
        fail(ErrorCode::InvalidArgument, "copyBufferToTexture needs " + std::to_string(bytes) +
                                             " bytes from buffer " + quoted(s.name()) + " at offset " +
                                             std::to_string(srcOffset));
    object_->copyBufferToTexture(s, srcOffset, d, mip, layer);
}

void CommandList::copyTextureToBuffer(const Texture& src, uint32_t mip, uint32_t layer, Buffer& dst,
                                      uint64_t dstOffset) {
    requireOutsidePass("copyTextureToBuffer");
    const detail::TextureObject& s = src.object();
    detail::BufferObject& d = dst.object();
    requireSameDevice(s);
    requireSameDevice(d);
    checkCopyable(s.desc(), mip, layer, "copyTextureToBuffer");
    if (s.desc().samples > 1 || isDepthFormat(s.desc().format))
        fail(ErrorCode::Unsupported, "copyTextureToBuffer from " + quoted(s.name()) +
                                         ": only single-sampled colour textures can be copied to buffers");
    const uint64_t bytes = levelBytes(s.desc(), mip);
    if (dstOffset > d.desc().size || bytes > d.desc().size - dstOffset)
        fail(ErrorCode::InvalidArgument, "copyTextureToBuffer needs " + std::to_string(bytes) +
                                             " bytes in buffer " + quoted(d.name()) + " at offset " +
                                             std::to_string(dstOffset));
    object_->copyTextureToBuffer(s, mip, layer, d, dstOffset);
}

void CommandList::copyTexture(const Texture& src, uint32_t srcMip, uint32_t srcLayer, Texture& dst,
                              uint32_t dstMip, uint32_t dstLayer) {
    requireOutsidePass("copyTexture");
    const detail::TextureObject& s = src.object();
    detail::TextureObject& d = dst.object();
    requireSameDevice(s);
    requireSameDevice(d);
    checkCopyable(s.desc(), srcMip, srcLayer, "copyTexture source");
    checkCopyable(d.desc(), dstMip, dstLayer, "copyTexture destination");
    if (s.desc().format != d.desc().format || s.desc().samples != d.desc().samples ||
        mipExtent(s.desc().width, srcMip) != mipExtent(d.desc().width, dstMip) ||
        mipExtent(s.desc().height, srcMip) != mipExtent(d.desc().height, dstMip))
        fail(ErrorCode::InvalidArgument, "copyTexture from " + quoted(s.name()) + " to " + quoted(d.name()) +
                                             ": formats, sample counts and level sizes must match");
    if (&s == &d && srcMip == dstMip && srcLayer == dstLayer)
        fail(ErrorCode::InvalidArgument,
             "copyTexture of " + quoted(s.name()) + " onto the same level and layer");
    object_->copyTexture(s, srcMip, srcLayer, d, dstMip, dstLayer);
}

void CommandList::generateMips(Texture& texture) {
    requireOutsidePass("generateMips");
    detail::TextureObject& t = texture.object();
    requireSameDevice(t);
    if (t.desc().samples > 1 || isDepthFormat(t.desc().format))
        fail(ErrorCode::Unsupported,
             "generateMips on " + quoted(t.name()) + ": needs a single-sampled colour texture");
    if (t.desc().mipLevels > 1) object_->generateMips(t);
}

void CommandList::beginTimer(GpuTimer& timer) {
    requireRecording("beginTimer");
    requireSameDevice(timer.object());
    object_->beginTimer(timer.object());
}

void CommandList::endTimer(GpuTimer& timer) {
    requireRecording("endTimer");
    requireSameDevice(timer.object());
    object_->endTimer(timer.object());
}

} // namespace facet
