#include "facet/window.hpp"

#include "facet/error.hpp"

#include <GLFW/glfw3.h>
#include <cstdlib>

namespace facet {

namespace {

// GLFW is process-wide: it starts with the first window and stops with the last.
int liveWindows = 0;

void startGlfw() {
    if (liveWindows == 0 && !glfwInit())
        fail(ErrorCode::BackendUnavailable, "GLFW cannot start (is there an X display?)");
    ++liveWindows;
}

void stopGlfw() {
    if (--liveWindows == 0) glfwTerminate();
}

int screenCoordinate(uint32_t value, const char* what) {
    if (value == 0 || value > 32768)
        fail(ErrorCode::InvalidArgument,
             std::string("window ") + what + " " + std::to_string(value) + " is outside 1-32768");
    return static_cast<int>(value);
}

} // namespace

Window::Window(const WindowDesc& desc) {
    const int width = screenCoordinate(desc.width, "width");
    const int height = screenCoordinate(desc.height, "height");
    startGlfw();
    glfwDefaultWindowHints();
    if (desc.backend == Backend::OpenGL) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    } else {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    }
    glfwWindowHint(GLFW_RESIZABLE, desc.resizable ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, desc.title.c_str(), nullptr, nullptr);
    if (!window_) {
        stopGlfw();
        fail(ErrorCode::BackendUnavailable,
             "GLFW cannot create a window '" + desc.title + "' for " + toString(desc.backend));
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    stopGlfw();
}

bool Window::displayAvailable() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}

void Window::requestClose() const {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::pollEvents() const {
    glfwPollEvents();
}

void Window::waitEvents(double timeoutSeconds) const {
    glfwWaitEventsTimeout(timeoutSeconds);
}

void Window::resize(uint32_t width, uint32_t height) const {
    glfwSetWindowSize(window_, screenCoordinate(width, "width"), screenCoordinate(height, "height"));
}

WindowSize Window::framebufferSize() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return {static_cast<uint32_t>(width), static_cast<uint32_t>(height)};
}

void Window::setTitle(const std::string& title) const {
    glfwSetWindowTitle(window_, title.c_str());
}

} // namespace facet
