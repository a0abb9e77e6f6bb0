// The OpenGL 4.5 core device: context, capabilities, framebuffer cache, push-constant ring and swapchain.
#pragma once

#include "facet/detail/backend_interface.hpp"
#include "gl_binding_cache.hpp"
#include "gl_context.hpp"
#include "gl_program_cache.hpp"

#include <functional>
#include <glad/gl.h>
#include <map>
#include <memory>
#include <vector>

namespace facet::gl {

class GLTexture;

// A framebuffer's attachments: (texture, mip, layer) per colour slot, then depth; texture 0 means unused.
struct FramebufferKey {
    std::array<std::array<GLuint, 3>, kMaxColorAttachments + 1> attachments{};
    auto operator<=>(const FramebufferKey&) const = default;
};

class GLDevice final : public detail::DeviceBackend {
public:
    GLDevice(const DeviceDesc& desc);
    ~GLDevice() override;

    Backend backend() const override { return Backend::OpenGL; }
    const Capabilities& capabilities() const override { return capabilities_; }

    std::unique_ptr<detail::BufferObject> createBuffer(const BufferDesc& desc,
                                                       const void* initialData) override;
    std::unique_ptr<detail::BufferObject> cloneBuffer(const detail::BufferObject& source) override;
    std::unique_ptr<detail::TextureObject> createTexture(const TextureDesc& desc) override;
    std::unique_ptr<detail::TextureObject> cloneTexture(const detail::TextureObject& source) override;
    std::shared_ptr<const detail::SamplerObject> createSampler(const SamplerDesc& desc) override;
    std::shared_ptr<const detail::ShaderObject> createShader(const CompiledShader& compiled) override;
    std::shared_ptr<const detail::PipelineObject> createPipeline(const GraphicsPipelineDesc& desc) override;
    std::shared_ptr<const detail::ComputePipelineObject>
    createComputePipeline(const ComputePipelineDesc& desc) override;
    std::unique_ptr<detail::CommandListObject> createCommandList(const std::string& name) override;
    std::unique_ptr<detail::GpuTimerObject> createGpuTimer(const std::string& name) override;

    void submit(detail::CommandListObject& commands) override;
    void waitIdle() override;

    bool hasSwapchain() const override { return context_->windowed(); }
    Texture& acquireSwapchainTexture() override;
    void present() override;

    // Framebuffer objects are cached by attachments; a texture's death evicts the ones that use it.
    GLuint framebuffer(const FramebufferKey& key, GLsizei colorCount, GLenum depthAttachmentPoint);
    void forgetTexture(GLuint texture) noexcept;

    // OpenGL has one set of bound state, so only one command list can be inside a render pass at a time.
    void enterRenderPass(const detail::CommandListObject& commands);
    void leaveRenderPass(const detail::CommandListObject& commands) noexcept;

    // Copies push-constant data into the ring and binds that range at `binding`.
    void bindPushConstants(GLuint binding, const void* data, uint32_t size);
    GLBindingCache& bindings() noexcept { return bindings_; }
    const GLProgramCache& programCache() const noexcept { return programCache_; }

    void label(GLenum identifier, GLuint name, const std::string& text) const;
    void onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, const char* message);
    // Runs `allocate` (a storage call) and turns GL_OUT_OF_MEMORY into Error(OutOfMemory) naming `what`;
    // the driver's debug message for it is part of that error rather than a validation failure.
    // On an error, `release` deletes the half-made object first.
    void allocateStorage(const std::string& what, const std::function<void()>& allocate,
                         const std::function<void()>& release);

private:
    void queryCapabilities();
    void checkShaderOwner(const Shader* shader, const std::string& pipeline) const;

    std::unique_ptr<GLContext> context_;
    Capabilities capabilities_;
    bool allocating_ = false;
    std::string allocationMessage_;
    bool validation_;
    std::map<FramebufferKey, GLuint> framebuffers_;
    GLBindingCache bindings_;
    GLProgramCache programCache_;
    const detail::CommandListObject* passOwner_ = nullptr;

    struct PushRing {
        static constexpr GLsizeiptr kChunkSize = 256 * 1024;
        static constexpr int kChunks = 4;
        GLuint buffer = 0;
        std::byte* mapped = nullptr;
        std::array<GLsync, kChunks> fences{};
        GLsizeiptr offset = 0;
        GLsizeiptr alignment = 256;
    } ring_;

    Texture swapchain_;
    GLuint presentFramebuffer_ = 0;
};

} // namespace facet::gl
