#include <glad/gl.h>
// glad's header must come first: it replaces the system GL header.
#include "facet/error.hpp"
#include "gl_context.hpp"

namespace facet::gl {
namespace {

// The application made the context and keeps it current; Facet finds its functions and presents through the
// callbacks the application gave.
class NativeContext final : public GLContext {
public:
    explicit NativeContext(const NativeSurface& surface) : surface_(surface) {
        auto load = [](void* user, const char* name) {
            return reinterpret_cast<GLADapiproc>(
                static_cast<NativeContext*>(user)->surface_.glGetProcAddress(name));
        };
        if (!gladLoadGLUserPtr(load, this))
            fail(ErrorCode::BackendUnavailable, "OpenGL: the native surface's glGetProcAddress finds no GL "
                                                "entry points (is its context current?)");
        if (!GLAD_GL_VERSION_4_5)
            fail(ErrorCode::BackendUnavailable,
                 "OpenGL: the native surface's context is older than 4.5 core");
    }

    void makeCurrent() override {}
    void swapBuffers() override { surface_.glSwapBuffers(); }
    void framebufferSize(int& width, int& height) const override {
        uint32_t w = 0, h = 0;
        surface_.framebufferSize(w, h);
        width = static_cast<int>(w);
        height = static_cast<int>(h);
    }
    bool windowed() const override { return true; }

private:
    NativeSurface surface_;
};

} // namespace

std::unique_ptr<GLContext> createNativeContext(const NativeSurface& surface) {
    return std::make_unique<NativeContext>(surface);
}

} // namespace facet::gl
