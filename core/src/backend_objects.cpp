#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "facet/log.hpp"

#include <string>

namespace facet::detail {

Object::Object(DeviceBackend& device, ObjectKind kind, std::string name)
    : device_(&device), kind_(kind), name_(std::move(name)) {
    if (name_.empty()) name_ = std::string("unnamed ") + toString(kind);
    device.track(*this);
}

Object::~Object() {
    if (device_) device_->untrack(*this);
}

DeviceBackend& Object::device() const {
    if (!device_)
        fail(ErrorCode::InvalidUsage,
             std::string(toString(kind_)) + " '" + name_ + "' is used after its device was destroyed");
    return *device_;
}

void Object::releaseOnce() noexcept {
    if (released_) return;
    released_ = true;
    releaseApiObject();
}

BufferObject::BufferObject(DeviceBackend& device, BufferDesc desc)
    : Object(device, ObjectKind::Buffer, desc.name), desc_(std::move(desc)) {}

TextureObject::TextureObject(DeviceBackend& device, TextureDesc desc)
    : Object(device, ObjectKind::Texture, desc.name), desc_(std::move(desc)) {}

SamplerObject::SamplerObject(DeviceBackend& device, SamplerDesc desc)
    : Object(device, ObjectKind::Sampler, desc.name), desc_(std::move(desc)) {}

ShaderObject::ShaderObject(DeviceBackend& device, const CompiledShader& compiled)
    : Object(device, ObjectKind::Shader, compiled.name), reflection_(compiled.reflection) {}

const char* toString(BindingKind kind) {
    switch (kind) {
    case BindingKind::UniformBuffer:
        return "uniform buffer";
    case BindingKind::Texture:
        return "sampled texture";
    case BindingKind::StorageBuffer:
        return "storage buffer";
    case BindingKind::StorageTexture:
        return "storage texture";
    case BindingKind::Count:
        break;
    }
    return "resource";
}

namespace {

Stages stagesOf(ShaderStageBits stages) {
    Stages s = Stages::None;
    if (hasAny(stages, ShaderStageBits::Vertex)) s |= Stages::VertexShader;
    if (hasAny(stages, ShaderStageBits::Fragment)) s |= Stages::FragmentShader;
    if (hasAny(stages, ShaderStageBits::Compute)) s |= Stages::ComputeShader;
    return s;
}

Accesses storageAccess(bool readable, bool writable) {
    return (readable ? Accesses::StorageRead : Accesses::None) |
           (writable ? Accesses::StorageWrite : Accesses::None);
}

} // namespace

PipelineBindings::PipelineBindings(const ShaderReflection& reflection) {
    auto add = [&](uint32_t set, uint32_t binding, BindingKind kind, ShaderStageBits stages,
                   Accesses access) {
        required_[set] |= 1ull << binding;
        requiredByKind_[static_cast<size_t>(kind)][set] |= 1ull << binding;
        uses_.push_back({set, binding, kind, stagesOf(stages), access});
        writesStorage_ = writesStorage_ || any(access, Accesses::StorageWrite);
    };
    for (const UniformBlock& b : reflection.uniformBlocks)
        add(b.set, b.binding, BindingKind::UniformBuffer, b.stages, Accesses::UniformRead);
    for (const SampledImage& i : reflection.sampledImages)
        add(i.set, i.binding, BindingKind::Texture, i.stages, Accesses::SampledRead);
    for (const StorageBlock& b : reflection.storageBlocks)
        add(b.set, b.binding, BindingKind::StorageBuffer, b.stages, storageAccess(b.readable, b.writable));
    for (const StorageImage& i : reflection.storageImages)
        add(i.set, i.binding, BindingKind::StorageTexture, i.stages, storageAccess(i.readable, i.writable));
}

PipelineObject::PipelineObject(DeviceBackend& device, const GraphicsPipelineDesc& desc)
    : Object(device, ObjectKind::Pipeline, desc.name), shader_(*desc.shader), desc_(desc),
      bindings_(shader_.reflection()) {
    desc_.shader = &shader_;
    for (const VertexAttribute& attribute : desc_.vertexLayout.attributes)
        requiredVertexSlots_ |= 1u << attribute.bufferSlot;
}

ComputePipelineObject::ComputePipelineObject(DeviceBackend& device, const ComputePipelineDesc& desc)
    : Object(device, ObjectKind::Pipeline, desc.name), shader_(*desc.shader), desc_(desc),
      bindings_(shader_.reflection()) {
    desc_.shader = &shader_;
}

GpuTimerObject::GpuTimerObject(DeviceBackend& device, const std::string& name)
    : Object(device, ObjectKind::GpuTimer, name) {}

CommandListObject::CommandListObject(DeviceBackend& device, const std::string& name)
    : Object(device, ObjectKind::CommandList, name) {}

DeviceBackend::~DeviceBackend() = default;

void DeviceBackend::track(Object& object) {
    live_.insert(&object);
    object.serial_ = nextSerial_++;
    liveSerials_.insert(object.serial_);
    ++stats_.live[static_cast<size_t>(object.kind())];
}

void DeviceBackend::untrack(Object& object) noexcept {
    if (!live_.erase(&object)) return;
    liveSerials_.erase(object.serial_);
    ++destructions_;
    --stats_.live[static_cast<size_t>(object.kind())];
}

DeviceStats DeviceBackend::stats() const {
    return stats_;
}

void DeviceBackend::countValidationMessage(bool isError) noexcept {
    ++(isError ? stats_.validationErrors : stats_.validationWarnings);
}

void DeviceBackend::releaseLiveObjects() noexcept {
    if (live_.empty()) return;
    std::string report = "device destroyed while " + std::to_string(live_.size()) + " object(s) are alive:";
    for (Object* object : live_) {
        report += std::string("\n  ") + toString(object->kind()) + " '" + object->name() + "'";
        object->releaseOnce();
        object->device_ = nullptr;
    }
    log(LogLevel::Warning, report);
    live_.clear();
    stats_.live = {};
}

} // namespace facet::detail
