// What a command list has bound where, beyond the kind masks CommandList keeps: the object, the buffer range
// or the storage mip, and the open render pass's attachments. Checks a pipeline's reflection against them
// before a draw or dispatch: a buffer range shorter than the block the shader declares, and a texture sampled
// or stored while it is an attachment of the open pass (a feedback loop). Each check runs once after what it
// depends on changed, so that a stream of draws with nothing rebound pays two flag tests. One per
// CommandList, used by the thread recording it.
#pragma once

#include "facet/descriptions.hpp"
#include "facet/detail/backend_interface.hpp"
#include "facet/shader_types.hpp"

#include <array>
#include <string>

namespace facet::detail {

class BoundResources {
public:
    // A buffer bound with `range` bytes, or a storage texture's `mip` (0 for sampled textures).
    void bind(uint32_t set, uint32_t binding, const Object& object, uint64_t rangeOrMip);
    void pipelineChanged(bool graphics) { (graphics ? graphicsChecked_ : computeChecked_) = false; }
    void beginPass(const RenderPassDesc& pass);
    void endPass();
    void reset();
    bool depthReadOnly() const noexcept { return depthReadOnly_; }

    // Throws Error(InvalidUsage) naming the block, the buffer and the pipeline when a bound range is shorter
    // than its block, or the texture, the binding and the pass when a texture is an attachment of the open
    // pass. Only bindings the reflection declares are looked at; CommandList has checked they are bound and
    // alive.
    void check(const char* what, const std::string& pipeline, const ShaderReflection& reflection,
               bool graphics);

private:
    struct Entry {
        const Object* object = nullptr;
        uint64_t serial = 0;
        uint64_t rangeOrMip = 0;
    };
    enum class Role : uint8_t { Color, Resolve, Depth };
    struct Attachment {
        uint64_t serial = 0;
        uint32_t mip = 0;
        Role role = Role::Color;
        uint32_t color = 0; // the colour attachment's index (Color, Resolve)
    };
    static std::string describe(const Attachment& a);
    void checkRanges(const char* what, const std::string& pipeline, const ShaderReflection& reflection) const;
    void checkFeedback(const char* what, const std::string& pipeline,
                       const ShaderReflection& reflection) const;
    const Attachment* attachmentOf(uint64_t serial) const;

    std::array<std::array<Entry, kMaxBindingsPerSet>, kMaxBindingSets> bound_{};
    std::array<Attachment, 2 * kMaxColorAttachments + 1> attachments_{};
    uint32_t attachmentCount_ = 0;
    std::string passLabel_;
    bool depthReadOnly_ = false;
    uint64_t depthSerial_ = 0;
    bool graphicsChecked_ = false, computeChecked_ = false;
};

} // namespace facet::detail
