#include "bound_resources.hpp"

#include "command_list_messages.hpp"
#include "facet/error.hpp"
#include "facet/resources.hpp"

namespace facet::detail {
namespace {

std::string where(uint32_t set, uint32_t binding) {
    return "(set " + std::to_string(set) + ", binding " + std::to_string(binding) + ")";
}

} // namespace

void BoundResources::bind(uint32_t set, uint32_t binding, const Object& object, uint64_t rangeOrMip) {
    bound_[set][binding] = {&object, object.serial(), rangeOrMip};
    graphicsChecked_ = computeChecked_ = false;
}

void BoundResources::beginPass(const RenderPassDesc& pass) {
    attachmentCount_ = 0;
    for (uint32_t i = 0; i < pass.colors.size(); ++i) {
        const ColorAttachment& c = pass.colors[i];
        attachments_[attachmentCount_++] = {c.texture->object().serial(), c.mip, Role::Color, i};
        if (c.resolveTarget)
            attachments_[attachmentCount_++] = {c.resolveTarget->object().serial(), 0, Role::Resolve, i};
    }
    depthSerial_ = 0;
    if (pass.depth.texture) {
        depthSerial_ = pass.depth.texture->object().serial();
        attachments_[attachmentCount_++] = {depthSerial_, pass.depth.mip, Role::Depth, 0};
    }
    depthReadOnly_ = pass.depth.texture && pass.depth.readOnly;
    passLabel_ = pass.label;
    graphicsChecked_ = false;
}

void BoundResources::endPass() {
    attachmentCount_ = 0;
    depthSerial_ = 0;
    depthReadOnly_ = false;
}

void BoundResources::reset() {
    bound_ = {};
    endPass();
    graphicsChecked_ = computeChecked_ = false;
}

void BoundResources::check(const char* what, const std::string& pipeline, const ShaderReflection& reflection,
                           bool graphics) {
    bool& checked = graphics ? graphicsChecked_ : computeChecked_;
    if (checked) return;
    checkRanges(what, pipeline, reflection);
    if (graphics) checkFeedback(what, pipeline, reflection);
    checked = true;
}

void BoundResources::checkRanges(const char* what, const std::string& pipeline,
                                 const ShaderReflection& reflection) const {
    // `kind` and `name` are pasted into a message only when the range falls short: draws allocate nothing.
    auto require = [&](uint32_t set, uint32_t binding, uint64_t needed, const char* kind,
                       const std::string& name) {
        const Entry& e = bound_[set][binding];
        if (e.rangeOrMip >= needed) return;
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + inQuotes(pipeline) + ": " +
                                          kind + inQuotes(name) + " " + where(set, binding) + " is " +
                                          std::to_string(needed) + " bytes, but buffer " +
                                          inQuotes(e.object->name()) + " is bound there with a range of " +
                                          std::to_string(e.rangeOrMip) + " bytes");
    };
    for (const UniformBlock& b : reflection.uniformBlocks)
        require(b.set, b.binding, b.size, "uniform block ", b.name);
    for (const StorageBlock& b : reflection.storageBlocks)
        require(b.set, b.binding, b.size,
                b.runtimeArrayStride ? "the fixed part of storage block " : "storage block ", b.name);
}

const BoundResources::Attachment* BoundResources::attachmentOf(uint64_t serial) const {
    for (uint32_t i = 0; i < attachmentCount_; ++i)
        if (attachments_[i].serial == serial) return &attachments_[i];
    return nullptr;
}

std::string BoundResources::describe(const Attachment& a) {
    switch (a.role) {
    case Role::Color:
        return "colour attachment " + std::to_string(a.color);
    case Role::Resolve:
        return "the resolve target of colour attachment " + std::to_string(a.color);
    case Role::Depth:
        break;
    }
    return "the depth attachment";
}

void BoundResources::checkFeedback(const char* what, const std::string& pipeline,
                                   const ShaderReflection& reflection) const {
    if (attachmentCount_ == 0) return;
    auto loop = [&](const Entry& e, const Attachment& a, const std::string& use, const std::string& hint) {
        fail(ErrorCode::InvalidUsage, std::string(what) + " with pipeline " + inQuotes(pipeline) +
                                          ": texture " + inQuotes(e.object->name()) + " is bound " + use +
                                          " while it is " + describe(a) + " of the open render pass " +
                                          inQuotes(passLabel_) + " (a feedback loop); " + hint);
    };
    for (const SampledImage& image : reflection.sampledImages) {
        const Entry& e = bound_[image.set][image.binding];
        const Attachment* a = attachmentOf(e.serial);
        if (!a || (a->role == Role::Depth && depthReadOnly_)) continue;
        loop(e, *a, "for sampling to '" + image.name + "' " + where(image.set, image.binding),
             a->role == Role::Depth
                 ? "a pass samples its depth attachment only when it declares it read-only "
                   "(DepthAttachment::readOnly)"
                 : "end the pass first, or sample a copy");
    }
    for (const StorageImage& image : reflection.storageImages) {
        const Entry& e = bound_[image.set][image.binding];
        const Attachment* a = attachmentOf(e.serial);
        if (!a || a->mip != e.rangeOrMip) continue;
        loop(e, *a,
             "as storage image '" + image.name + "' " + where(image.set, image.binding) + " at mip " +
                 std::to_string(e.rangeOrMip),
             "bind another mip level, or end the pass first");
    }
}

} // namespace facet::detail
