// The interface every backend implements. Applications never include this; backends include nothing else of
// Facet's. Objects register with their device so that it can count them, report leaks by name and release
// what outlives it.
#pragma once

#include "facet/command_list.hpp"
#include "facet/device.hpp"

#include <array>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <vector>

namespace facet::detail {

class DeviceBackend;

class Object {
public:
    Object(DeviceBackend& device, ObjectKind kind, std::string name);
    virtual ~Object();
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    const std::string& name() const noexcept { return name_; }
    ObjectKind kind() const noexcept { return kind_; }
    bool deviceAlive() const noexcept { return device_ != nullptr; }
    // Unique among every object its device ever made: a later object at the same address has another.
    uint64_t serial() const noexcept { return serial_; }
    // Throws Error(InvalidUsage) when the device was destroyed before this object.
    DeviceBackend& device() const;

protected:
    // Frees the graphics-API object. Called once: by the subclass destructor, or by a device dying first.
    virtual void releaseApiObject() noexcept = 0;
    // Subclass destructors call this; it releases unless the device already did.
    void releaseOnce() noexcept;

private:
    friend class DeviceBackend;
    DeviceBackend* device_;
    uint64_t serial_ = 0;
    ObjectKind kind_;
    bool released_ = false;
    std::string name_;
};

class BufferObject : public Object {
public:
    BufferObject(DeviceBackend& device, BufferDesc desc);
    const BufferDesc& desc() const noexcept { return desc_; }
    virtual void upload(uint64_t offset, const void* data, uint64_t size) = 0;
    virtual void read(uint64_t offset, void* out, uint64_t size) const = 0;

private:
    BufferDesc desc_;
};

class TextureObject : public Object {
public:
    TextureObject(DeviceBackend& device, TextureDesc desc);
    const TextureDesc& desc() const noexcept { return desc_; }
    virtual void upload(uint32_t mip, uint32_t layer, const void* data, uint64_t size) = 0;
    virtual TextureData read(uint32_t mip, uint32_t layer) const = 0;

private:
    TextureDesc desc_;
};

class SamplerObject : public Object {
public:
    SamplerObject(DeviceBackend& device, SamplerDesc desc);
    const SamplerDesc& desc() const noexcept { return desc_; }

private:
    SamplerDesc desc_;
};

class ShaderObject : public Object {
public:
    ShaderObject(DeviceBackend& device, const CompiledShader& compiled);
    const ShaderReflection& reflection() const noexcept { return reflection_; }

private:
    ShaderReflection reflection_;
};

// An integer colour format's clear value (ColorAttachment::clearColor, clearTexture) as the integers the
// backends clear to: the format's channels, which CommandList has checked are whole numbers in
// [0, kMaxIntegerClear]; the others, unchecked, are 0.
inline std::array<uint32_t, 4> integerClear(const std::array<float, 4>& value, Format format) {
    std::array<uint32_t, 4> integers{};
    for (uint32_t c = 0; c < formatInfo(format).channels; ++c) integers[c] = static_cast<uint32_t>(value[c]);
    return integers;
}

// The kinds of resource a (set, binding) can hold.
enum class BindingKind : uint8_t { UniformBuffer, Texture, StorageBuffer, StorageTexture, Count };
inline constexpr size_t kBindingKinds = static_cast<size_t>(BindingKind::Count);
const char* toString(BindingKind kind);
// Bit per binding, per set: one mask array for all kinds, or one per kind.
using BindingMask = std::array<uint64_t, kMaxBindingSets>;
using BindingMasksByKind = std::array<BindingMask, kBindingKinds>;

// Pipeline stages and memory accesses, as the hazard tracking between commands names them; each backend
// translates them (Vulkan: synchronization2 stage and access flags; OpenGL: glMemoryBarrier bits).
enum class Stages : uint32_t {
    None = 0,
    DrawIndirect = 1u << 0,
    VertexInput = 1u << 1,
    VertexShader = 1u << 2,
    FragmentShader = 1u << 3,
    ComputeShader = 1u << 4,
    Transfer = 1u << 5,
    Attachments = 1u << 6, // colour and depth/stencil attachment reads and writes
};
enum class Accesses : uint32_t {
    None = 0,
    IndirectRead = 1u << 0,
    IndexRead = 1u << 1,
    VertexRead = 1u << 2,
    UniformRead = 1u << 3,
    SampledRead = 1u << 4,
    StorageRead = 1u << 5,
    StorageWrite = 1u << 6,
    TransferRead = 1u << 7,
    TransferWrite = 1u << 8,
    AttachmentRead = 1u << 9,
    AttachmentWrite = 1u << 10,
};
template <class Bits>
requires(std::is_same_v<Bits, Stages> || std::is_same_v<Bits, Accesses>) constexpr Bits operator|(Bits a,
                                                                                                  Bits b) {
    return static_cast<Bits>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
template <class Bits>
requires(std::is_same_v<Bits, Stages> || std::is_same_v<Bits, Accesses>) constexpr Bits& operator|=(Bits& a,
                                                                                                    Bits b) {
    return a = a | b;
}
template <class Bits>
requires(std::is_same_v<Bits, Stages> || std::is_same_v<Bits, Accesses>) constexpr bool any(Bits set,
                                                                                            Bits bits) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(bits)) != 0;
}
template <class Bits>
requires(std::is_same_v<Bits, Stages> || std::is_same_v<Bits, Accesses>) constexpr bool covers(Bits set,
                                                                                               Bits bits) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(bits)) == static_cast<uint32_t>(bits);
}
inline constexpr Accesses kWriteAccesses =
    Accesses::StorageWrite | Accesses::TransferWrite | Accesses::AttachmentWrite;

