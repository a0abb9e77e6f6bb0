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
class BoundResources;
class CommandListObject;
class ComputePipelineObject;
class HazardTracker;
class Object;
class PipelineObject;
class PipelineBindings;
struct ResourceUse;
enum class BindingKind : uint8_t;
} // namespace detail

enum class IndexType : uint8_t { UInt16, UInt32 };

// State changes by kind. A command list counts the binds it was asked for and the binds its backend issued to
// the API after dropping those that change nothing (already bound, or bound again with the same values).
struct BindCounts {
    uint32_t pipelines = 0;
    uint32_t vertexBuffers = 0;
    uint32_t indexBuffers = 0;
    uint32_t uniformBuffers = 0;  // Vulkan: descriptors written or dynamic offsets changed
    uint32_t textures = 0;        // Vulkan: descriptors written
    uint32_t storageBuffers = 0;  // Vulkan: descriptors written
    uint32_t storageTextures = 0; // Vulkan: descriptors written
    uint32_t descriptorSets =
        0; // Vulkan: vkCmdBindDescriptorSets calls; always 0 when requested, and on OpenGL
    uint32_t total() const {
        return pipelines + vertexBuffers + indexBuffers + uniformBuffers + textures + storageBuffers +
               storageTextures + descriptorSets;
    }
};

struct CommandStats {
    uint32_t draws = 0;      // every draw command, indirect ones included (one each, whatever its count)
    uint32_t dispatches = 0; // dispatch and dispatchIndirect
    uint32_t barriers = 0;   // the barriers Facet placed between commands for their hazards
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
    // The reference value of the bound pipeline's stencil tests (0..255); 0 at the start of every pass.
    void setStencilReference(uint32_t reference);

