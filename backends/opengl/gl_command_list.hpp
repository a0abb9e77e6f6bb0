// OpenGL runs each command as it is recorded; bindings by (set, binding) are kept and applied at draw time
// through the bound program's flat GL binding points, skipping what is already bound.
#pragma once

#include "facet/detail/backend_interface.hpp"

#include <array>
#include <glad/gl.h>

namespace facet::gl {

class GLDevice;
class GLPipeline;

class GLCommandList final : public detail::CommandListObject {
public:
    GLCommandList(GLDevice& device, const std::string& name);
    ~GLCommandList() override { releaseOnce(); }

    void reset() override;
    void beginRenderPass(const RenderPassDesc& pass) override;
    void endRenderPass() override;
    void setViewport(const Viewport& viewport) override;
    void setScissor(const Rect& scissor) override;
    void bindPipeline(const detail::PipelineObject& pipeline) override;
    void bindVertexBuffer(uint32_t slot, const detail::BufferObject& buffer, uint64_t offset) override;
    void bindIndexBuffer(const detail::BufferObject& buffer, IndexType type, uint64_t offset) override;
    void bindUniformBuffer(uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                           uint64_t offset, uint64_t size) override;
    void bindTexture(uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                     const detail::SamplerObject& sampler) override;
    void pushConstants(const void* data, uint32_t size, uint32_t offset) override;
    void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
              uint32_t firstInstance) override;
    void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                     uint32_t firstInstance) override;
    void copyBuffer(const detail::BufferObject& src, uint64_t srcOffset, detail::BufferObject& dst,
                    uint64_t dstOffset, uint64_t size) override;
    void copyBufferToTexture(const detail::BufferObject& src, uint64_t srcOffset, detail::TextureObject& dst,
                             uint32_t mip, uint32_t layer) override;
    void copyTextureToBuffer(const detail::TextureObject& src, uint32_t mip, uint32_t layer,
                             detail::BufferObject& dst, uint64_t dstOffset) override;
    void copyTexture(const detail::TextureObject& src, uint32_t srcMip, uint32_t srcLayer,
                     detail::TextureObject& dst, uint32_t dstMip, uint32_t dstLayer) override;
    void generateMips(detail::TextureObject& texture) override;
    void beginTimer(detail::GpuTimerObject& timer) override;
    void endTimer(detail::GpuTimerObject& timer) override;

private:
    void releaseApiObject() noexcept override;
    void openRenderPass(const RenderPassDesc& pass);
    void flushBindings(uint32_t firstInstance);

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

    std::array<BoundBuffer, 16> vertexBuffers_{};
    uint32_t vertexBuffersDirty_ = 0;
    BoundBuffer indexBuffer_;
    GLenum indexType_ = GL_UNSIGNED_SHORT;
    bool indexBufferDirty_ = false;

    std::array<std::array<BoundBuffer, 64>, 4> uniformBuffers_{};
    std::array<std::array<BoundTexture, 64>, 4> textures_{};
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
