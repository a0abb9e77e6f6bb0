#include "facet/command_list.hpp"

#include "bound_resources.hpp"
#include "command_list_messages.hpp"
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "hazard_tracker.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

namespace facet {

using detail::inQuotes;
using detail::requireIntegerClear;
namespace {

void checkAttachment(const Texture* texture, uint32_t mip, uint32_t layer, const char* role) {
    if (!texture || !texture->valid())
        fail(ErrorCode::InvalidUsage, std::string("render pass ") + role + " is an empty texture handle");
    const TextureDesc& d = texture->desc();
    if (!hasAny(d.usage, TextureUsage::RenderTarget))
        fail(ErrorCode::InvalidUsage, std::string("render pass ") + role + " texture " + inQuotes(d.name) +
                                          " was created without TextureUsage::RenderTarget");
    if (mip >= d.mipLevels || layer >= layerCount(d, mip))
        fail(ErrorCode::InvalidArgument, std::string("render pass ") + role + " texture " + inQuotes(d.name) +
                                             ": mip " + std::to_string(mip) + " layer " +
                                             std::to_string(layer) + " does not exist");
}

} // namespace

CommandList::CommandList() noexcept = default;
CommandList::CommandList(std::unique_ptr<detail::CommandListObject> object)
    : object_(std::move(object)), hazards_(std::make_unique<detail::HazardTracker>()),
      bound_(std::make_unique<detail::BoundResources>()) {}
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
                                          inQuotes(object_->name()));
}

void CommandList::requireRecording(const char* what) const {
    object().device();
    if (state_ == State::Submitted)
        fail(ErrorCode::InvalidUsage, std::string(what) + ": command list " + inQuotes(object_->name()) +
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
    if (computePipeline_ && !device.isLive(computePipelineSerial_)) destroyed("compute pipeline");
    for (uint32_t set = 0; set < boundResources_.size(); ++set)
        for (uint64_t bits = boundResources_[set]; bits; bits &= bits - 1) {
            const auto binding = static_cast<uint32_t>(std::countr_zero(bits));
            const uint64_t sampler = samplerSerials_[set][binding];
            if (!device.isLive(resourceSerials_[set][binding]) || (sampler && !device.isLive(sampler)))
                destroyed("resource at (set " + std::to_string(set) + ", binding " + std::to_string(binding) +
                          ")");
        }
    checkedDestructions_ = device.destructions();
}

void CommandList::requirePipelineAlive(const char* what, uint64_t serial, const char* kind) const {
    // Pushes and binds by name come once per draw: look the pipeline up only when something was destroyed.
    const detail::DeviceBackend& device = object().device();
    if (device.destructions() != checkedDestructions_ && !device.isLive(serial))
        fail(ErrorCode::InvalidUsage,
             std::string(what) + ": the " + kind + " was destroyed after it was bound; bind it again");
}

const detail::PipelineObject& CommandList::boundPipeline(const char* what) const {
    if (!pipeline_) fail(ErrorCode::InvalidUsage, std::string(what) + " without a bound pipeline");
    requirePipelineAlive(what, pipelineSerial_, "pipeline");
    return *pipeline_;
}

void CommandList::requireDrawable(const char* what) const {
    requireInPass(what);
    boundPipeline(what);
    requireBoundAlive(what);
    const uint32_t missingSlots = pipeline_->requiredVertexSlots() & ~boundVertexSlots_;
    if (missingSlots)
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + inQuotes(pipeline_->name()) +
                                          ": vertex buffer slot " +
                                          std::to_string(std::countr_zero(missingSlots)) + " is not bound");
    requireBindings(what, *pipeline_, pipeline_->bindings(), pipeline_->reflection());
    bound_->check(what, pipeline_->name(), pipeline_->reflection(), true);
}

void CommandList::requireDispatchable(const char* what) const {
    requireOutsidePass(what);
    if (!computePipeline_)
        fail(ErrorCode::InvalidUsage, std::string(what) + " without a bound compute pipeline");
    requireBoundAlive(what);
    requireBindings(what, *computePipeline_, computePipeline_->bindings(), computePipeline_->reflection());
    bound_->check(what, computePipeline_->name(), computePipeline_->reflection(), false);
}