    // Graphics pipelines bind inside render passes, compute pipelines outside them.
    void bindPipeline(const GraphicsPipeline& pipeline);
    void bindComputePipeline(const ComputePipeline& pipeline);
    void bindVertexBuffer(uint32_t slot, const Buffer& buffer, uint64_t offset = 0);
    void bindIndexBuffer(const Buffer& buffer, IndexType type, uint64_t offset = 0);
    // Resources bind by the name the shader declares (block or instance name: inside a render pass the bound
    // graphics pipeline's, outside one the bound compute pipeline's) or by (set, binding), anywhere; they
    // stay bound across pipeline changes and render passes until replaced, for draws and dispatches alike.
    // size 0 binds the rest of the buffer, at most the device's largest range. The range must cover the block
    // the shader declares (reflection's size; for a storage block with a runtime-sized array, the part before
    // it): by name, the bind refuses a shorter one; by (set, binding), the draw or dispatch does. A `uniform`
    // block (BufferUsage::Uniform); the offset is a multiple of Limits::uniformBufferOffsetAlignment, the
    // range at most Limits::maxUniformBufferRange.
    void bindUniformBuffer(std::string_view name, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    void bindUniformBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    // A `buffer` block (BufferUsage::Storage); the offset is a multiple of
    // Limits::storageBufferOffsetAlignment, the range at most Limits::maxStorageBufferRange.
    void bindStorageBuffer(std::string_view name, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    void bindStorageBuffer(uint32_t set, uint32_t binding, const Buffer& buffer, uint64_t offset = 0,
                           uint64_t size = 0);
    // A sampler that filters linearly (min, mag or mip filter; comparison samplers aside) needs a format that
    // filters (FormatCapabilities::linearFilter): integer formats never do, depth formats on some devices.
    // A texture that is an attachment of the open pass is refused at the draw (a feedback loop), sampled or
    // as a storage texture of the attached mip; only a read-only depth attachment (DepthAttachment::readOnly)
    // may be sampled by its pass.
    void bindTexture(std::string_view name, const Texture& texture, const Sampler& sampler);
    void bindTexture(uint32_t set, uint32_t binding, const Texture& texture, const Sampler& sampler);
    // One mip level of a TextureUsage::Storage texture, as an `image2D` (etc.) of the same format.
    void bindStorageTexture(std::string_view name, const Texture& texture, uint32_t mip = 0);
    void bindStorageTexture(uint32_t set, uint32_t binding, const Texture& texture, uint32_t mip = 0);
    // Small per-draw data (at most kMaxPushConstantBytes) for the bound pipeline's push-constant block.
    void pushConstants(const void* data, uint32_t size, uint32_t offset = 0);
    template <class T>
    void pushConstants(const T& value) {
        pushConstants(&value, static_cast<uint32_t>(sizeof(T)));
    }

    // A pipeline whose vertex layout is empty needs no vertex buffer: its vertex shader makes positions from
    // gl_VertexIndex (a full-screen triangle: draw(3)).
    void draw(uint32_t vertexCount, uint32_t instanceCount = 1, uint32_t firstVertex = 0,
              uint32_t firstInstance = 0);
    void drawIndexed(uint32_t indexCount, uint32_t instanceCount = 1, uint32_t firstIndex = 0,
                     int32_t vertexOffset = 0, uint32_t firstInstance = 0);
    // drawCount draws whose arguments (DrawIndirectCommand / DrawIndexedIndirectCommand) lie `stride` bytes
    // apart in a BufferUsage::Indirect buffer. More than one needs Capabilities::multiDrawIndirect.
    void drawIndirect(const Buffer& arguments, uint64_t offset = 0, uint32_t drawCount = 1,
                      uint32_t stride = sizeof(DrawIndirectCommand));
    void drawIndexedIndirect(const Buffer& arguments, uint64_t offset = 0, uint32_t drawCount = 1,
                             uint32_t stride = sizeof(DrawIndexedIndirectCommand));
    // As above, with the number of draws read from a uint32 in `count` (at most maxDrawCount);
    // needs Capabilities::drawIndirectCount.
    void drawIndirectCount(const Buffer& arguments, uint64_t offset, const Buffer& count,
                           uint64_t countOffset, uint32_t maxDrawCount,
                           uint32_t stride = sizeof(DrawIndirectCommand));
    void drawIndexedIndirectCount(const Buffer& arguments, uint64_t offset, const Buffer& count,
                                  uint64_t countOffset, uint32_t maxDrawCount,
                                  uint32_t stride = sizeof(DrawIndexedIndirectCommand));

    // Compute, outside render passes: x*y*z workgroups of the bound compute pipeline.
    void dispatch(uint32_t x, uint32_t y = 1, uint32_t z = 1);
    // The group counts from a DispatchIndirectCommand in a BufferUsage::Indirect buffer.
    void dispatchIndirect(const Buffer& arguments, uint64_t offset = 0);

    // Transfers, recorded outside render passes. Texture regions are whole mip levels of one layer, with
    // tightly packed rows in buffers.
    void copyBuffer(const Buffer& src, uint64_t srcOffset, Buffer& dst, uint64_t dstOffset, uint64_t size);
    void copyBufferToTexture(const Buffer& src, uint64_t srcOffset, Texture& dst, uint32_t mip = 0,
                             uint32_t layer = 0);
    void copyTextureToBuffer(const Texture& src, uint32_t mip, uint32_t layer, Buffer& dst,
                             uint64_t dstOffset = 0);
    void copyTexture(const Texture& src, uint32_t srcMip, uint32_t srcLayer, Texture& dst, uint32_t dstMip,
                     uint32_t dstLayer);
    // Sets `size` bytes (a multiple of 4; Buffer::kWholeSize: to the end) at `offset` (a multiple of 4) to
    // the repeated 32-bit `value`.
    void fillBuffer(Buffer& buffer, uint64_t offset, uint64_t size, uint32_t value);
    // Sets one level of one layer (or face) to a value: RGBA for colour formats (linear: sRGB formats are
    // encoded), whole numbers from 0 to kMaxIntegerClear for integer formats (value[0] for R32_UINT, [0] and
    // [1] for RG32_UINT), depth value[0] and stencil value[1] for depth formats.
    // A 3D texture's level is cleared whole (layer 0).
    void clearTexture(Texture& texture, const std::array<float, 4>& value, uint32_t mip = 0,
                      uint32_t layer = 0);
    // Fills mip levels 1..n-1 of every layer by filtering level 0 down.
    void generateMips(Texture& texture);

    void beginTimer(GpuTimer& timer);
    void endTimer(GpuTimer& timer);

    // Names a range of commands (KHR_debug groups on OpenGL, VK_EXT_debug_utils labels on Vulkan), so that a
    // capture in RenderDoc reads like the code. Groups nest (at most kMaxDebugGroupDepth deep) and must be
    // closed before submit.
    void pushDebugGroup(std::string_view label);
    void popDebugGroup();
    void insertDebugLabel(std::string_view label);

    detail::CommandListObject& object() const;

private:
    friend class Device;
    enum class State : uint8_t { Recording, Submitted };

    void requireRecording(const char* what) const;
    void requireSameDevice(const detail::Object& resource) const;
    void requireInPass(const char* what) const;
    void requireOutsidePass(const char* what) const;
    void requireDrawable(const char* what) const;
    void requireDispatchable(const char* what) const;
    void requireBindings(const char* what, const detail::Object& pipeline,
                         const detail::PipelineBindings& bindings, const ShaderReflection& reflection) const;
    void requireBoundAlive(const char* what) const;
    void requirePipelineAlive(const char* what, uint64_t serial, const char* kind) const;
    const detail::PipelineObject& boundPipeline(const char* what) const;
    // The pipeline that binds by name and push constants address: the graphics one inside a pass, else the
    // compute one.
    const ShaderReflection& boundReflection(const char* what, std::string_view& pipelineName) const;
    void requireIndirectBuffer(const Buffer& buffer, uint64_t offset, uint64_t bytes, const char* what) const;
    void indirectDraw(const char* what, const Buffer& arguments, uint64_t offset, const Buffer* count,
                      uint64_t countOffset, uint32_t drawCount, uint32_t stride, bool indexed);
    struct DeclaredBlock;
    // Both buffer binds; `declared`: the block a bind by name found, which the range must cover.
    void bindBuffer(detail::BindingKind kind, uint32_t set, uint32_t binding, const Buffer& buffer,
                    uint64_t offset, uint64_t size, const DeclaredBlock* declared);
    // rangeOrMip: a buffer's bound range, a storage texture's mip.
    void markBound(uint32_t set, uint32_t binding, detail::BindingKind kind, const detail::Object& resource,
                   uint64_t rangeOrMip, const detail::Object* sampler = nullptr);
    // Hazards between this command and earlier ones: the barrier that orders them goes before it.
    void orderAccesses(const detail::ResourceUse* uses, size_t count, bool trackReads);
    void orderDrawAccesses(const Buffer* indirect, const Buffer* count);
    void orderDispatchAccesses(const Buffer* indirect);
    void orderTransfer(const detail::Object& src, const detail::Object& dst);

    std::unique_ptr<detail::CommandListObject> object_;
    std::unique_ptr<detail::HazardTracker> hazards_;
    std::unique_ptr<detail::BoundResources> bound_;
    State state_ = State::Recording;
    bool inPass_ = false;
    uint32_t debugDepth_ = 0;
    const detail::PipelineObject* pipeline_ = nullptr;
    const detail::ComputePipelineObject* computePipeline_ = nullptr;
    uint64_t computePipelineSerial_ = 0;
    // The attachment formats and sample count of the open pass, to check pipelines against.
    std::array<Format, kMaxColorAttachments> passColorFormats_{};
    uint32_t passColorCount_ = 0;
    Format passDepthFormat_ = Format::Undefined;
    uint32_t passSamples_ = 1;
    uint32_t boundVertexSlots_ = 0; // bit per slot
    bool indexBufferBound_ = false;
    uint64_t indexOffset_ = 0;
    std::array<uint64_t, kMaxBindingSets> boundResources_{}; // bit per (set, binding)
    // The same, per detail::BindingKind (uniform buffer, texture, storage buffer, storage texture).
    std::array<std::array<uint64_t, kMaxBindingSets>, 4> boundByKind_{};
    // The serials of what is bound, so that a draw can tell a resource destroyed after it was bound.
    // Checked only when the device destroyed something since the last check.
    uint64_t pipelineSerial_ = 0, indexSerial_ = 0;
    std::array<uint64_t, kMaxVertexBufferSlots> vertexSerials_{};
    std::array<std::array<uint64_t, kMaxBindingsPerSet>, kMaxBindingSets> resourceSerials_{},
        samplerSerials_{};
    mutable uint64_t checkedDestructions_ = 0;
    BindCounts requested_;
    uint32_t draws_ = 0, dispatches_ = 0, barriers_ = 0;
};

} // namespace facet
