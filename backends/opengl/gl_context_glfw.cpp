#include <glad/gl.h>
// glad's header must come first: it replaces the system GL header GLFW would include.
#include "facet/error.hpp"
#include "gl_context.hpp"

#include <GLFW/glfw3.h>

namespace facet::gl {
namespace {

class WindowContext final : public GLContext {
public:
    WindowContext(GLFWwindow* window, bool vsync) : window_(window) {
        if (glfwGetWindowAttrib(window, GLFW_CLIENT_API) != GLFW_OPENGL_API)
            fail(ErrorCode::InvalidArgument,
                 "OpenGL device: the window has no OpenGL context (create it with "
                 "GLFW_CLIENT_API = GLFW_OPENGL_API)");
        makeCurrent();
        if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)))
            fail(ErrorCode::BackendUnavailable,
                 "OpenGL: cannot load the GL 4.5 entry points from the window's context");
        if (!GLAD_GL_VERSION_4_5)
            fail(ErrorCode::BackendUnavailable, "OpenGL: the window's context is older than 4.5 core");
        glfwSwapInterval(vsync ? 1 : 0);
    }

    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    void framebufferSize(int& width, int& height) const override {
        glfwGetFramebufferSize(window_, &width, &height);
    }
    bool windowed() const override { return true; }

private:
    GLFWwindow* window_;
};

} // namespace

std::unique_ptr<GLContext> createWindowContext(GLFWwindow* window, bool vsync) {
    return std::make_unique<WindowContext>(window, vsync);
}

} // namespace facet::gl