namespace {

// "uniform block 'Camera' (set 0, binding 1)": the shader's name for what it expects at a binding.
std::string describeBinding(const ShaderReflection& r, uint32_t set, uint32_t binding) {
    const std::string where = "(set " + std::to_string(set) + ", binding " + std::to_string(binding) + ")";
    auto at = [&](const auto& list, const char* kind) -> std::string {
        for (const auto& item : list)
            if (item.set == set && item.binding == binding)
                return std::string(kind) + " " + inQuotes(item.name) + " ";
        return "";
    };
    return at(r.uniformBlocks, "uniform block") + at(r.sampledImages, "texture") +
           at(r.storageBlocks, "storage block") + at(r.storageImages, "storage image") + where;
}

} // namespace

void CommandList::requireBindings(const char* what, const detail::Object& pipeline,
                                  const detail::PipelineBindings& bindings,
                                  const ShaderReflection& reflection) const {
    const auto& required = bindings.required();
    for (uint32_t set = 0; set < kMaxBindingSets; ++set) {
        const uint64_t missing = required[set] & ~boundResources_[set];
        if (!missing) continue;
        const auto binding = static_cast<uint32_t>(std::countr_zero(missing));
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + inQuotes(pipeline.name()) +
                                          ": " + describeBinding(reflection, set, binding) + " is not bound");
    }
    for (size_t kind = 0; kind < detail::kBindingKinds; ++kind)
        for (uint32_t set = 0; set < kMaxBindingSets; ++set) {
            const uint64_t wrong = bindings.requiredByKind()[kind][set] & ~boundByKind_[kind][set];
            if (!wrong) continue;
            const auto binding = static_cast<uint32_t>(std::countr_zero(wrong));
            std::string bound = "resource";
            for (size_t other = 0; other < detail::kBindingKinds; ++other)
                if (boundByKind_[other][set] >> binding & 1)
                    bound = detail::toString(static_cast<detail::BindingKind>(other));
            fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + inQuotes(pipeline.name()) +
                                              ": " + describeBinding(reflection, set, binding) + " needs a " +
                                              detail::toString(static_cast<detail::BindingKind>(kind)) +
                                              " but a " + bound + " is bound there");
        }
}

void CommandList::markBound(uint32_t set, uint32_t binding, detail::BindingKind kind,
                            const detail::Object& resource, uint64_t rangeOrMip,
                            const detail::Object* sampler) {
    if (set >= kMaxBindingSets || binding >= kMaxBindingsPerSet)
        fail(ErrorCode::InvalidArgument, "binding (set " + std::to_string(set) + ", binding " +
                                             std::to_string(binding) + ") is beyond Facet's " +
                                             std::to_string(kMaxBindingSets) + " sets of " +
                                             std::to_string(kMaxBindingsPerSet) + " bindings");
    boundResources_[set] |= 1ull << binding;
    for (auto& masks : boundByKind_) masks[set] &= ~(1ull << binding);
    boundByKind_[static_cast<size_t>(kind)][set] |= 1ull << binding;
    resourceSerials_[set][binding] = resource.serial();
    samplerSerials_[set][binding] = sampler ? sampler->serial() : 0;
    bound_->bind(set, binding, resource, rangeOrMip);
}

CommandStats CommandList::stats() const {
    static_assert(std::tuple_size_v<decltype(boundByKind_)> == detail::kBindingKinds);
    return {draws_, dispatches_, barriers_, requested_, object().issued};
}

void CommandList::reset() {
    object().device();
    object_->reset();
    object_->issued = {};
    requested_ = {};
    draws_ = dispatches_ = barriers_ = 0;
    state_ = State::Recording;
    inPass_ = false;
    debugDepth_ = 0;
    pipeline_ = nullptr;
    computePipeline_ = nullptr;
    boundVertexSlots_ = 0;
    indexBufferBound_ = false;
    boundResources_ = {};
    boundByKind_ = {};
    hazards_->reset();
    bound_->reset();
}

