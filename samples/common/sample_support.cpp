#include "sample_support.hpp"

#include <GLFW/glfw3.h>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

namespace facet::samples {

std::filesystem::path shaderDir() {
    if (const char* dir = std::getenv("FACET_SHADER_DIR")) return dir;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path beside = exe.parent_path().parent_path() / "shaders";
        if (std::filesystem::is_directory(beside, ec)) return beside;
    }
    return FACET_SOURCE_SHADER_DIR;
}

uint32_t parseCount(const std::string& flag, const std::string& value) {
    uint32_t count = 0;
    const char* end = value.data() + value.size();
    const auto [stop, error] = std::from_chars(value.data(), end, count);
    if (error != std::errc() || stop != end || value.empty())
        fail(ErrorCode::InvalidArgument, flag + " wants a whole number, got '" + value + "'");
    return count;
}

double parseReal(const std::string& flag, const std::string& value) {
    double real = 0;
    const char* end = value.data() + value.size();
    const auto [stop, error] = std::from_chars(value.data(), end, real);
    if (error != std::errc() || stop != end || value.empty() || !std::isfinite(real))
        fail(ErrorCode::InvalidArgument, flag + " wants a number, got '" + value + "'");
    return real;
}

Size parseSize(const std::string& value) {
    const auto x = value.find('x');
    if (x == std::string::npos)
        fail(ErrorCode::InvalidArgument, "--size wants WIDTHxHEIGHT, got '" + value + "'");
    const Size size{parseCount("--size", value.substr(0, x)), parseCount("--size", value.substr(x + 1))};
    if (size.width == 0 || size.height == 0) fail(ErrorCode::InvalidArgument, "--size must be positive");
    return size;
}

bool displayAvailable() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

Window::Window(Backend backend, int width, int height, const std::string& title) {
    if (!glfwInit()) fail(ErrorCode::BackendUnavailable, "GLFW cannot start (is there an X display?)");
    glfwDefaultWindowHints();
    if (backend == Backend::OpenGL) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    } else {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    }
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        fail(ErrorCode::BackendUnavailable,
             "GLFW cannot create a window for " + std::string(toString(backend)));
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}
void Window::pollEvents() const {
    glfwPollEvents();
}
void Window::waitEvents(double timeoutSeconds) const {
    glfwWaitEventsTimeout(timeoutSeconds);
}
void Window::resize(int width, int height) const {
    glfwSetWindowSize(window_, width, height);
}

} // namespace facet::samples
