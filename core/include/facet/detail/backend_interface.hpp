// The interface every backend implements. Applications never include this; backends include nothing else of
// Facet's. Objects register with their device so that it can count them, report leaks by name and release
// what outlives it.
#pragma once

#include "facet/command_list.hpp"
#include "facet/device.hpp"

#include <array>
#include <memory>
#include <string>
#include <unordered_set>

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

class PipelineObject : public Object {
public:
    PipelineObject(DeviceBackend& device, const GraphicsPipelineDesc& desc);
    const GraphicsPipelineDesc& desc() const noexcept { return desc_; }
    const ShaderReflection& reflection() const noexcept { return shader_.reflection(); }
    const Shader& shader() const noexcept { return shader_; }
    // Bit per (set, binding) of every resource the shader reads: what must be bound before a draw.
    const std::array<uint64_t, 4>& requiredResources() const noexcept { return requiredResources_; }
    uint32_t requiredVertexSlots() const noexcept { return requiredVertexSlots_; }

private:
    Shader shader_; // keeps the shader alive for as long as the pipeline
    GraphicsPipelineDesc desc_;
    std::array<uint64_t, 4> requiredResources_{};
    uint32_t requiredVertexSlots_ = 0;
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

    virtual void reset() = 0;
    virtual void beginRenderPass(const RenderPassDesc& pass) = 0;
    virtual void endRenderPass() = 0;
    virtual void setViewport(const Viewport& viewport) = 0;
    virtual void setScissor(const Rect& scissor) = 0;
    virtual void bindPipeline(const PipelineObject& pipeline) = 0;
    virtual void bindVertexBuffer(uint32_t slot, const BufferObject& buffer, uint64_t offset) = 0;
    virtual void bindIndexBuffer(const BufferObject& buffer, IndexType type, uint64_t offset) = 0;
    virtual void bindUniformBuffer(uint32_t set, uint32_t binding, const BufferObject& buffer,
                                   uint64_t offset, uint64_t size) = 0;
    virtual void bindTexture(uint32_t set, uint32_t binding, const TextureObject& texture,
                             const SamplerObject& sampler) = 0;
    virtual void pushConstants(const void* data, uint32_t size, uint32_t offset) = 0;
    virtual void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                      uint32_t firstInstance) = 0;
    virtual void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                             int32_t vertexOffset, uint32_t firstInstance) = 0;
    virtual void copyBuffer(const BufferObject& src, uint64_t srcOffset, BufferObject& dst,
                            uint64_t dstOffset, uint64_t size) = 0;
    virtual void copyBufferToTexture(const BufferObject& src, uint64_t srcOffset, TextureObject& dst,
                                     uint32_t mip, uint32_t layer) = 0;
    virtual void copyTextureToBuffer(const TextureObject& src, uint32_t mip, uint32_t layer,
                                     BufferObject& dst, uint64_t dstOffset) = 0;
    virtual void copyTexture(const TextureObject& src, uint32_t srcMip, uint32_t srcLayer, TextureObject& dst,
                             uint32_t dstMip, uint32_t dstLayer) = 0;
    virtual void generateMips(TextureObject& texture) = 0;
    virtual void beginTimer(GpuTimerObject& timer) = 0;
    virtual void endTimer(GpuTimerObject& timer) = 0;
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

// Defined where the backends are built (backends/registry.cpp): the one place that knows them all.
std::unique_ptr<DeviceBackend> createBackend(const DeviceDesc& desc);

} // namespace facet::detail
