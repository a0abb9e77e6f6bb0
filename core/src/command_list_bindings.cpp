// CommandList: binding resources by name and by (set, binding), and push constants.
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

const ShaderReflection& CommandList::boundReflection(const char* what, std::string_view& pipelineName) const {
    requireRecording(what);
    if (inPass_) {
        const detail::PipelineObject& p = boundPipeline(what);
        pipelineName = p.name();
        return p.reflection();
    }
    if (!computePipeline_)
        fail(ErrorCode::InvalidUsage,
             std::string(what) + " outside a render pass without a bound compute pipeline");
    requirePipelineAlive(what, computePipelineSerial_, "compute pipeline");
    pipelineName = computePipeline_->name();
    return computePipeline_->reflection();
}

namespace {

// A by-name bind of one kind at a name the shader gives another kind names both.
template <class Found>
const Found& requireNamed(const Found* found, const ShaderReflection& r, std::string_view name,
                          std::string_view pipeline, const char* kind) {
    if (found) return *found;
    std::string other;
    if (r.findUniformBlock(name)) other = "a uniform block";
    if (r.findStorageBlock(name)) other = "a storage block";
    if (r.findSampledImage(name)) other = "a sampled texture";
    if (r.findStorageImage(name)) other = "a storage image";
    fail(ErrorCode::InvalidArgument,
         "pipeline " + inQuotes(pipeline) + " has no " + kind + " named '" + std::string(name) + "'" +
             (other.empty() ? "" : " ('" + std::string(name) + "' is " + other + ")"));
}

} // namespace

// What a bind by name found in the pipeline's reflection, so that its range is checked against the block.
// Names only: binds come once per draw, and the message is built only when the range falls short.
struct CommandList::DeclaredBlock {
    std::string_view name;
    uint32_t size = 0;
    bool runtimeArray = false; // size is the part before a storage block's runtime-sized array
    std::string_view pipeline;
};

void CommandList::bindUniformBuffer(std::string_view name, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    std::string_view pipeline;
    const ShaderReflection& r = boundReflection("bindUniformBuffer", pipeline);
    const UniformBlock& block = requireNamed(r.findUniformBlock(name), r, name, pipeline, "uniform block");
    const DeclaredBlock declared{block.name, block.size, false, pipeline};
    bindBuffer(detail::BindingKind::UniformBuffer, block.set, block.binding, buffer, offset, size, &declared);
}

void CommandList::bindUniformBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    bindBuffer(detail::BindingKind::UniformBuffer, set, binding, buffer, offset, size, nullptr);
}

void CommandList::bindStorageBuffer(std::string_view name, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    std::string_view pipeline;
    const ShaderReflection& r = boundReflection("bindStorageBuffer", pipeline);
    const StorageBlock& block = requireNamed(r.findStorageBlock(name), r, name, pipeline, "storage block");
    const DeclaredBlock declared{block.name, block.size, block.runtimeArrayStride != 0, pipeline};
    bindBuffer(detail::BindingKind::StorageBuffer, block.set, block.binding, buffer, offset, size, &declared);
}

void CommandList::bindStorageBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset,
                                    uint64_t size) {
    bindBuffer(detail::BindingKind::StorageBuffer, set, binding, buffer, offset, size, nullptr);
}