// A memory dependency: the src accesses in the src stages of earlier commands happen before, and are visible
// to, the dst accesses in the dst stages of later ones. srcAccess None is an execution dependency only.
struct Barrier {
    Stages srcStages = Stages::None;
    Accesses srcAccess = Accesses::None;
    Stages dstStages = Stages::None;
    Accesses dstAccess = Accesses::None;
};

// One resource a shader stage set touches: what a pipeline needs bound, and how it uses it.
struct BindingUse {
    uint32_t set = 0;
    uint32_t binding = 0;
    BindingKind kind = BindingKind::UniformBuffer;
    Stages stages = Stages::None;
    Accesses access = Accesses::None;
};

// What a pipeline's shader binds: every (set, binding) it reads or writes, by kind.
class PipelineBindings {
public:
    explicit PipelineBindings(const ShaderReflection& reflection);
    // Bit per (set, binding) of every resource the shader uses: what must be bound before a draw or dispatch.
    const BindingMask& required() const noexcept { return required_; }
    const BindingMasksByKind& requiredByKind() const noexcept { return requiredByKind_; }
    const std::vector<BindingUse>& uses() const noexcept { return uses_; }
    bool writesStorage() const noexcept { return writesStorage_; }

private:
    BindingMask required_{};
    BindingMasksByKind requiredByKind_{};
    std::vector<BindingUse> uses_;
    bool writesStorage_ = false;
};

class PipelineObject : public Object {
public:
    PipelineObject(DeviceBackend& device, const GraphicsPipelineDesc& desc);
    const GraphicsPipelineDesc& desc() const noexcept { return desc_; }
    const ShaderReflection& reflection() const noexcept { return shader_.reflection(); }
    const Shader& shader() const noexcept { return shader_; }
    const PipelineBindings& bindings() const noexcept { return bindings_; }
    uint32_t requiredVertexSlots() const noexcept { return requiredVertexSlots_; }

private:
    Shader shader_; // keeps the shader alive for as long as the pipeline
    GraphicsPipelineDesc desc_;
    PipelineBindings bindings_;
    uint32_t requiredVertexSlots_ = 0;
};

class ComputePipelineObject : public Object {
public:
    ComputePipelineObject(DeviceBackend& device, const ComputePipelineDesc& desc);
    const ComputePipelineDesc& desc() const noexcept { return desc_; }
    const ShaderReflection& reflection() const noexcept { return shader_.reflection(); }
    const Shader& shader() const noexcept { return shader_; }
    const PipelineBindings& bindings() const noexcept { return bindings_; }

private:
    Shader shader_;
    ComputePipelineDesc desc_;
    PipelineBindings bindings_;
};