void CommandList::beginRenderPass(const RenderPassDesc& pass) {
    requireOutsidePass("beginRenderPass");
    if (pass.colors.empty() && !pass.depth.texture)
        fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "' has no attachments");
    if (pass.colors.size() > kMaxColorAttachments)
        fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "' has more than " +
                                             std::to_string(kMaxColorAttachments) + " colour attachments");

    uint32_t width = 0, height = 0, samples = 0;
    auto checkExtent = [&](const Texture& t, uint32_t mip) {
        const uint32_t w = t.width(mip), h = t.height(mip), s = t.desc().samples;
        if (samples == 0) {
            width = w, height = h, samples = s;
        } else if (w != width || h != height || s != samples) {
            fail(ErrorCode::InvalidArgument,
                 "render pass '" + pass.label + "': attachment " + inQuotes(t.desc().name) + " is " +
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
                                                 inQuotes(c.texture->desc().name) + " has the depth format " +
                                                 std::string(toString(c.texture->format())));
        checkExtent(*c.texture, c.mip);
        if (c.load == LoadOp::Clear && formatInfo(c.texture->format()).isInteger)
            requireIntegerClear(c.clearColor, *c.texture, &pass.label);
        if (c.resolveTarget) {
            checkAttachment(c.resolveTarget, 0, 0, "resolve target");
            const TextureDesc& r = c.resolveTarget->desc();
            if (c.texture->desc().samples == 1 || r.samples != 1)
                fail(ErrorCode::InvalidArgument,
                     "render pass '" + pass.label +
                         "': a resolve target needs a multisampled attachment and "
                         "a single-sampled target (" +
                         inQuotes(r.name) + ")");
            if (formatInfo(r.format).isInteger)
                fail(ErrorCode::Unsupported, "render pass '" + pass.label + "': colour attachment " +
                                                 inQuotes(c.texture->desc().name) +
                                                 " is of the integer format " +
                                                 std::string(toString(r.format)) +
                                                 ", whose samples cannot be averaged into a resolve target");
            if (r.format != c.texture->format() || r.width != c.texture->width(c.mip) ||
                r.height != c.texture->height(c.mip))
                fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "': resolve target " +
                                                     inQuotes(r.name) + " differs in format or size from " +
                                                     inQuotes(c.texture->desc().name));
        }
        passColorFormats_[passColorCount_++] = c.texture->format();
    }
    passDepthFormat_ = Format::Undefined;
    if (pass.depth.texture) {
        checkAttachment(pass.depth.texture, pass.depth.mip, pass.depth.layer, "depth attachment");
        if (!isDepthFormat(pass.depth.texture->format()))
            fail(ErrorCode::InvalidArgument, "render pass '" + pass.label + "': depth attachment " +
                                                 inQuotes(pass.depth.texture->desc().name) +
                                                 " has the colour format " +
                                                 std::string(toString(pass.depth.texture->format())));
        checkExtent(*pass.depth.texture, pass.depth.mip);
        passDepthFormat_ = pass.depth.texture->format();
        if (pass.depth.readOnly && pass.depth.load != LoadOp::Load)
            fail(ErrorCode::InvalidArgument,
                 "render pass '" + pass.label + "': its read-only depth attachment " +
                     inQuotes(pass.depth.texture->desc().name) +
                     " must be loaded (LoadOp::Load): nothing in the pass writes it");
    } else if (pass.depth.readOnly) {
        fail(ErrorCode::InvalidArgument, "render pass '" + pass.label +
                                             "' declares a read-only depth attachment "
                                             "but has none");
    }
    passSamples_ = samples;
    if (hazards_->active())
        if (const std::optional<detail::Barrier> barrier = hazards_->beforeRenderPass()) {
            ++barriers_;
            object_->barrier(*barrier);
        }
    object_->beginRenderPass(pass);
    bound_->beginPass(pass);
    inPass_ = true;
    pipeline_ = nullptr;
}

