// What every Facet sample needs around the RHI: finding the shader folder, a window, parsing common flags.
#pragma once

#include "facet/facet.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

struct GLFWwindow;

namespace facet::samples {

// $FACET_SHADER_DIR, else shaders/ beside the executable's bin/ folder, else the source tree's shaders/.
std::filesystem::path shaderDir();

// True when an X display is there to open windows on.
bool displayAvailable();

struct Size {
    uint32_t width = 0, height = 0;
};
// A whole number given to `flag`; Error(InvalidArgument) naming the flag otherwise.
uint32_t parseCount(const std::string& flag, const std::string& value);
// A finite number given to `flag`; Error(InvalidArgument) naming the flag otherwise.
double parseReal(const std::string& flag, const std::string& value);
// A --size value, "WIDTHxHEIGHT", both positive; Error(InvalidArgument) otherwise.
Size parseSize(const std::string& value);

// A GLFW window suited to the backend (an OpenGL 4.5 core context, or no client API for Vulkan).
class Window {
public:
    Window(Backend backend, int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void pollEvents() const;
    // Sleeps until an event arrives or `timeoutSeconds` pass.
    void waitEvents(double timeoutSeconds) const;
    void resize(int width, int height) const;

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace facet::samples
