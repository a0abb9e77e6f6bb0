// OpenGL runs each command as it is recorded; bindings by (set, binding) are kept and applied at draw time
// through the bound program's flat GL binding points, skipping what is already bound.
#pragma once

#include "facet/detail/backend_interface.hpp"

#include <array>
#include <glad/gl.h>

namespace facet::gl {

class GLComputePipeline;
class GLDevice;
class GLPipeline;
class GLShader;

class GLCommandList final : public detail::CommandListObject {
public:
    GLCommandList(GLDevice& device, const std::string& name);
    ~GLCommandList() override { releaseOnce(); }

#define FACET_COMMAND(name, parameters) void name parameters override;
#include "facet/detail/commands.inc"

    // Whether a command since the last reset wrote through storage: those writes are incoherent in OpenGL,
    // so the device places a barrier for everything after the list when it is submitted.
    bool wroteStorage() const noexcept {
        return wroteStorage_;
    }

private:
    void releaseApiObject() noexcept override;
    void openRenderPass(const RenderPassDesc& pass);
    void flushBindings(uint32_t firstInstance);
    void flushResources(const ShaderReflection& reflection);
    void pushConstantsTo(const GLShader& shader, const ShaderReflection& reflection);
    void flushCompute();

    struct BoundBuffer {
        GLuint buffer = 0;
        GLintptr offset = 0;
        GLsizeiptr size = 0;
    };
    struct BoundTexture {
        GLuint texture = 0;
        GLuint sampler = 0;
    };
    struct Resolve {
        GLuint source = 0, target = 0; // single-attachment framebuffers
    };

    GLDevice& device_;
    const GLPipeline* pipeline_ = nullptr;
    const GLComputePipeline* computePipeline_ = nullptr;
    uint32_t stencilReference_ = 0;
    bool wroteStorage_ = false;

    std::array<BoundBuffer, kMaxVertexBufferSlots> vertexBuffers_{};
    uint32_t vertexBuffersDirty_ = 0;
    BoundBuffer indexBuffer_;
    GLenum indexType_ = GL_UNSIGNED_SHORT;
    bool indexBufferDirty_ = false;

    template <class T>
    using PerBinding = std::array<std::array<T, kMaxBindingsPerSet>, kMaxBindingSets>;
    PerBinding<BoundBuffer> uniformBuffers_{};
    PerBinding<BoundBuffer> storageBuffers_{};
    PerBinding<BoundTexture> textures_{};
    struct BoundImage {
        GLuint texture = 0;
        GLint mip = 0;
    };
    PerBinding<BoundImage> storageImages_{};
    bool resourcesDirty_ = false;

    std::array<std::byte, kMaxPushConstantBytes> pushData_{};
    bool pushDirty_ = false;

    // Render pass
    GLuint framebuffer_ = 0;
    uint32_t width_ = 0, height_ = 0;
    std::array<Resolve, kMaxColorAttachments> resolves_{};
    uint32_t resolveCount_ = 0;
    std::array<GLenum, kMaxColorAttachments + 1> discards_{};
    GLsizei discardCount_ = 0;
};

} // namespace facet::gl
