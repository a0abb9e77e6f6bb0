// The device: one graphics API instance with a queue, the factory for every GPU object, and the owner of the
// optional swapchain. Create one with Device::create.
#pragma once

#include "facet/backend.hpp"
#include "facet/capabilities.hpp"
#include "facet/command_list.hpp"
#include "facet/descriptions.hpp"
#include "facet/resources.hpp"
#include "facet/shader_compiler.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace facet {

namespace detail {
class DeviceBackend;
}

// A window Facet did not make (SDL's, Qt's, a toolkit's own), to present into: what the application's
// windowing library knows about it, as callbacks, so that Facet needs no header of that library. Handles
// travel as their values: a VkInstance as a pointer, a VkSurfaceKHR as a 64-bit integer.
struct NativeSurface {
    // The drawable's size in pixels; asked before each frame, so a resize is seen. Both backends.
    std::function<void(uint32_t& width, uint32_t& height)> framebufferSize;
    // Vulkan: the instance extensions presenting to it needs (VK_KHR_surface and the platform's), and a
    // function that makes its VkSurfaceKHR on Facet's VkInstance (SDL_Vulkan_CreateSurface,
    // glfwCreateWindowSurface, vkCreateXlibSurfaceKHR, ...). Facet destroys the surface with the device.
    std::vector<std::string> vulkanInstanceExtensions;
    std::function<uint64_t(void* vkInstance)> createVulkanSurface;
    // OpenGL: the application's 4.5 core context, current on the thread that creates and uses the device, and
    // left to Facet (Facet tracks its state); where its functions are, and how to show a frame (swap
    // buffers). Presenting blits the frame into the default framebuffer, then calls glSwapBuffers.
    std::function<void*(const char* name)> glGetProcAddress;
    std::function<void()> glSwapBuffers;
};

struct DeviceDesc {
    Backend backend = Backend::OpenGL;
    // Render into this window (its swapchain); null renders headless into textures only. For OpenGL the
    // window must have been created with GLFW_CLIENT_API = GLFW_OPENGL_API and a 4.5 core context; for Vulkan
    // with GLFW_NO_API (facet::Window makes it so).
    GLFWwindow* window = nullptr;
    // Or present into a window of another library's; not with `window`.
    std::optional<NativeSurface> surface;
    // Presenting waits for the display's refresh (FIFO): frame times of a windowed program are then those of
    // the display, not of the work. Off: mailbox or immediate presentation where the surface offers it.
    bool vsync = true;
    // KHR_debug (OpenGL) or VK_LAYER_KHRONOS_validation (Vulkan): messages go to the log and are counted.
    // Unset: on in debug builds of Facet, off in optimised ones, unless $FACET_VALIDATION is 0 or 1. What it
    // costs: the Vulkan layer checks every command and descriptor on the CPU, so a program timed with it on
    // measures the layer; KHR_debug makes OpenGL report synchronously. Tests set it on.
    std::optional<bool> validation;
    ShaderCompilerOptions shaderCompiler;
};

enum class ObjectKind : uint8_t { Buffer, Texture, Sampler, Shader, Pipeline, CommandList, GpuTimer, Count };
const char* toString(ObjectKind kind);

struct DeviceStats {
    std::array<uint32_t, static_cast<size_t>(ObjectKind::Count)> live{};
    uint64_t validationErrors = 0;   // error-severity validation or debug messages since creation
    uint64_t validationWarnings = 0; // warning-severity ones
    // Host data written into GPU resources since creation: initial contents, Buffer::upload, Texture::upload
    // and the backend's own (OpenGL's push-constant buffer). Read-backs and GPU-side copies do not count.
    uint64_t bytesUploaded = 0;
    // Wall time spent making shaders and pipelines since creation, for telling a slow start's parts apart:
    // Facet's compiler (glslang and SPIRV-Cross, or its disk cache), the driver's own compilation and
    // linking in createShader, and createGraphicsPipeline / createComputePipeline.
    double shaderCompileMs = 0, shaderCreateMs = 0, pipelineCreateMs = 0;
    // OpenGL programs made from the program-binary cache rather than compiled and linked
    // (docs/architecture.md).
    uint32_t programBinaryLoads = 0;

    uint32_t liveObjects(ObjectKind kind) const { return live[static_cast<size_t>(kind)]; }
    uint32_t totalLiveObjects() const;
};

class Device {
public:
    // Throws Error(BackendUnavailable) when the backend is not built in or its driver cannot start.
    static Device create(const DeviceDesc& desc);

    Device(Device&&) noexcept;
    Device& operator=(Device&&) noexcept;
    // Objects still alive are reported by name in the log, and released; their handles become unusable.
    ~Device();

    Backend backend() const;
    const Capabilities& capabilities() const;
    DeviceStats stats() const;
    // Whether API validation is on (DeviceDesc::validation, or its default when unset).
    bool validationEnabled() const noexcept { return validation_; }

    Buffer createBuffer(const BufferDesc& desc, const void* initialData = nullptr);
    Texture createTexture(const TextureDesc& desc);
    Sampler createSampler(const SamplerDesc& desc);
    Shader createShader(const CompiledShader& compiled);
    // Compiles (or takes from the cache) a shader source for this device's backend.
    Shader loadShader(const std::filesystem::path& file, const std::vector<ShaderDefine>& defines = {});
    struct ShaderRequest {
        std::filesystem::path file;
        std::vector<ShaderDefine> defines;
    };
    // The same for several shaders, compiled in parallel on up to one thread per core (each with a compiler
    // of its own over the same disk cache), then created in order; the first failure is thrown once all are
    // done.
    std::vector<Shader> loadShaders(const std::vector<ShaderRequest>& requests);
    GraphicsPipeline createGraphicsPipeline(const GraphicsPipelineDesc& desc);
    ComputePipeline createComputePipeline(const ComputePipelineDesc& desc);
    CommandList createCommandList(const std::string& name = {});
    GpuTimer createGpuTimer(const std::string& name = {});

    void submit(CommandList& commands);
    // Blocks until the GPU has finished everything submitted.
    void waitIdle();

    // Windowed devices only: the texture to render the next frame into, and presenting it.
    bool hasSwapchain() const;
    Texture& acquireSwapchainTexture();
    void present();

    ShaderCompiler& shaderCompiler();
    ShaderTarget shaderTarget() const;

private:
    Device(std::unique_ptr<detail::DeviceBackend> backend, ShaderCompilerOptions compilerOptions,
           bool validation);
    detail::DeviceBackend& impl() const;
    std::unique_ptr<detail::DeviceBackend> backend_;
    std::unique_ptr<ShaderCompiler> compiler_;
    double shaderCompileMs_ = 0, shaderCreateMs_ = 0, pipelineCreateMs_ = 0;
    bool validation_ = false;
};

} // namespace facet
