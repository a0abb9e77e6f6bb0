// GPU resource handles. Buffer and Texture are value types with deep-copy semantics: a copy is a new GPU
// object holding a GPU-side copy of the contents. Sampler, Shader and GraphicsPipeline are immutable, so
// copies share one GPU object. A move transfers ownership and leaves an empty handle; using an empty handle
// throws.
#pragma once

#include "facet/descriptions.hpp"
#include "facet/shader_types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace facet {

namespace detail {
class BufferObject;
class TextureObject;
class SamplerObject;
class ShaderObject;
class PipelineObject;
class ComputePipelineObject;
class GpuTimerObject;
} // namespace detail

class Buffer {
public:
    Buffer() noexcept;
    explicit Buffer(std::unique_ptr<detail::BufferObject> object) noexcept;
    ~Buffer();
    Buffer(const Buffer& other);
    Buffer& operator=(const Buffer& other);
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;

    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const BufferDesc& desc() const;
    uint64_t size() const { return desc().size; }

    // Host writes and reads are synchronous: they are ordered after every command list submitted before them.
    // They, copies of the handle and copy commands need no usage flag: every buffer and texture can be
    // written, read back and copied (BufferUsage::TransferSrc/Dst and TextureUsage::TransferSrc/Dst state the
    // intent and change nothing).
    void upload(const void* data, uint64_t size, uint64_t offset = 0);
    template <class T>
    void upload(std::span<const T> data, uint64_t offset = 0) {
        upload(data.data(), data.size_bytes(), offset);
    }
    std::vector<std::byte> read(uint64_t offset = 0, uint64_t size = kWholeSize) const;

    static constexpr uint64_t kWholeSize = ~0ull;

    detail::BufferObject& object() const; // throws Error(InvalidUsage) when empty

private:
    std::unique_ptr<detail::BufferObject> object_;
};

// Tightly packed texels of one mip level of one layer, rows from the top.
struct TextureData {
    Format format = Format::Undefined;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<std::byte> bytes;
};

class Texture {
public:
    Texture() noexcept;
    explicit Texture(std::unique_ptr<detail::TextureObject> object) noexcept;
    ~Texture();
    Texture(const Texture& other);
    Texture& operator=(const Texture& other);
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;

    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const TextureDesc& desc() const;
    uint32_t width(uint32_t mip = 0) const { return mipExtent(desc().width, mip); }
    uint32_t height(uint32_t mip = 0) const { return mipExtent(desc().height, mip); }
    Format format() const { return desc().format; }

    // `data` holds width(mip) * height(mip) tightly packed texels, rows from the top.
    void upload(const void* data, uint64_t size, uint32_t mip = 0, uint32_t layer = 0);
    // Reads one level back to the CPU (colour and depth formats; multisampled textures must be resolved
    // first).
    TextureData read(uint32_t mip = 0, uint32_t layer = 0) const;

    detail::TextureObject& object() const;

private:
    std::unique_ptr<detail::TextureObject> object_;
};

class Sampler {
public:
    Sampler() noexcept;
    explicit Sampler(std::shared_ptr<const detail::SamplerObject> object) noexcept;
    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const SamplerDesc& desc() const;
    const detail::SamplerObject& object() const;

private:
    std::shared_ptr<const detail::SamplerObject> object_;
};

class Shader {
public:
    Shader() noexcept;
    explicit Shader(std::shared_ptr<const detail::ShaderObject> object) noexcept;
    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const ShaderReflection& reflection() const;
    const std::string& name() const;
    const detail::ShaderObject& object() const;

private:
    std::shared_ptr<const detail::ShaderObject> object_;
};

class GraphicsPipeline {
public:
    GraphicsPipeline() noexcept;
    explicit GraphicsPipeline(std::shared_ptr<const detail::PipelineObject> object) noexcept;
    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const ShaderReflection& reflection() const;
    const std::string& name() const;
    const detail::PipelineObject& object() const;

private:
    std::shared_ptr<const detail::PipelineObject> object_;
};

// A compute shader ready to dispatch; immutable, so copies share it.
class ComputePipeline {
public:
    ComputePipeline() noexcept;
    explicit ComputePipeline(std::shared_ptr<const detail::ComputePipelineObject> object) noexcept;
    bool valid() const noexcept { return object_ != nullptr; }
    explicit operator bool() const noexcept { return valid(); }
    const ShaderReflection& reflection() const;
    const std::string& name() const;
    // local_size_x, _y and _z of the shader: dispatch(x, y, z) runs x*y*z groups of this many invocations.
    const std::array<uint32_t, 3>& workgroupSize() const { return reflection().workgroupSize; }
    const detail::ComputePipelineObject& object() const;

private:
    std::shared_ptr<const detail::ComputePipelineObject> object_;
};

// Measures GPU time between CommandList::beginTimer and endTimer.
class GpuTimer {
public:
    GpuTimer() noexcept;
    explicit GpuTimer(std::unique_ptr<detail::GpuTimerObject> object) noexcept;
    ~GpuTimer();
    GpuTimer(GpuTimer&&) noexcept;
    GpuTimer& operator=(GpuTimer&&) noexcept;
    bool valid() const noexcept { return object_ != nullptr; }
    // Waits for the measured commands to finish; throws if the timer was never ended.
    double elapsedMilliseconds() const;
    detail::GpuTimerObject& object() const;

private:
    std::unique_ptr<detail::GpuTimerObject> object_;
};

} // namespace facet