void CommandList::endRenderPass() {
    requireInPass("endRenderPass");
    object_->endRenderPass();
    bound_->endPass();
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

void CommandList::setStencilReference(uint32_t reference) {
    requireInPass("setStencilReference");
    if (reference > 0xff)
        fail(ErrorCode::InvalidArgument,
             "setStencilReference(" + std::to_string(reference) + "): stencil values are 8 bits (0..255)");
    object_->setStencilReference(reference);
}

namespace {

bool writesStencil(const StencilFace& f) {
    return f.fail != StencilOp::Keep || f.depthFail != StencilOp::Keep || f.pass != StencilOp::Keep;
}

bool writesDepthOrStencil(const GraphicsPipelineDesc& d) {
    const StencilState& s = d.stencil;
    return d.depth.writeEnable ||
           (s.enable && s.writeMask != 0 && (writesStencil(s.front) || writesStencil(s.back)));
}

} // namespace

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
        fail(ErrorCode::InvalidUsage, "pipeline " + inQuotes(p.name()) +
                                          " was made for other attachments than the open render pass (" +
                                          pass + "depth " + std::string(toString(passDepthFormat_)) + ", " +
                                          std::to_string(passSamples_) + " sample(s))");
    }
    if (bound_->depthReadOnly() && writesDepthOrStencil(d))
        fail(ErrorCode::InvalidUsage, "pipeline " + inQuotes(p.name()) +
                                          " writes depth or stencil, but the open render pass declares its "
                                          "depth attachment read-only");
    pipeline_ = &p;
    pipelineSerial_ = p.serial();
    bound_->pipelineChanged(true);
    ++requested_.pipelines;
    object_->bindPipeline(p);
}

void CommandList::bindVertexBuffer(uint32_t slot, const Buffer& buffer, uint64_t offset) {
    requireInPass("bindVertexBuffer");
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, BufferUsage::Vertex))
        fail(ErrorCode::InvalidUsage,
             "buffer " + inQuotes(b.name()) + " bound as a vertex buffer lacks BufferUsage::Vertex");
    if (slot >= kMaxVertexBufferSlots)
        fail(ErrorCode::InvalidArgument, "vertex buffer slot " + std::to_string(slot) + " is beyond " +
                                             std::to_string(kMaxVertexBufferSlots - 1));
    if (offset >= b.desc().size)
        fail(ErrorCode::InvalidArgument, "vertex buffer offset is beyond buffer " + inQuotes(b.name()));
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
             "buffer " + inQuotes(b.name()) + " bound as an index buffer lacks BufferUsage::Index");
    if (offset % (type == IndexType::UInt16 ? 2 : 4))
        fail(ErrorCode::InvalidArgument, "index buffer offset must be a multiple of the index size");
    indexBufferBound_ = true;
    indexOffset_ = offset;
    indexSerial_ = b.serial();
    ++requested_.indexBuffers;
    object_->bindIndexBuffer(b, type, offset);
}

// ---- Hazards between commands

void CommandList::orderAccesses(const detail::ResourceUse* uses, size_t count, bool trackReads) {
    const std::optional<detail::Barrier> barrier = hazards_->use({uses, count}, trackReads);
    // Inside a render pass no barrier can be placed: what draws of one pass write through storage is not
    // ordered against later draws of the same pass (docs/architecture.md).
    if (!barrier || inPass_) return;
    ++barriers_;
    object_->barrier(*barrier);
}

namespace {

// Every resource a draw or dispatch can touch, on the stack: the hazard checks allocate nothing.
struct CommandUses {
    std::array<detail::ResourceUse, kMaxVertexBufferSlots + 3 + kMaxBindingSets * kMaxBindingsPerSet> uses;
    size_t count = 0;
    void add(uint64_t serial, detail::Stages stages, detail::Accesses access) {
        uses[count++] = {serial, stages, access};
    }
};

} // namespace

void CommandList::orderDrawAccesses(const Buffer* indirect, const Buffer* count) {
    const detail::PipelineBindings& bindings = pipeline_->bindings();
    if (!hazards_->active() && !bindings.writesStorage()) return;
    CommandUses u;
    for (uint32_t slots = pipeline_->requiredVertexSlots(); slots; slots &= slots - 1)
        u.add(vertexSerials_[std::countr_zero(slots)], detail::Stages::VertexInput,
              detail::Accesses::VertexRead);
    if (indexBufferBound_) u.add(indexSerial_, detail::Stages::VertexInput, detail::Accesses::IndexRead);
    if (indirect)
        u.add(indirect->object().serial(), detail::Stages::DrawIndirect, detail::Accesses::IndirectRead);
    if (count) u.add(count->object().serial(), detail::Stages::DrawIndirect, detail::Accesses::IndirectRead);
    for (const detail::BindingUse& b : bindings.uses())
        u.add(resourceSerials_[b.set][b.binding], b.stages, b.access);
    orderAccesses(u.uses.data(), u.count, false);
}

