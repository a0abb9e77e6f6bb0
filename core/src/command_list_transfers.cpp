// CommandList: copies, fills, clears and mip generation, recorded outside render passes.
#include "bound_resources.hpp"
#include "command_list_messages.hpp"
#include "facet/command_list.hpp"
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "hazard_tracker.hpp"

#include <algorithm>
#include <string>

namespace facet {

using detail::inQuotes;
using detail::requireIntegerClear;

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
                                             inQuotes(s.name()) + " or " + inQuotes(d.name()));
    if (&s == &d && srcOffset < dstOffset + size && dstOffset < srcOffset + size)
        fail(ErrorCode::InvalidArgument,
             "copyBuffer within " + inQuotes(s.name()) + " with overlapping ranges");
    orderTransfer(s, d);
    object_->copyBuffer(s, srcOffset, d, dstOffset, size);
}

namespace {

uint64_t levelBytes(const TextureDesc& d, uint32_t mip) {
    return uint64_t(mipExtent(d.width, mip)) * mipExtent(d.height, mip) * formatInfo(d.format).bytesPerTexel;
}

void checkCopyable(const TextureDesc& d, uint32_t mip, uint32_t layer, const char* what) {
    if (mip >= d.mipLevels || layer >= layerCount(d, mip))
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
        fail(ErrorCode::Unsupported, "copyBufferToTexture into " + inQuotes(d.name()) +
                                         ": only single-sampled colour textures can be filled from buffers");
    const uint64_t bytes = levelBytes(d.desc(), mip);
    if (srcOffset > s.desc().size || bytes > s.desc().size - srcOffset)
        fail(ErrorCode::InvalidArgument, "copyBufferToTexture needs " + std::to_string(bytes) +
                                             " bytes from buffer " + inQuotes(s.name()) + " at offset " +
                                             std::to_string(srcOffset));
    orderTransfer(s, d);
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
        fail(ErrorCode::Unsupported, "copyTextureToBuffer from " + inQuotes(s.name()) +
                                         ": only single-sampled colour textures can be copied to buffers");
    const uint64_t bytes = levelBytes(s.desc(), mip);
    if (dstOffset > d.desc().size || bytes > d.desc().size - dstOffset)
        fail(ErrorCode::InvalidArgument, "copyTextureToBuffer needs " + std::to_string(bytes) +
                                             " bytes in buffer " + inQuotes(d.name()) + " at offset " +
                                             std::to_string(dstOffset));
    orderTransfer(s, d);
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
        fail(ErrorCode::InvalidArgument, "copyTexture from " + inQuotes(s.name()) + " to " +
                                             inQuotes(d.name()) +
                                             ": formats, sample counts and level sizes must match");
    if (&s == &d && srcMip == dstMip && srcLayer == dstLayer)
        fail(ErrorCode::InvalidArgument,
             "copyTexture of " + inQuotes(s.name()) + " onto the same level and layer");
    orderTransfer(s, d);
    object_->copyTexture(s, srcMip, srcLayer, d, dstMip, dstLayer);
}

void CommandList::generateMips(Texture& texture) {
    requireOutsidePass("generateMips");
    detail::TextureObject& t = texture.object();
    requireSameDevice(t);
    if (t.desc().samples > 1 || isDepthFormat(t.desc().format))
        fail(ErrorCode::Unsupported,
             "generateMips on " + inQuotes(t.name()) + ": needs a single-sampled colour texture");
    if (t.desc().mipLevels == 1) return;
    orderTransfer(t, t);
    object_->generateMips(t);
}

void CommandList::fillBuffer(Buffer& buffer, uint64_t offset, uint64_t size, uint32_t value) {
    requireOutsidePass("fillBuffer");
    detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (offset > b.desc().size)
        fail(ErrorCode::InvalidArgument,
             "fillBuffer: offset " + std::to_string(offset) + " is beyond buffer " + inQuotes(b.name()));
    if (size == Buffer::kWholeSize) size = (b.desc().size - offset) & ~uint64_t(3);
    if (offset % 4 || size % 4 || size == 0)
        fail(ErrorCode::InvalidArgument, "fillBuffer of buffer " + inQuotes(b.name()) +
                                             ": offset and size must be multiples of 4, and size not 0");
    if (size > b.desc().size - offset)
        fail(ErrorCode::InvalidArgument,
             "fillBuffer of " + std::to_string(size) + " bytes overruns buffer " + inQuotes(b.name()));
    const detail::ResourceUse use{b.serial(), detail::Stages::Transfer, detail::Accesses::TransferWrite};
    orderAccesses(&use, 1, false);
    object_->fillBuffer(b, offset, size, value);
}

void CommandList::clearTexture(Texture& texture, const std::array<float, 4>& value, uint32_t mip,
                               uint32_t layer) {
    requireOutsidePass("clearTexture");
    detail::TextureObject& t = texture.object();
    requireSameDevice(t);
    checkCopyable(t.desc(), mip, layer, "clearTexture");
    if (t.desc().type == TextureType::Texture3D && layer != 0)
        fail(ErrorCode::InvalidArgument, "clearTexture of 3D texture " + inQuotes(t.name()) + " at slice " +
                                             std::to_string(layer) +
                                             ": a 3D level is cleared whole; give layer 0");
    if (t.desc().samples > 1)
        fail(ErrorCode::Unsupported, "clearTexture of " + inQuotes(t.name()) +
                                         ": multisampled textures are cleared by render passes");
    if (formatInfo(t.desc().format).isInteger) requireIntegerClear(value, texture, nullptr);
    orderTransfer(t, t);
    object_->clearTexture(t, value, mip, layer);
}

void CommandList::orderTransfer(const detail::Object& src, const detail::Object& dst) {
    const detail::ResourceUse uses[] = {
        {src.serial(), detail::Stages::Transfer, detail::Accesses::TransferRead},
        {dst.serial(), detail::Stages::Transfer, detail::Accesses::TransferWrite}};
    orderAccesses(uses, 2, false);
}

} // namespace facet
