// A window to present into: GLFW underneath, created with what a device on the chosen backend needs (an
// OpenGL 4.5 core debug context, or no client API for Vulkan). Pass handle() as DeviceDesc::window. For input
// beyond closing and resizing, use GLFW's own functions on handle().
#pragma once

#include "facet/backend.hpp"

#include <cstdint>
#include <string>

struct GLFWwindow;

namespace facet {

struct WindowDesc {
    Backend backend = Backend::OpenGL;   // as DeviceDesc's
    uint32_t width = 1280, height = 720; // in screen coordinates
    std::string title = "Facet";
    bool resizable = true;
};

struct WindowSize {
    uint32_t width = 0, height = 0;
};

class Window {
public:
    // Error(BackendUnavailable) when GLFW cannot start (no display) or cannot make the window.
    explicit Window(const WindowDesc& desc);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // True when an X display is there to open windows on ($DISPLAY set): without one, render headless.
    static bool displayAvailable();

    GLFWwindow* handle() const { return window_; }
    // The user asked to close it (or requestClose() did).
    bool shouldClose() const;
    void requestClose() const;
    // Handles pending events and returns.
    void pollEvents() const;
    // Sleeps until an event arrives or `timeoutSeconds` pass: for programs that redraw only on change.
    void waitEvents(double timeoutSeconds) const;
    void resize(uint32_t width, uint32_t height) const;
    // The drawable size in pixels (the swapchain's), 0 x 0 while minimised.
    WindowSize framebufferSize() const;
    void setTitle(const std::string& title) const;

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace facet
