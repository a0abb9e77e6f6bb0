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
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace facet {

namespace detail {
class DeviceBackend;
}

struct DeviceDesc {
    Backend backend = Backend::OpenGL;
    // Render into this window (its swapchain); null renders headless into textures only. For OpenGL the
    // window must have been created with GLFW_CLIENT_API = GLFW_OPENGL_API and a 4.5 core context; for Vulkan
    // with GLFW_NO_API.
    GLFWwindow* window = nullptr;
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
