// Where an OpenGL device's context comes from: EGL without a window, a GLFW window's context, or the
// application's own (a NativeSurface).
#pragma once

#include "facet/device.hpp"

#include <memory>

struct GLFWwindow;

namespace facet::gl {

class GLContext {
public:
    virtual ~GLContext() = default;
    virtual void makeCurrent() = 0;
    virtual void swapBuffers() = 0;
    virtual void framebufferSize(int& width, int& height) const = 0;
    virtual bool windowed() const = 0;
};

// Headless: EGL's surfaceless platform, or a 1x1 pbuffer where that is missing. Loads the GL entry points.
std::unique_ptr<GLContext> createHeadlessContext(bool debug);
// The context of a GLFW window that the application created with a 4.5 core profile.
std::unique_ptr<GLContext> createWindowContext(GLFWwindow* window, bool vsync);
// The application's context, current on this thread, through a NativeSurface's callbacks.
std::unique_ptr<GLContext> createNativeContext(const NativeSurface& surface);

} // namespace facet::gl