// drawIndirect and drawIndexedIndirect, with or without a count read from a buffer.
struct IndirectDraw {
    const BufferObject* arguments = nullptr;
    uint64_t offset = 0;
    const BufferObject* count = nullptr; // null: drawCount draws
    uint64_t countOffset = 0;
    uint32_t drawCount = 1; // with a count buffer: the most draws it may ask for
    uint32_t stride = 0;
    bool indexed = false;
};

class GpuTimerObject : public Object {
public:
    GpuTimerObject(DeviceBackend& device, const std::string& name);
    virtual double elapsedMilliseconds() const = 0;
};

// Receives commands already checked by facet::CommandList.
class CommandListObject : public Object {
public:
    CommandListObject(DeviceBackend& device, const std::string& name);
    // The API calls made for the binds received since creation or the last reset; the backend counts them.
    BindCounts issued;

#define FACET_COMMAND(name, parameters) virtual void name parameters = 0;
#include "facet/detail/commands.inc"
};

class DeviceBackend {
public:
    virtual ~DeviceBackend();

    virtual Backend backend() const = 0;
    virtual const Capabilities& capabilities() const = 0;

    virtual std::unique_ptr<BufferObject> createBuffer(const BufferDesc& desc, const void* initialData) = 0;
    virtual std::unique_ptr<BufferObject> cloneBuffer(const BufferObject& source) = 0;
    virtual std::unique_ptr<TextureObject> createTexture(const TextureDesc& desc) = 0;
    virtual std::unique_ptr<TextureObject> cloneTexture(const TextureObject& source) = 0;
    virtual std::shared_ptr<const SamplerObject> createSampler(const SamplerDesc& desc) = 0;
    virtual std::shared_ptr<const ShaderObject> createShader(const CompiledShader& compiled) = 0;
    virtual std::shared_ptr<const PipelineObject> createPipeline(const GraphicsPipelineDesc& desc) = 0;
    virtual std::shared_ptr<const ComputePipelineObject>
    createComputePipeline(const ComputePipelineDesc& desc) = 0;
    virtual std::unique_ptr<CommandListObject> createCommandList(const std::string& name) = 0;
    virtual std::unique_ptr<GpuTimerObject> createGpuTimer(const std::string& name) = 0;

    virtual void submit(CommandListObject& commands) = 0;
    virtual void waitIdle() = 0;

    virtual bool hasSwapchain() const = 0;
    virtual Texture& acquireSwapchainTexture() = 0;
    virtual void present() = 0;

    DeviceStats stats() const;
    // Backends report each validation or debug message here after logging it.
    void countValidationMessage(bool isError) noexcept;
    // Every transfer of application data from the host into a GPU resource, backend-internal ones included.
    void countUpload(uint64_t bytes) noexcept { stats_.bytesUploaded += bytes; }
    void countProgramBinaryLoad() noexcept { ++stats_.programBinaryLoads; }
    bool isLive(uint64_t serial) const { return liveSerials_.count(serial) != 0; }
    // How many objects were destroyed so far: while it stays the same, whatever was alive still is.
    uint64_t destructions() const noexcept { return destructions_; }

protected:
    // The derived destructor calls this first, while the API is still usable: it reports and releases every
    // object still alive, and detaches its handles from the dying device.
    void releaseLiveObjects() noexcept;

private:
    friend class Object;
    void track(Object& object);
    void untrack(Object& object) noexcept;

    std::unordered_set<Object*> live_;
    std::unordered_set<uint64_t> liveSerials_;
    uint64_t nextSerial_ = 1;
    uint64_t destructions_ = 0;
    DeviceStats stats_;
};

// `desc` with its unset choices resolved (validation: $FACET_VALIDATION, else on in debug builds).
// Device::create, defined where the backends are built (backends/registry.cpp), resolves them before making
// the backend.
DeviceDesc resolveDeviceDesc(const DeviceDesc& desc);

} // namespace facet::detail