void CommandList::bindBuffer(detail::BindingKind kind, uint32_t set, uint32_t binding, const Buffer& buffer,
                             uint64_t offset, uint64_t size, const DeclaredBlock* declared) {
    const bool uniform = kind == detail::BindingKind::UniformBuffer;
    const char* what = uniform ? "bindUniformBuffer" : "bindStorageBuffer";
    const char* adjective = uniform ? "uniform" : "storage";
    requireRecording(what);
    const detail::BufferObject& b = buffer.object();
    requireSameDevice(b);
    if (!hasAny(b.desc().usage, uniform ? BufferUsage::Uniform : BufferUsage::Storage))
        fail(ErrorCode::InvalidUsage, "buffer " + inQuotes(b.name()) + " bound as a " + adjective +
                                          " buffer lacks BufferUsage::" + (uniform ? "Uniform" : "Storage"));
    const Limits& limits = b.device().capabilities().limits;
    if (offset % (uniform ? limits.uniformBufferOffsetAlignment : limits.storageBufferOffsetAlignment))
        fail(ErrorCode::InvalidArgument, std::string(adjective) + " buffer " + inQuotes(b.name()) +
                                             ": offset " + std::to_string(offset) + " is not a multiple of " +
                                             std::to_string(uniform ? limits.uniformBufferOffsetAlignment
                                                                    : limits.storageBufferOffsetAlignment));
    if (offset >= b.desc().size)
        fail(ErrorCode::InvalidArgument,
             std::string(adjective) + " buffer offset is beyond buffer " + inQuotes(b.name()));
    const uint64_t maxRange = uniform ? limits.maxUniformBufferRange : limits.maxStorageBufferRange;
    if (size == 0) size = std::min(b.desc().size - offset, maxRange);
    if (size > b.desc().size - offset)
        fail(ErrorCode::InvalidArgument,
             std::string(adjective) + " buffer range overruns buffer " + inQuotes(b.name()));
    if (size > maxRange)
        fail(ErrorCode::Unsupported, std::string(adjective) + " buffer " + inQuotes(b.name()) +
                                         ": a range of " + std::to_string(size) +
                                         " bytes is more than the device binds (" + std::to_string(maxRange) +
                                         ")");
    if (declared && size < declared->size)
        fail(ErrorCode::InvalidArgument,
             std::string(what) + ": " + (declared->runtimeArray ? "the fixed part of " : "") + adjective +
                 " block " + inQuotes(declared->name) + " of pipeline " + inQuotes(declared->pipeline) +
                 " is " + std::to_string(declared->size) + " bytes, but buffer " + inQuotes(b.name()) +
                 " is bound with a range of " + std::to_string(size) + " bytes at offset " +
                 std::to_string(offset));
    markBound(set, binding, kind, b, size);
    if (uniform) {
        ++requested_.uniformBuffers;
        object_->bindUniformBuffer(set, binding, b, offset, size);
    } else {
        ++requested_.storageBuffers;
        object_->bindStorageBuffer(set, binding, b, offset, size);
    }
}

namespace {

ImageDimension dimensionOf(TextureType type) {
    switch (type) {
    case TextureType::Texture2D:
        return ImageDimension::Texture2D;
    case TextureType::Texture2DArray:
        return ImageDimension::Texture2DArray;
    case TextureType::Cube:
        return ImageDimension::Cube;
    case TextureType::CubeArray:
        return ImageDimension::CubeArray;
    case TextureType::Texture3D:
        return ImageDimension::Texture3D;
    }
    return ImageDimension::Texture2D;
}

// A texture bound by name must have the shape the shader declares.
void requireDimension(const Texture& texture, ImageDimension declared, const std::string& variable,
                      std::string_view pipeline) {
    if (!texture.valid() || dimensionOf(texture.desc().type) == declared) return;
    fail(ErrorCode::InvalidArgument,
         "texture " + inQuotes(texture.desc().name) + " is a " + toString(texture.desc().type) +
             " but pipeline " + inQuotes(pipeline) + " declares '" + variable + "' as " + toString(declared));
}

} // namespace

void CommandList::bindTexture(std::string_view name, const Texture& texture, const Sampler& sampler) {
    std::string_view pipeline;
    const ShaderReflection& r = boundReflection("bindTexture", pipeline);
    const SampledImage& image = requireNamed(r.findSampledImage(name), r, name, pipeline, "texture");
    requireDimension(texture, image.dimension, image.name, pipeline);
    if (sampler.valid() && image.depthCompare != sampler.desc().compare.has_value())
        fail(ErrorCode::InvalidArgument,
             "sampler " + inQuotes(sampler.desc().name) + " bound to '" + image.name + "' of pipeline " +
                 inQuotes(pipeline) +
                 (image.depthCompare
                      ? ": the shader declares a shadow sampler, which needs SamplerDesc::compare"
                      : ": a comparison sampler needs a shadow sampler in the shader"));
    bindTexture(image.set, image.binding, texture, sampler);
}

