// Records GPU work. A command list is recorded, submitted with Device::submit, and may then be reset and
// recorded again. The checks every backend needs (state, formats, bindings) happen here, once.
#pragma once

#include "facet/descriptions.hpp"
#include "facet/resources.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

namespace facet {

namespace detail {
class CommandListObject;
class Object;
class PipelineObject;
} // namespace detail

enum class IndexType : uint8_t { UInt16, UInt32 };

// State changes by kind. A command list counts the binds it was asked for and the binds its backend issued to
// the API after dropping those that change nothing (already bound, or bound again with the same values).
struct BindCounts {
    uint32_t pipelines = 0;
    uint32_t vertexBuffers = 0;
    uint32_t indexBuffers = 0;
    uint32_t uniformBuffers = 0; // Vulkan: descriptors written or dynamic offsets changed
    uint32_t textures = 0;       // Vulkan: descriptors written
    uint32_t descriptorSets =
        0; // Vulkan: vkCmdBindDescriptorSets calls; always 0 when requested, and on OpenGL
    uint32_t total() const {
        return pipelines + vertexBuffers + indexBuffers + uniformBuffers + textures + descriptorSets;
    }
};

struct CommandStats {
    uint32_t draws = 0;
    BindCounts requested;
    BindCounts issued;
};

class CommandList {
public:
    CommandList() noexcept;
    explicit CommandList(std::unique_ptr<detail::CommandListObject> object);
    ~CommandList();
    CommandList(CommandList&&) noexcept;
    CommandList& operator=(CommandList&&) noexcept;

    bool valid() const noexcept { return object_ != nullptr; }
    bool submitted() const noexcept { return state_ == State::Submitted; }
    // Makes a submitted list recordable again, and zeroes stats().
    void reset();
    // Since creation or the last reset.
    CommandStats stats() const;

    void beginRenderPass(const RenderPassDesc& pass);
    void endRenderPass();
    void setViewport(const Viewport& viewport);
    void setScissor(const Rect& scissor);

    void bindPipeline(const GraphicsPipeline& pipeline);
    void bindVertexBuffer(uint32_t slot, const Buffer& buffer, uint64_t offset = 0);
    void bindIndexBuffer(const Buffer& buffer, IndexType type, uint64_t offset = 0);
    // Resources bind by the name the shader declares (block or instance name) or by (set, binding); they stay
    // bound across pipeline changes until replaced. size 0 binds the rest of the buffer.
    void bindUniformBuffer(std::string_view name, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    void bindUniformBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    void bindTexture(std::string_view name, const Texture& texture, const Sampler& sampler);
    void bindTexture(uint32_t set, uint32_t binding, const Texture& texture, const Sampler& sampler);
    // Small per-draw data (at most kMaxPushConstantBytes) for the bound pipeline's push-constant block.
    void pushConstants(const void* data, uint32_t size, uint32_t offset = 0);
    template <class T>
    void pushConstants(const T& value) {
        pushConstants(&value, static_cast<uint32_t>(sizeof(T)));
    }

    void draw(uint32_t vertexCount, uint32_t instanceCount = 1, uint32_t firstVertex = 0,
              uint32_t firstInstance = 0);
    void drawIndexed(uint32_t indexCount, uint32_t instanceCount = 1, uint32_t firstIndex = 0,
                     int32_t vertexOffset = 0, uint32_t firstInstance = 0);

    // Transfers, recorded outside render passes. Texture regions are whole mip levels of one layer, with
    // tightly packed rows in buffers.
    void copyBuffer(const Buffer& src, uint64_t srcOffset, Buffer& dst, uint64_t dstOffset, uint64_t size);
    void copyBufferToTexture(const Buffer& src, uint64_t srcOffset, Texture& dst, uint32_t mip = 0,
                             uint32_t layer = 0);
    void copyTextureToBuffer(const Texture& src, uint32_t mip, uint32_t layer, Buffer& dst,
                             uint64_t dstOffset = 0);
    void copyTexture(const Texture& src, uint32_t srcMip, uint32_t srcLayer, Texture& dst, uint32_t dstMip,
                     uint32_t dstLayer);
    // Fills mip levels 1..n-1 of every layer by filtering level 0 down.
    void generateMips(Texture& texture);

    void beginTimer(GpuTimer& timer);
    void endTimer(GpuTimer& timer);

    detail::CommandListObject& object() const;

private:
    friend class Device;
    enum class State : uint8_t { Recording, Submitted };

    void requireRecording(const char* what) const;
    void requireSameDevice(const detail::Object& resource) const;
    void requireInPass(const char* what) const;
    void requireOutsidePass(const char* what) const;
    void requireDrawable(const char* what) const;
    void requireBoundAlive(const char* what) const;
    const detail::PipelineObject& boundPipeline(const char* what) const;
    void markBound(uint32_t set, uint32_t binding, const detail::Object& resource,
                   const detail::Object* sampler = nullptr);

    std::unique_ptr<detail::CommandListObject> object_;
    State state_ = State::Recording;
    bool inPass_ = false;
    const detail::PipelineObject* pipeline_ = nullptr;
    // The attachment formats and sample count of the open pass, to check pipelines against.
    std::array<Format, kMaxColorAttachments> passColorFormats_{};
    uint32_t passColorCount_ = 0;
    Format passDepthFormat_ = Format::Undefined;
    uint32_t passSamples_ = 1;
    uint32_t boundVertexSlots_ = 0; // bit per slot
    bool indexBufferBound_ = false;
    std::array<uint64_t, 4> boundResources_{}; // bit per (set, binding)
    // The serials of what is bound, so that a draw can tell a resource destroyed after it was bound.
    // Checked only when the device destroyed something since the last check.
    uint64_t pipelineSerial_ = 0, indexSerial_ = 0;
    std::array<uint64_t, 16> vertexSerials_{};
    std::array<std::array<uint64_t, 64>, 4> resourceSerials_{}, samplerSerials_{};
    mutable uint64_t checkedDestructions_ = 0;
    BindCounts requested_;
    uint32_t draws_ = 0;
};

} // namespace facet
