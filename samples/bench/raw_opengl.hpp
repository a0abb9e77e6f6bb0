// What facet-bench's raw OpenGL baselines share: a 4.5 core context of their own through surfaceless EGL, and
// compiling Facet's cross-compiled GLSL. Only the raw baselines include it: they talk to OpenGL directly.
#pragma once

#include "facet/facet.hpp"

#include <glad/egl.h>
#include <glad/gl.h>
#include <string>

namespace facet::bench::raw {

struct EglContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EglContext() {
        if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) fail(ErrorCode::BackendUnavailable, "raw OpenGL: no libEGL");
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
            fail(ErrorCode::BackendUnavailable, "raw OpenGL: no surfaceless EGL display");
        gladLoaderLoadEGL(display);
        eglBindAPI(EGL_OPENGL_API);
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
        context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) ||
            !gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)))
            fail(ErrorCode::BackendUnavailable, "raw OpenGL: no 4.5 core context");
    }
    ~EglContext() {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        eglTerminate(display);
    }
};

inline GLuint compile(GLenum type, const std::string& source) {
    const GLuint s = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) fail(ErrorCode::ShaderCompilation, "raw OpenGL: a baseline shader does not compile");
    return s;
}

// Links the program of a compiled shader's stages.
inline GLuint linkProgram(const CompiledShader& shader) {
    const GLuint program = glCreateProgram();
    for (const ShaderStageCode& stage : shader.stages)
        glAttachShader(program, compile(stage.stage == ShaderStage::Vertex     ? GL_VERTEX_SHADER
                                        : stage.stage == ShaderStage::Fragment ? GL_FRAGMENT_SHADER
                                                                               : GL_COMPUTE_SHADER,
                                        stage.glsl));
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) fail(ErrorCode::ShaderCompilation, "raw OpenGL: a baseline program does not link");
    return program;
}

} // namespace facet::bench::raw