void CommandList::bindTexture(uint32_t set, uint32_t binding, const Texture& texture,
                              const Sampler& sampler) {
    requireRecording("bindTexture");
    const detail::TextureObject& t = texture.object();
    const detail::SamplerObject& s = sampler.object();
    requireSameDevice(t);
    requireSameDevice(s);
    if (!hasAny(t.desc().usage, TextureUsage::Sampled))
        fail(ErrorCode::InvalidUsage,
             "texture " + inQuotes(t.name()) + " is bound for sampling but lacks TextureUsage::Sampled");
    if (s.desc().compare && !isDepthFormat(t.desc().format))
        fail(ErrorCode::InvalidArgument, "comparison sampler " + inQuotes(s.name()) + " bound with texture " +
                                             inQuotes(t.name()) + " of the colour format " +
                                             std::string(toString(t.desc().format)) +
                                             "; comparisons need a depth format");
    const SamplerDesc& filter = s.desc();
    const bool linear = filter.minFilter == Filter::Linear || filter.magFilter == Filter::Linear ||
                        filter.mipFilter == MipFilter::Linear;
    if (linear && !filter.compare && !t.device().capabilities().format(t.desc().format).linearFilter)
        fail(ErrorCode::Unsupported, "texture " + inQuotes(t.name()) + " (" +
                                         std::string(toString(t.desc().format)) +
                                         ") cannot be filtered linearly on this device "
                                         "(FormatCapabilities::linearFilter), but sampler " +
                                         inQuotes(s.name()) +
                                         " filters linearly; give it Filter::Nearest and MipFilter::Nearest "
                                         "or None");
    markBound(set, binding, detail::BindingKind::Texture, t, 0, &s);
    ++requested_.textures;
    object_->bindTexture(set, binding, t, s);
}

void CommandList::bindStorageTexture(std::string_view name, const Texture& texture, uint32_t mip) {
    std::string_view pipeline;
    const ShaderReflection& r = boundReflection("bindStorageTexture", pipeline);
    const StorageImage& image = requireNamed(r.findStorageImage(name), r, name, pipeline, "storage image");
    requireDimension(texture, image.dimension, image.name, pipeline);
    if (texture.valid() && texture.format() != image.format)
        fail(ErrorCode::InvalidArgument, "storage texture " + inQuotes(texture.desc().name) + " is " +
                                             std::string(toString(texture.format())) + " but pipeline " +
                                             inQuotes(pipeline) + " declares '" + image.name + "' as " +
                                             std::string(toString(image.format)));
    bindStorageTexture(image.set, image.binding, texture, mip);
}

void CommandList::bindStorageTexture(uint32_t set, uint32_t binding, const Texture& texture, uint32_t mip) {
    requireRecording("bindStorageTexture");
    const detail::TextureObject& t = texture.object();
    requireSameDevice(t);
    if (!hasAny(t.desc().usage, TextureUsage::Storage))
        fail(ErrorCode::InvalidUsage, "texture " + inQuotes(t.name()) +
                                          " is bound as a storage texture but lacks TextureUsage::Storage");
    if (mip >= t.desc().mipLevels)
        fail(ErrorCode::InvalidArgument,
             "bindStorageTexture: texture " + inQuotes(t.name()) + " has no mip " + std::to_string(mip));
    markBound(set, binding, detail::BindingKind::StorageTexture, t, mip);
    ++requested_.storageTextures;
    object_->bindStorageTexture(set, binding, t, mip);
}

void CommandList::pushConstants(const void* data, uint32_t size, uint32_t offset) {
    std::string_view pipeline;
    const auto& block = boundReflection("pushConstants", pipeline).pushConstants;
    if (!block)
        fail(ErrorCode::InvalidUsage, "pipeline " + inQuotes(pipeline) + " has no push-constant block");
    if (!data || offset + uint64_t(size) > block->size)
        fail(ErrorCode::InvalidArgument, "pushConstants of " + std::to_string(size) + " bytes at offset " +
                                             std::to_string(offset) + " overruns the " +
                                             std::to_string(block->size) + "-byte block of pipeline " +
                                             inQuotes(pipeline));
    object_->pushConstants(data, size, offset);
}

} // namespace facet
