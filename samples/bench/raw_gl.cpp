// The drawstress workload written directly against OpenGL 4.5 (DSA), as an application without Facet would:
// the baseline of the RHI-overhead figures. The raw_* files alone in the samples talk to a graphics API, on
// purpose.
#include "drawstress.hpp"
#include "raw_opengl.hpp"

#include <cstring>
#include <glad/egl.h>
#include <glad/gl.h>
#include <string>

namespace facet::bench {

using namespace raw;

const char* toString(RawGlPerDraw variant) {
    return variant == RawGlPerDraw::Uniform ? "gl-uniform" : "gl-buffer-range";
}

DrawstressResult runDrawstressRawGl(const DrawstressWorkload& w, uint32_t warmup, uint32_t frames,
                                    const CompiledShader& shader, RawGlPerDraw variant) {
    EglContext egl;
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE); // the same conventions as Facet's backend, so the same work
    const GLuint program = linkProgram(shader);
    const UniformBlock& cameraBlock = shader.reflection.uniformBlocks.at(0);
    const bool uniform = variant == RawGlPerDraw::Uniform;
    const GLuint perDrawBinding = uniform ? 0 : shader.reflection.uniformBlocks.at(1).glBinding;
    const GLint perDrawLocation =
        uniform ? glGetUniformLocation(program, glPushConstantUniform(0).c_str()) : -1;
    if (uniform && perDrawLocation < 0) fail(ErrorCode::DeviceFailure, "raw OpenGL: no per-draw uniform");
    const GLuint textureUnit = shader.reflection.sampledImages.at(0).glBinding;

    GLuint buffers[4], vao, textures[3], sampler, fbo, attachments[2];
    glCreateBuffers(4, buffers); // vertices, indices, camera, per-draw data
    glNamedBufferStorage(buffers[0], GLsizeiptr(w.vertices.size() * 4), w.vertices.data(), 0);
    glNamedBufferStorage(buffers[1], GLsizeiptr(w.indices.size() * 2), w.indices.data(), 0);
    glNamedBufferStorage(buffers[2], 64, nullptr, GL_DYNAMIC_STORAGE_BIT);
    GLint alignment = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const auto stride = GLsizeiptr(std::max(alignment, 16));
    std::vector<uint8_t> perDraw(size_t(stride) * std::max<uint32_t>(w.draws, 1));
    for (uint32_t i = 0; i < w.draws; ++i)
        std::memcpy(&perDraw[size_t(i) * size_t(stride)], &w.perDraw[i], 16);
    glNamedBufferStorage(buffers[3], GLsizeiptr(perDraw.size()), perDraw.data(), 0);
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, buffers[0], 0, 24);
    glVertexArrayElementBuffer(vao, buffers[1]);
    const GLint sizes[3] = {3, 2, 1};
    const GLuint offsets[3] = {0, 12, 20};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao, a);
        glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(vao, a, 0);
    }
    glCreateTextures(GL_TEXTURE_2D, 3, textures);
    for (int t = 0; t < 3; ++t) {
        glTextureStorage2D(textures[t], 1, GL_RGBA8, 8, 8);
        glTextureSubImage2D(textures[t], 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE,
                            w.textures[size_t(t)].data());
    }
    glCreateSamplers(1, &sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateTextures(GL_TEXTURE_2D, 2, attachments);
    glTextureStorage2D(attachments[0], 1, GL_RGBA8, DrawstressWorkload::kWidth, DrawstressWorkload::kHeight);
    glTextureStorage2D(attachments[1], 1, GL_DEPTH_COMPONENT32F, DrawstressWorkload::kWidth,
                       DrawstressWorkload::kHeight);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, attachments[0], 0);
    glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, attachments[1], 0);

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(0, 0, DrawstressWorkload::kWidth, DrawstressWorkload::kHeight);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glUseProgram(program);
    glBindVertexArray(vao);
    glBindBufferBase(GL_UNIFORM_BUFFER, cameraBlock.glBinding, buffers[2]);
    glBindSampler(textureUnit, sampler);
    FrameClock clock(warmup, frames);
    const float clear[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    const float one = 1.0f;
    while (clock.nextFrame()) {
        const uint32_t frame = clock.frame();
        const glm::mat4 vp = drawstressCamera(frame);
        glNamedBufferSubData(buffers[2], 0, 64, &vp);
        glClearNamedFramebufferfv(fbo, GL_COLOR, 0, clear);
        glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
        for (uint32_t i = 0; i < w.draws; ++i) {
            if (i % 1000 == 0) glBindTextureUnit(textureUnit, textures[(i / 1000) % 3]);
            if (uniform)
                glUniform4fv(perDrawLocation, 1, &w.perDraw[i].x);
            else
                glBindBufferRange(GL_UNIFORM_BUFFER, perDrawBinding, buffers[3], GLintptr(i) * stride, 16);
            glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, nullptr);
        }
        glFinish();
    }
    DrawstressResult result{clock.times(), std::vector<uint8_t>(size_t(DrawstressWorkload::kWidth) *
                                                                DrawstressWorkload::kHeight * 4)};
    glGetTextureImage(attachments[0], 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(result.image.size()),
                      result.image.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        fail(ErrorCode::DeviceFailure,
             "raw OpenGL: the drawstress frames raised GL error " + std::to_string(error));
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(2, attachments);
    glDeleteSamplers(1, &sampler);
    glDeleteTextures(3, textures);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(4, buffers);
    glDeleteProgram(program);
    return result;
}

} // namespace facet::bench
