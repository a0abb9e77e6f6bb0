#include "facet/error.hpp"
#include "gl_context.hpp"

#include <glad/egl.h>
#include <glad/gl.h>
#include <string>

namespace facet::gl {
namespace {

[[noreturn]] void eglFailure(const std::string& what) {
    fail(
        ErrorCode::BackendUnavailable, "OpenGL via EGL: " + what + " (EGL error 0x" + [] {
            char hex[16];
            std::snprintf(hex, sizeof hex, "%x", eglGetError());
            return std::string(hex);
        }() + ")");
}

bool hasExtension(const char* list, const std::string& name) {
    if (!list) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

// EGL displays are shared by every headless device of the process; the last one out terminates it.
struct DisplayRefs {
    EGLDisplay display = EGL_NO_DISPLAY;
    int users = 0;
};
DisplayRefs& displayRefs() {
    static DisplayRefs refs;
    return refs;
}

class EglContext final : public GLContext {
public:
    explicit EglContext(bool debug) {
        if (!gladLoaderLoadEGL(EGL_NO_DISPLAY))
            fail(ErrorCode::BackendUnavailable, "OpenGL via EGL: libEGL cannot be loaded");
        DisplayRefs& refs = displayRefs();
        if (refs.users == 0) {
            const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
            // glad loads the EGL 1.5 eglGetPlatformDisplay only once a display exists; the EXT entry point
            // works.
            if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") && eglGetPlatformDisplayEXT)
                refs.display =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            if (refs.display == EGL_NO_DISPLAY) refs.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
            if (refs.display == EGL_NO_DISPLAY) eglFailure("no display");
            EGLint major = 0, minor = 0;
            if (!eglInitialize(refs.display, &major, &minor)) eglFailure("eglInitialize failed");
        }
        ++refs.users;
        display_ = refs.display;
        try {
            create(debug);
        } catch (...) {
            release();
            throw;
        }
    }

    ~EglContext() override { release(); }

    void makeCurrent() override {
        if (!eglMakeCurrent(display_, surface_, surface_, context_)) eglFailure("eglMakeCurrent failed");
    }
    void swapBuffers() override {}
    void framebufferSize(int& width, int& height) const override { width = height = 0; }
    bool windowed() const override { return false; }

private:
    void create(bool debug) {
        if (!gladLoaderLoadEGL(display_)) eglFailure("cannot load EGL entry points for the display");
        if (!eglBindAPI(EGL_OPENGL_API)) eglFailure("desktop OpenGL is not available through EGL");
        const char* displayExtensions = eglQueryString(display_, EGL_EXTENSIONS);
        EGLConfig config = EGL_NO_CONFIG_KHR;
        const bool surfaceless = hasExtension(displayExtensions, "EGL_KHR_surfaceless_context") &&
                                 hasExtension(displayExtensions, "EGL_KHR_no_config_context");
        if (!surfaceless) {
            const EGLint configAttribs[] = {EGL_SURFACE_TYPE,
                                            EGL_PBUFFER_BIT,
                                            EGL_RENDERABLE_TYPE,
                                            EGL_OPENGL_BIT,
                                            EGL_RED_SIZE,
                                            8,
                                            EGL_GREEN_SIZE,
                                            8,
                                            EGL_BLUE_SIZE,
                                            8,
                                            EGL_NONE};
            EGLint count = 0;
            if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count == 0)
                eglFailure("no pbuffer config for desktop OpenGL");
            const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface_ = eglCreatePbufferSurface(display_, config, pbufferAttribs);
            if (surface_ == EGL_NO_SURFACE) eglFailure("cannot create a pbuffer");
        }
        // Without validation, Facet's own checks stand in for the driver's: a no-error context skips the
        // driver's (KHR_no_error; out-of-memory is still reported), which is most of a draw's CPU cost here.
        const bool noError = !debug && hasExtension(displayExtensions, "EGL_KHR_create_context_no_error");
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_CONTEXT_OPENGL_DEBUG,
                                         debug ? EGL_TRUE : EGL_FALSE,
                                         EGL_CONTEXT_OPENGL_NO_ERROR_KHR,
                                         noError ? EGL_TRUE : EGL_FALSE,
                                         EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
        if (context_ == EGL_NO_CONTEXT) eglFailure("no OpenGL 4.5 core context");
        makeCurrent();
        if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)))
            fail(ErrorCode::BackendUnavailable, "OpenGL via EGL: cannot load the GL 4.5 entry points");
    }

    void release() noexcept {
        if (display_ == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        DisplayRefs& refs = displayRefs();
        if (--refs.users == 0) {
            eglTerminate(refs.display);
            refs.display = EGL_NO_DISPLAY;
        }
        display_ = EGL_NO_DISPLAY;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLSurface surface_ = EGL_NO_SURFACE;
    EGLContext context_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<GLContext> createHeadlessContext(bool debug) {
    return std::make_unique<EglContext>(debug);
}

} // namespace facet::gl