void CommandList::orderDispatchAccesses(const Buffer* indirect) {
    CommandUses u;
    if (indirect)
        u.add(indirect->object().serial(), detail::Stages::DrawIndirect, detail::Accesses::IndirectRead);
    for (const detail::BindingUse& b : computePipeline_->bindings().uses())
        u.add(resourceSerials_[b.set][b.binding], b.stages, b.access);
    orderAccesses(u.uses.data(), u.count, true);
}

// ---- Draws and dispatches

void CommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                       uint32_t firstInstance) {
    requireDrawable("draw");
    orderDrawAccesses(nullptr, nullptr);
    ++draws_;
    object_->draw(vertexCount, instanceCount, firstVertex, firstInstance);
}

void CommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                              int32_t vertexOffset, uint32_t firstInstance) {
    requireDrawable("drawIndexed");
    if (!indexBufferBound_) fail(ErrorCode::InvalidUsage, "drawIndexed without a bound index buffer");
    orderDrawAccesses(nullptr, nullptr);
    ++draws_;
    object_->drawIndexed(indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void CommandList::requireIndirectBuffer(const Buffer& buffer, uint64_t offset, uint64_t bytes,
                                        const char* what) const {
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, BufferUsage::Indirect))
        fail(ErrorCode::InvalidUsage,
             std::string(what) + ": buffer " + inQuotes(b.name()) + " lacks BufferUsage::Indirect");
    if (offset % 4)
        fail(ErrorCode::InvalidArgument, std::string(what) + ": offset " + std::to_string(offset) + " into " +
                                             inQuotes(b.name()) + " is not a multiple of 4");
    if (offset > b.desc().size || bytes > b.desc().size - offset)
        fail(ErrorCode::InvalidArgument, std::string(what) + " reads " + std::to_string(bytes) +
                                             " bytes at offset " + std::to_string(offset) + " of buffer " +
                                             inQuotes(b.name()) + ", which has " +
                                             std::to_string(b.desc().size));
}

void CommandList::indirectDraw(const char* what, const Buffer& arguments, uint64_t offset,
                               const Buffer* count, uint64_t countOffset, uint32_t drawCount, uint32_t stride,
                               bool indexed) {
    requireDrawable(what);
    if (indexed && !indexBufferBound_)
        fail(ErrorCode::InvalidUsage, std::string(what) + " without a bound index buffer");
    // OpenGL's indirect draws count firstIndex from the start of the index buffer, whatever its bind offset.
    if (indexed && indexOffset_ != 0)
        fail(ErrorCode::InvalidUsage, std::string(what) + ": the index buffer is bound at offset " +
                                          std::to_string(indexOffset_) +
                                          "; indexed indirect draws need it at 0 (give firstIndex instead)");
    const Capabilities& caps = object().device().capabilities();
    const uint32_t record = indexed ? sizeof(DrawIndexedIndirectCommand) : sizeof(DrawIndirectCommand);
    if (drawCount == 0) fail(ErrorCode::InvalidArgument, std::string(what) + " of zero draws");
    if (drawCount > 1 && (stride < record || stride % 4))
        fail(ErrorCode::InvalidArgument, std::string(what) + ": stride " + std::to_string(stride) +
                                             " must be a multiple of 4 and at least " +
                                             std::to_string(record));
    if (count && !caps.drawIndirectCount)
        fail(ErrorCode::Unsupported, std::string(what) + ": this device cannot read draw counts from buffers "
                                                         "(Capabilities::drawIndirectCount)");
    if (drawCount > 1 && !count && !caps.multiDrawIndirect)
        fail(ErrorCode::Unsupported,
             std::string(what) + " of " + std::to_string(drawCount) +
                 " draws: this device draws one at a time (Capabilities::multiDrawIndirect)");
    if (drawCount > caps.limits.maxDrawIndirectCount)
        fail(ErrorCode::Unsupported, std::string(what) + " of " + std::to_string(drawCount) +
                                         " draws: the device allows " +
                                         std::to_string(caps.limits.maxDrawIndirectCount));
    requireIndirectBuffer(arguments, offset, uint64_t(drawCount - 1) * stride + record, what);
    if (count) requireIndirectBuffer(*count, countOffset, 4, what);
    orderDrawAccesses(&arguments, count);
    object_->drawIndirect({&arguments.object(), offset, count ? &count->object() : nullptr, countOffset,
                           drawCount, drawCount > 1 || count ? stride : record, indexed});
    ++draws_;
}

