#include "facet/resources.hpp"

#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"

namespace facet {
namespace {

[[noreturn]] void emptyHandle(const char* kind) {
    fail(ErrorCode::InvalidUsage,
         std::string("use of an empty ") + kind + " handle (default-constructed or moved-from)");
}

void checkSubresource(const TextureDesc& desc, uint32_t mip, uint32_t layer, const char* what) {
    if (mip >= desc.mipLevels || layer >= layerCount(desc, mip))
        fail(ErrorCode::InvalidArgument,
             std::string(what) + " of texture '" + desc.name + "': mip " + std::to_string(mip) + " layer " +
                 std::to_string(layer) + " is outside its " + std::to_string(desc.mipLevels) +
                 " mip(s) and " + std::to_string(mip < desc.mipLevels ? layerCount(desc, mip) : desc.layers) +
                 (desc.type == TextureType::Texture3D ? " slice(s) at that mip" : " layer(s)"));
}

} // namespace

// ---- Buffer

Buffer::Buffer() noexcept = default;
Buffer::Buffer(std::unique_ptr<detail::BufferObject> object) noexcept : object_(std::move(object)) {}
Buffer::~Buffer() = default;
Buffer::Buffer(Buffer&& other) noexcept = default;
Buffer& Buffer::operator=(Buffer&& other) noexcept = default;

Buffer::Buffer(const Buffer& other) {
    if (other.object_) object_ = other.object_->device().cloneBuffer(*other.object_);
}

Buffer& Buffer::operator=(const Buffer& other) {
    if (this != &other) {
        Buffer copy(other);
        *this = std::move(copy);
    }
    return *this;
}

detail::BufferObject& Buffer::object() const {
    if (!object_) emptyHandle("Buffer");
    return *object_;
}

const BufferDesc& Buffer::desc() const {
    return object().desc();
}

void Buffer::upload(const void* data, uint64_t size, uint64_t offset) {
    detail::BufferObject& buffer = object();
    buffer.device(); // a buffer whose device is gone cannot be written
    if (offset > buffer.desc().size || size > buffer.desc().size - offset)
        fail(ErrorCode::InvalidArgument, "upload of " + std::to_string(size) + " bytes at offset " +
                                             std::to_string(offset) + " overruns buffer '" + buffer.name() +
                                             "' of " + std::to_string(buffer.desc().size) + " bytes");
    if (size == 0) return;
    if (!data) fail(ErrorCode::InvalidArgument, "upload to buffer '" + buffer.name() + "' with null data");
    buffer.upload(offset, data, size);
    buffer.device().countUpload(size);
}

std::vector<std::byte> Buffer::read(uint64_t offset, uint64_t size) const {
    detail::BufferObject& buffer = object();
    buffer.device();
    const uint64_t total = buffer.desc().size;
    if (size == kWholeSize) size = offset <= total ? total - offset : 0;
    if (offset > total || size > total - offset)
        fail(ErrorCode::InvalidArgument, "read of " + std::to_string(size) + " bytes at offset " +
                                             std::to_string(offset) + " overruns buffer '" + buffer.name() +
                                             "' of " + std::to_string(total) + " bytes");
    std::vector<std::byte> bytes(size);
    if (size) buffer.read(offset, bytes.data(), size);
    return bytes;
}

// ---- Texture

Texture::Texture() noexcept = default;
Texture::Texture(std::unique_ptr<detail::TextureObject> object) noexcept : object_(std::move(object)) {}
Texture::~Texture() = default;
Texture::Texture(Texture&& other) noexcept = default;
Texture& Texture::operator=(Texture&& other) noexcept = default;

Texture::Texture(const Texture& other) {
    if (other.object_) object_ = other.object_->device().cloneTexture(*other.object_);
}

Texture& Texture::operator=(const Texture& other) {
    if (this != &other) {
        Texture copy(other);
        *this = std::move(copy);
    }
    return *this;
}

detail::TextureObject& Texture::object() const {
    if (!object_) emptyHandle("Texture");
    return *object_;
}

const TextureDesc& Texture::desc() const {
    return object().desc();
}

void Texture::upload(const void* data, uint64_t size, uint32_t mip, uint32_t layer) {
    detail::TextureObject& texture = object();
    texture.device();
    const TextureDesc& d = texture.desc();
    checkSubresource(d, mip, layer, "upload");
    if (d.samples > 1)
        fail(ErrorCode::InvalidUsage,
             "texture '" + d.name + "' is multisampled: render into it instead of uploading");
    if (d.format == Format::D24_UNORM_S8_UINT)
        fail(ErrorCode::Unsupported,
             "texture '" + d.name + "': uploads to D24_UNORM_S8_UINT are not supported");
    const uint64_t expected =
        uint64_t(mipExtent(d.width, mip)) * mipExtent(d.height, mip) * formatInfo(d.format).bytesPerTexel;
    if (size != expected || !data)
        fail(ErrorCode::InvalidArgument, "upload to texture '" + d.name + "' mip " + std::to_string(mip) +
                                             ": got " + std::to_string(size) + " bytes, a " +
                                             std::string(toString(d.format)) + " level of that size holds " +
                                             std::to_string(expected));
    texture.upload(mip, layer, data, size);
    texture.device().countUpload(size);
}

TextureData Texture::read(uint32_t mip, uint32_t layer) const {
    detail::TextureObject& texture = object();
    texture.device();
    const TextureDesc& d = texture.desc();
    checkSubresource(d, mip, layer, "read");
    if (d.samples > 1)
        fail(ErrorCode::InvalidUsage,
             "texture '" + d.name + "' is multisampled: resolve it into a single-sampled texture to read it");
    return texture.read(mip, layer);
}

// ---- Immutable objects: copies share them

Sampler::Sampler() noexcept = default;
Sampler::Sampler(std::shared_ptr<const detail::SamplerObject> object) noexcept : object_(std::move(object)) {}
const detail::SamplerObject& Sampler::object() const {
    if (!object_) emptyHandle("Sampler");
    return *object_;
}
const SamplerDesc& Sampler::desc() const {
    return object().desc();
}

Shader::Shader() noexcept = default;
Shader::Shader(std::shared_ptr<const detail::ShaderObject> object) noexcept : object_(std::move(object)) {}
const detail::ShaderObject& Shader::object() const {
    if (!object_) emptyHandle("Shader");
    return *object_;
}
const ShaderReflection& Shader::reflection() const {
    return object().reflection();
}
const std::string& Shader::name() const {
    return object().name();
}

GraphicsPipeline::GraphicsPipeline() noexcept = default;
GraphicsPipeline::GraphicsPipeline(std::shared_ptr<const detail::PipelineObject> object) noexcept
    : object_(std::move(object)) {}
const detail::PipelineObject& GraphicsPipeline::object() const {
    if (!object_) emptyHandle("GraphicsPipeline");
    return *object_;
}
const ShaderReflection& GraphicsPipeline::reflection() const {
    return object().reflection();
}
const std::string& GraphicsPipeline::name() const {
    return object().name();
}

ComputePipeline::ComputePipeline() noexcept = default;
ComputePipeline::ComputePipeline(std::shared_ptr<const detail::ComputePipelineObject> object) noexcept
    : object_(std::move(object)) {}
const detail::ComputePipelineObject& ComputePipeline::object() const {
    if (!object_) emptyHandle("ComputePipeline");
    return *object_;
}
const ShaderReflection& ComputePipeline::reflection() const {
    return object().reflection();
}
const std::string& ComputePipeline::name() const {
    return object().name();
}

// ---- GpuTimer

GpuTimer::GpuTimer() noexcept = default;
GpuTimer::GpuTimer(std::unique_ptr<detail::GpuTimerObject> object) noexcept : object_(std::move(object)) {}
GpuTimer::~GpuTimer() = default;
GpuTimer::GpuTimer(GpuTimer&&) noexcept = default;
GpuTimer& GpuTimer::operator=(GpuTimer&&) noexcept = default;
detail::GpuTimerObject& GpuTimer::object() const {
    if (!object_) emptyHandle("GpuTimer");
    return *object_;
}
double GpuTimer::elapsedMilliseconds() const {
    object().device();
    return object().elapsedMilliseconds();
}

} // namespace facet
