// facet-bench's compute workloads written directly against OpenGL 4.5, with the glMemoryBarrier a careful
// renderer places by hand: the OpenGL baseline of the compute figures.
#include "compute_bench.hpp"
#include "raw_opengl.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace facet::bench {

using namespace raw;

ComputeResult runComputeRawGl(const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                              const std::vector<CompiledShader>& shaders) {
    EglContext egl;
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE); // Facet's conventions, so that both draw the same pixels
    const GLuint compute = linkProgram(shaders.at(0));
    ComputeResult result;
    FrameClock clock(warmup, frames);
    if (w.kind == ComputeWorkload::Kind::Dispatch) {
        glUseProgram(compute);
        while (clock.nextFrame()) {
            for (uint32_t i = 0; i < w.count; ++i) glDispatchCompute(1, 1, 1);
            glFinish();
        }
        result.times = clock.times();
        glDeleteProgram(compute);
        return result;
    }
    const ShaderReflection& r = shaders[0].reflection;
    const GLuint quadBinding = r.storageBlocks.at(0).glBinding;
    // The cell number is a push constant, which reaches OpenGL as a plain uniform.
    const GLint cellLocation = glGetUniformLocation(compute, glPushConstantUniform(0).c_str());
    if (cellLocation < 0) fail(ErrorCode::DeviceFailure, "raw OpenGL: the chain shader has no cell uniform");
    const GLuint draw = linkProgram(shaders.at(1));
    // One quad buffer per chain link.
    std::vector<GLuint> quads(w.count);
    glCreateBuffers(GLsizei(w.count), quads.data());
    for (GLuint q : quads) glNamedBufferStorage(q, 48, nullptr, 0);
    GLuint vao = 0, colour = 0, fbo = 0;
    glCreateVertexArrays(1, &vao);
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, 0, 0);
    const auto size = GLsizei(ComputeWorkload::kChainTarget);
    glCreateTextures(GL_TEXTURE_2D, 1, &colour);
    glTextureStorage2D(colour, 1, GL_RGBA8, size, size);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(0, 0, size, size);
    glBindVertexArray(vao);
    const float black[4] = {0, 0, 0, 1};
    while (clock.nextFrame()) {
        for (uint32_t k = 0; k < w.count; ++k) {
            glUseProgram(compute);
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, quadBinding, quads[k]);
            glUniform1ui(cellLocation, k);
            glDispatchCompute(1, 1, 1);
            glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT); // the one the draw's vertex fetch needs
            glUseProgram(draw);
            if (k == 0) glClearNamedFramebufferfv(fbo, GL_COLOR, 0, black);
            glVertexArrayVertexBuffer(vao, 0, quads[k], 0, 8);
            glDrawArrays(GL_TRIANGLES, 0, 6);
        }
        glFinish();
    }
    result.times = clock.times();
    result.image.resize(size_t(size) * size_t(size) * 4);
    glGetTextureImage(colour, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(result.image.size()),
                      result.image.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        fail(ErrorCode::DeviceFailure,
             "raw OpenGL: the compute chain raised GL error " + std::to_string(error));
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &colour);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(GLsizei(w.count), quads.data());
    glDeleteProgram(draw);
    glDeleteProgram(compute);
    return result;
}

} // namespace facet::bench
