// OpenGL implementations of Facet's GPU objects.
#pragma once

#include "facet/detail/backend_interface.hpp"

#include <array>
#include <glad/gl.h>
#include <vector>

namespace facet::gl {

class GLDevice;

class GLBuffer final : public detail::BufferObject {
public:
    GLBuffer(GLDevice& device, const BufferDesc& desc, const void* initialData);
    ~GLBuffer() override { releaseOnce(); }
    void upload(uint64_t offset, const void* data, uint64_t size) override;
    void read(uint64_t offset, void* out, uint64_t size) const override;
    GLuint handle() const noexcept { return buffer_; }

private:
    void releaseApiObject() noexcept override;
    GLuint buffer_ = 0;
};

class GLTexture final : public detail::TextureObject {
public:
    GLTexture(GLDevice& device, const TextureDesc& desc);
    ~GLTexture() override { releaseOnce(); }
    void upload(uint32_t mip, uint32_t layer, const void* data, uint64_t size) override;
    TextureData read(uint32_t mip, uint32_t layer) const override;
    GLuint handle() const noexcept { return texture_; }
    GLenum target() const noexcept { return target_; }
    // Arrays, cube maps and 3D textures: a layer, face or slice is a z offset in image calls.
    bool layered() const noexcept { return layered_; }

private:
    void releaseApiObject() noexcept override;
    GLDevice& glDevice_;
    GLuint texture_ = 0;
    GLenum target_ = GL_TEXTURE_2D;
    bool layered_ = false;
};

class GLSampler final : public detail::SamplerObject {
public:
    GLSampler(GLDevice& device, const SamplerDesc& desc);
    ~GLSampler() override { releaseOnce(); }
    GLuint handle() const noexcept { return sampler_; }

private:
    void releaseApiObject() noexcept override;
    GLuint sampler_ = 0;
};

class GLShader final : public detail::ShaderObject {
public:
    GLShader(GLDevice& device, const CompiledShader& compiled);
    ~GLShader() override { releaseOnce(); }
    GLuint program() const noexcept { return program_; }
    // SPIRV-Cross turns gl_InstanceIndex into gl_InstanceID + this uniform; -1 when the shader doesn't use
    // it.
    GLint baseInstanceLocation() const noexcept { return baseInstanceLocation_; }
    // Sets that uniform unless the program already holds the value (program state outlives command lists).
    void setBaseInstance(GLint value) const {
        if (baseInstanceLocation_ < 0 || value == baseInstance_) return;
        glProgramUniform1i(program_, baseInstanceLocation_, value);
        baseInstance_ = value;
    }
    // Push constants as plain uniforms (PushConstantBlock::glUniforms): sets the members whose bytes differ
    // from what the program holds, through glUniform* (the program must be current: the DSA glProgramUniform*
    // looks the program up on every call). False when this shader takes them through a uniform buffer.
    bool pushesUniforms() const noexcept { return !pushMembers_.empty(); }
    void setPushConstants(const std::byte* data) const;

private:
    void releaseApiObject() noexcept override;
    // Compiles the stages' GLSL and links them into program_; throws, with program_ deleted, on failure.
    void linkFromSource(const CompiledShader& compiled);
    GLuint program_ = 0;
    GLint baseInstanceLocation_ = -1;
    mutable GLint baseInstance_ = 0; // a new program's uniforms start at 0
    struct PushMember {
        GLint location;
        ShaderType type;
        uint32_t offset, size;
    };
    std::vector<PushMember> pushMembers_;
    mutable std::array<std::byte, kMaxPushConstantBytes> pushed_{}; // a new program's uniforms start at 0
};

class GLPipeline final : public detail::PipelineObject {
public:
    GLPipeline(GLDevice& device, const GraphicsPipelineDesc& desc);
    ~GLPipeline() override { releaseOnce(); }
    const GLShader& glShader() const noexcept { return shader_; }
    GLuint vertexArray() const noexcept { return vertexArray_; }
    // What the vertex array holds, for skipping binds that change nothing; valid while no GL object has
    // been deleted since `deletions` (GLBindingCache::deletions).
    struct VertexArrayState {
        std::array<std::pair<GLuint, GLintptr>, kMaxVertexBufferSlots> buffers{};
        GLuint elements = 0;
        unsigned long long deletions = ~0ull;
    };
    VertexArrayState& vertexArrayState() const noexcept { return vertexArrayState_; }
    GLenum topology() const noexcept { return topology_; }
    // Applies every piece of fixed-function state this pipeline defines.
    void applyState(uint32_t stencilReference) const;
    void applyStencilReference(uint32_t reference) const;

private:
    void releaseApiObject() noexcept override;
    const GLShader& shader_;
    GLuint vertexArray_ = 0;
    mutable VertexArrayState vertexArrayState_;
    GLenum topology_ = GL_TRIANGLES;
};

class GLComputePipeline final : public detail::ComputePipelineObject {
public:
    GLComputePipeline(GLDevice& device, const ComputePipelineDesc& desc);
    ~GLComputePipeline() override { releaseOnce(); }
    GLuint program() const noexcept { return shader_.program(); }
    const GLShader& glShader() const noexcept { return shader_; }

private:
    void releaseApiObject() noexcept override {}
    const GLShader& shader_;
};

class GLTimer final : public detail::GpuTimerObject {
public:
    GLTimer(GLDevice& device, const std::string& name);
    ~GLTimer() override { releaseOnce(); }
    double elapsedMilliseconds() const override;
    void begin();
    void end();

private:
    void releaseApiObject() noexcept override;
    std::array<GLuint, 2> queries_{};
    bool begun_ = false;
    bool ended_ = false;
};

} // namespace facet::gl