void CommandList::drawIndirect(const Buffer& arguments, uint64_t offset, uint32_t drawCount,
                               uint32_t stride) {
    indirectDraw("drawIndirect", arguments, offset, nullptr, 0, drawCount, stride, false);
}
void CommandList::drawIndexedIndirect(const Buffer& arguments, uint64_t offset, uint32_t drawCount,
                                      uint32_t stride) {
    indirectDraw("drawIndexedIndirect", arguments, offset, nullptr, 0, drawCount, stride, true);
}
void CommandList::drawIndirectCount(const Buffer& arguments, uint64_t offset, const Buffer& count,
                                    uint64_t countOffset, uint32_t maxDrawCount, uint32_t stride) {
    indirectDraw("drawIndirectCount", arguments, offset, &count, countOffset, maxDrawCount, stride, false);
}
void CommandList::drawIndexedIndirectCount(const Buffer& arguments, uint64_t offset, const Buffer& count,
                                           uint64_t countOffset, uint32_t maxDrawCount, uint32_t stride) {
    indirectDraw("drawIndexedIndirectCount", arguments, offset, &count, countOffset, maxDrawCount, stride,
                 true);
}

void CommandList::bindComputePipeline(const ComputePipeline& pipeline) {
    requireOutsidePass("bindComputePipeline");
    const detail::ComputePipelineObject& p = pipeline.object();
    requireSameDevice(p);
    computePipeline_ = &p;
    computePipelineSerial_ = p.serial();
    bound_->pipelineChanged(false);
    ++requested_.pipelines;
    object_->bindComputePipeline(p);
}

void CommandList::dispatch(uint32_t x, uint32_t y, uint32_t z) {
    requireDispatchable("dispatch");
    const Limits& limits = object().device().capabilities().limits;
    const uint32_t groups[3] = {x, y, z};
    for (uint32_t axis = 0; axis < 3; ++axis) {
        const std::string name(1, "xyz"[axis]);
        if (groups[axis] == 0)
            fail(ErrorCode::InvalidArgument, "dispatch of pipeline " + inQuotes(computePipeline_->name()) +
                                                 ": zero workgroups along " + name);
        if (groups[axis] > limits.maxComputeWorkGroupCount[axis])
            fail(ErrorCode::Unsupported, "dispatch of pipeline " + inQuotes(computePipeline_->name()) + ": " +
                                             std::to_string(groups[axis]) + " workgroups along " + name +
                                             "; the device allows " +
                                             std::to_string(limits.maxComputeWorkGroupCount[axis]));
    }
    orderDispatchAccesses(nullptr);
    ++dispatches_;
    object_->dispatch(x, y, z);
}

void CommandList::dispatchIndirect(const Buffer& arguments, uint64_t offset) {
    requireDispatchable("dispatchIndirect");
    requireIndirectBuffer(arguments, offset, sizeof(DispatchIndirectCommand), "dispatchIndirect");
    orderDispatchAccesses(&arguments);
    ++dispatches_;
    object_->dispatchIndirect(arguments.object(), offset);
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

void CommandList::pushDebugGroup(std::string_view label) {
    requireRecording("pushDebugGroup");
    if (debugDepth_ == kMaxDebugGroupDepth)
        fail(ErrorCode::InvalidUsage, "pushDebugGroup '" + std::string(label) + "': groups nest at most " +
                                          std::to_string(kMaxDebugGroupDepth) + " deep");
    ++debugDepth_;
    object_->pushDebugGroup(std::string(label));
}

void CommandList::popDebugGroup() {
    requireRecording("popDebugGroup");
    if (debugDepth_ == 0)
        fail(ErrorCode::InvalidUsage,
             "popDebugGroup on command list " + inQuotes(object_->name()) + " with no open debug group");
    --debugDepth_;
    object_->popDebugGroup();
}

void CommandList::insertDebugLabel(std::string_view label) {
    requireRecording("insertDebugLabel");
    object_->insertDebugLabel(std::string(label));
}

} // namespace facet
