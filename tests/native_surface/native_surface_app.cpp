// An application with a window of its own windowing library (GLFW here, used directly, as an SDL or Qt
// program would use its own), which Facet presents into through a NativeSurface: Facet is given callbacks
// only, never the GLFW window. It clears every frame to a colour the test looks for on the screen.
//   facet-native-surface-app opengl|vulkan FRAMES
// Also checks, before any window exists, that bad NativeSurface descriptions are refused with errors naming
// what is missing.
#define GLFW_INCLUDE_VULKAN
#include "facet/facet.hpp"

#include <GLFW/glfw3.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

// The clear colour, (0.2, 0.6, 0.3) in a UNORM swapchain image: (51, 153, 77) on the screen.
constexpr std::array<float, 4> kClear{0.2f, 0.6f, 0.3f, 1.0f};

bool refused(const facet::DeviceDesc& desc, const std::string& expected) {
    try {
        facet::Device device = facet::Device::create(desc);
    } catch (const facet::Error& e) {
        if (e.code() == facet::ErrorCode::InvalidArgument && std::strstr(e.what(), expected.c_str()))
            return true;
        std::fprintf(stderr, "unexpected error: %s\n", e.what());
        return false;
    }
    std::fprintf(stderr, "a bad native surface was accepted (expected: %s)\n", expected.c_str());
    return false;
}

bool misuseIsRefused(facet::Backend backend) {
    facet::DeviceDesc desc{.backend = backend};
    desc.surface = facet::NativeSurface{};
    const std::string missing = backend == facet::Backend::Vulkan
                                    ? "needs framebufferSize, createVulkanSurface, vulkanInstanceExtensions"
                                    : "needs framebufferSize, glGetProcAddress, glSwapBuffers";
    bool ok = refused(desc, missing);
    desc.window = reinterpret_cast<GLFWwindow*>(&desc); // never used: refused first
    ok = refused(desc, "a window or a native surface, not both") && ok;
    return ok;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: facet-native-surface-app opengl|vulkan FRAMES\n");
        return 2;
    }
    try {
        const facet::Backend backend = facet::parseBackend(argv[1]);
        const int frames = std::atoi(argv[2]);
        if (!misuseIsRefused(backend)) return 1;

        if (!glfwInit()) facet::fail(facet::ErrorCode::BackendUnavailable, "no display");
        if (backend == facet::Backend::OpenGL) {
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        } else {
            glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        }
        GLFWwindow* window = glfwCreateWindow(320, 240, "native surface", nullptr, nullptr);
        if (!window) facet::fail(facet::ErrorCode::BackendUnavailable, "glfwCreateWindow failed");
        if (backend == facet::Backend::OpenGL) glfwMakeContextCurrent(window);

        facet::NativeSurface surface;
        surface.framebufferSize = [window](uint32_t& width, uint32_t& height) {
            int w = 0, h = 0;
            glfwGetFramebufferSize(window, &w, &h);
            width = uint32_t(w), height = uint32_t(h);
        };
        uint32_t count = 0;
        const char** extensions = glfwGetRequiredInstanceExtensions(&count);
        surface.vulkanInstanceExtensions.assign(extensions, extensions + count);
        surface.createVulkanSurface = [window](void* instance) -> uint64_t {
            VkSurfaceKHR made = VK_NULL_HANDLE;
            if (glfwCreateWindowSurface(static_cast<VkInstance>(instance), window, nullptr, &made) !=
                VK_SUCCESS)
                return 0;
            return reinterpret_cast<uint64_t>(made);
        };
        surface.glGetProcAddress = [](const char* name) {
            return reinterpret_cast<void*>(glfwGetProcAddress(name));
        };
        surface.glSwapBuffers = [window] { glfwSwapBuffers(window); };

        int presented = 0;
        {
            facet::DeviceDesc desc{.backend = backend};
            desc.validation = true;
            desc.surface = surface;
            facet::Device device = facet::Device::create(desc);
            facet::CommandList commands = device.createCommandList("frame");
            for (; presented < frames && !glfwWindowShouldClose(window); ++presented) {
                glfwPollEvents();
                facet::Texture& target = device.acquireSwapchainTexture();
                commands.reset();
                facet::RenderPassDesc pass;
                pass.colors.push_back({.texture = &target, .clearColor = kClear});
                commands.beginRenderPass(pass);
                commands.endRenderPass();
                device.submit(commands);
                device.present();
            }
            device.waitIdle();
            if (device.stats().validationErrors || device.stats().validationWarnings) {
                std::fprintf(stderr, "validation messages: %llu errors, %llu warnings\n",
                             static_cast<unsigned long long>(device.stats().validationErrors),
                             static_cast<unsigned long long>(device.stats().validationWarnings));
                return 1;
            }
        }
        std::printf("facet-native-surface-app: %s presented %d frames into the application's window\n",
                    argv[1], presented);
        std::fflush(stdout);
        glfwDestroyWindow(window);
        glfwTerminate();
        return 0;
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-native-surface-app: %s\n", e.what());
        return 1;
    }
}
