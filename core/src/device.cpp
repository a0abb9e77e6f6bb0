#include "facet/device.hpp"

#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <thread>

namespace facet {
namespace {

std::string listCounts(const std::vector<uint32_t>& counts) {
    std::string text;
    for (uint32_t c : counts) text += (text.empty() ? "" : ", ") + std::to_string(c);
    return text.empty() ? "none" : text;
}

void validateTexture(const TextureDesc& desc, const Capabilities& caps) {
    const std::string name = "texture '" + desc.name + "'";
    if (desc.format == Format::Undefined) fail(ErrorCode::InvalidArgument, name + " has an undefined format");
    if (desc.width == 0 || desc.height == 0 || desc.layers == 0)
        fail(ErrorCode::InvalidArgument, name + " has a zero width, height or layer count");
    if (desc.depth == 0) fail(ErrorCode::InvalidArgument, name + " has a zero depth");
    const bool cube = desc.type == TextureType::Cube || desc.type == TextureType::CubeArray;
    const bool volume = desc.type == TextureType::Texture3D;
    const uint32_t maxSize = volume ? caps.limits.maxTextureSize3D
                             : cube ? caps.limits.maxTextureSizeCube
                                    : caps.limits.maxTextureSize2D;
    if (desc.width > maxSize || desc.height > maxSize || desc.depth > maxSize)
        fail(ErrorCode::Unsupported,
             name + " is " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                 (volume ? std::string("x").append(std::to_string(desc.depth)) : std::string()) +
                 "; the device allows at most " + std::to_string(maxSize) + " for a " + toString(desc.type));
    if (desc.type == TextureType::Texture2D && desc.layers != 1)
        fail(ErrorCode::InvalidArgument, name + " is a Texture2D with " + std::to_string(desc.layers) +
                                             " layers; use TextureType::Texture2DArray");
    if (!volume && desc.depth != 1)
        fail(ErrorCode::InvalidArgument, name + " is a " + std::string(toString(desc.type)) + " with depth " +
                                             std::to_string(desc.depth) + "; only a Texture3D has depth");
    if (volume && desc.layers != 1)
        fail(ErrorCode::InvalidArgument, name + " is a Texture3D with " + std::to_string(desc.layers) +
                                             " layers; 3D textures have depth slices, not layers");
    if (cube && desc.width != desc.height)
        fail(ErrorCode::InvalidArgument, name + " is a " + std::string(toString(desc.type)) + " of " +
                                             std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                                             "; cube faces are square");
    if (desc.type == TextureType::Cube && desc.layers != kCubeFaces)
        fail(ErrorCode::InvalidArgument,
             name + " is a Cube with " + std::to_string(desc.layers) + " layers; a cube has 6, one per face");
    if (desc.type == TextureType::CubeArray && desc.layers % kCubeFaces != 0)
        fail(ErrorCode::InvalidArgument, name + " is a CubeArray with " + std::to_string(desc.layers) +
                                             " layers; a cube array has 6 per cube");
    if (desc.type == TextureType::CubeArray && !caps.cubeArrays)
        fail(ErrorCode::Unsupported,
             name + ": this device has no cube map arrays (Capabilities::cubeArrays)");
    if (desc.layers > caps.limits.maxTextureArrayLayers)
        fail(ErrorCode::Unsupported, name + " has more layers than the device allows");
    const uint32_t fullChain = fullMipCount(desc.width, desc.height, volume ? desc.depth : 1);
    if (desc.mipLevels > fullChain)
        fail(ErrorCode::InvalidArgument, name + " asks for " + std::to_string(desc.mipLevels) +
                                             " mip levels; a chain of that size has " +
                                             std::to_string(fullChain));
    if (hasAny(desc.usage, TextureUsage::Storage) && !caps.supportsStorage(desc.format))
        fail(ErrorCode::Unsupported, name + ": " + std::string(toString(desc.format)) +
                                         " textures cannot be storage textures on this device");
    const FormatCapabilities& format = caps.format(desc.format);
    if (hasAny(desc.usage, TextureUsage::RenderTarget) && !format.renderTarget)
        fail(ErrorCode::Unsupported, name + ": " + std::string(toString(desc.format)) +
                                         " textures cannot be render targets on this device "
                                         "(FormatCapabilities::renderTarget)");
    if (hasAny(desc.usage, TextureUsage::Sampled) && !format.sampled)
        fail(ErrorCode::Unsupported,
             name + ": " + std::string(toString(desc.format)) +
                 " textures cannot be sampled on this device (FormatCapabilities::sampled)");
    if (desc.samples != 1) {
        if (hasAny(desc.usage, TextureUsage::Storage))
            fail(ErrorCode::InvalidArgument, name + ": multisampled textures cannot be storage textures");
        if (!caps.supportsSampleCount(desc.format, desc.samples))
            fail(ErrorCode::Unsupported, name + ": " + std::to_string(desc.samples) + " samples of " +
                                             std::string(toString(desc.format)) +
                                             " are not supported; supported sample counts: " +
                                             listCounts(caps.sampleCounts(desc.format)));
        if (desc.mipLevels != 1 || desc.type != TextureType::Texture2D)
            fail(ErrorCode::InvalidArgument,
                 name + ": multisampled textures have one mip level and one layer");
        if (hasAny(desc.usage, TextureUsage::Sampled))
            fail(ErrorCode::InvalidArgument,
                 name +
                     ": multisampled textures cannot be sampled; resolve them into a single-sampled texture");
    }
}

void validatePipeline(const GraphicsPipelineDesc& desc, const Capabilities& caps) {
    const std::string name = "pipeline '" + desc.name + "'";
    if (!desc.shader || !desc.shader->valid()) fail(ErrorCode::InvalidArgument, name + " has no shader");
    if (desc.shader->reflection().workgroupSize[0] != 0)
        fail(ErrorCode::InvalidArgument,
             name + ": shader '" + desc.shader->name() + "' is a compute shader; use createComputePipeline");
    if (desc.colorFormats.size() > kMaxColorAttachments)
        fail(ErrorCode::InvalidArgument,
             name + " has more than " + std::to_string(kMaxColorAttachments) + " colour attachments");
    if (desc.blend.size() > desc.colorFormats.size())
        fail(ErrorCode::InvalidArgument, name + " has more blend states than colour attachments");
    for (Format f : desc.colorFormats)
        if (!isColorFormat(f)) fail(ErrorCode::InvalidArgument, name + " lists a non-colour colour format");
    for (size_t i = 0; i < desc.blend.size(); ++i)
        if (desc.blend[i].enable && !caps.format(desc.colorFormats[i]).blend)
            fail(ErrorCode::Unsupported, name + ": colour attachment " + std::to_string(i) + " (" +
                                             std::string(toString(desc.colorFormats[i])) +
                                             ") cannot blend on this device (FormatCapabilities::blend)");
    if (desc.depthFormat != Format::Undefined && !isDepthFormat(desc.depthFormat))
        fail(ErrorCode::InvalidArgument, name + " has a depth format that is not a depth format");
    if (desc.stencil.enable && !formatInfo(desc.depthFormat).hasStencil)
        fail(ErrorCode::InvalidArgument, name + ": stencil.enable needs a depth format with stencil, not " +
                                             std::string(toString(desc.depthFormat)));
    if (desc.depth.clamp && !caps.depthClamp)
        fail(ErrorCode::Unsupported, name + ": depth.clamp needs Capabilities::depthClamp");
    if (desc.depth.biasClamp != 0.0f && !caps.depthBiasClamp)
        fail(ErrorCode::Unsupported, name + ": depth.biasClamp needs Capabilities::depthBiasClamp");
    if (!std::isfinite(desc.depth.biasConstant) || !std::isfinite(desc.depth.biasSlope) ||
        !std::isfinite(desc.depth.biasClamp))
        fail(ErrorCode::InvalidArgument, name + ": depth bias factors must be finite");
    if (desc.alphaToCoverage && desc.samples == 1)
        fail(ErrorCode::InvalidArgument, name + ": alphaToCoverage needs a multisampled pipeline");
    if (desc.samples != 1 && !std::has_single_bit(desc.samples))
        fail(ErrorCode::InvalidArgument, name + " asks for " + std::to_string(desc.samples) + " samples");
    auto checkSamples = [&](Format f) {
        if (!caps.supportsSampleCount(f, desc.samples))
            fail(ErrorCode::Unsupported,
                 name + ": " + std::to_string(desc.samples) + " samples of " + std::string(toString(f)) +
                     " are not supported; supported sample counts: " + listCounts(caps.sampleCounts(f)));
    };
    for (Format f : desc.colorFormats) checkSamples(f);
    if (desc.depthFormat != Format::Undefined) checkSamples(desc.depthFormat);

    // The vertex layout must feed every input the vertex shader declares, with a matching type.
    const ShaderReflection& reflection = desc.shader->reflection();
    for (const VertexInput& input : reflection.vertexInputs) {
        const VertexAttribute* found = nullptr;
        for (const VertexAttribute& a : desc.vertexLayout.attributes)
            if (a.location == input.location) found = &a;
        if (!found)
            fail(ErrorCode::InvalidArgument, name + ": shader input '" + input.name + "' at location " +
                                                 std::to_string(input.location) + " has no vertex attribute");
        const VertexFormatInfo& info = vertexFormatInfo(found->format);
        const bool typeMatches =
            (info.shaderKind == VertexFormatInfo::Kind::Float && input.type.base == ShaderBaseType::Float) ||
            (info.shaderKind == VertexFormatInfo::Kind::UInt && input.type.base == ShaderBaseType::UInt) ||
            (info.shaderKind == VertexFormatInfo::Kind::Int && input.type.base == ShaderBaseType::Int);
        if (!typeMatches)
            fail(ErrorCode::InvalidArgument, name + ": vertex format " + info.name + " at location " +
                                                 std::to_string(input.location) +
                                                 " does not match the type of '" + input.name + "'");
    }
    for (const VertexAttribute& a : desc.vertexLayout.attributes) {
        if (a.bufferSlot >= desc.vertexLayout.buffers.size())
            fail(ErrorCode::InvalidArgument, name + ": attribute at location " + std::to_string(a.location) +
                                                 " reads buffer slot " + std::to_string(a.bufferSlot) +
                                                 " which the layout does not describe");
        if (a.location >= caps.limits.maxVertexAttributes)
            fail(ErrorCode::Unsupported,
                 name + ": attribute location " + std::to_string(a.location) + " is too high");
    }
    for (size_t slot = 0; slot < desc.vertexLayout.buffers.size(); ++slot) {
        const VertexBufferLayout& b = desc.vertexLayout.buffers[slot];
        const std::string buffer = name + ": vertex buffer slot " + std::to_string(slot);
        if (b.stepRate == 0)
            fail(ErrorCode::InvalidArgument,
                 buffer + " has a step rate of 0; instances advance it at least once");
        if (b.stepRate != 1 && !b.perInstance)
            fail(ErrorCode::InvalidArgument, buffer + " has a step rate of " + std::to_string(b.stepRate) +
                                                 " but is per-vertex; step rates count instances");
        if (b.stepRate > 1 && !caps.vertexStepRate)
            fail(ErrorCode::Unsupported, buffer + " steps every " + std::to_string(b.stepRate) +
                                             " instances; this device advances per-instance buffers every "
                                             "instance (Capabilities::vertexStepRate)");
        if (b.stepRate > caps.maxVertexStepRate)
            fail(ErrorCode::Unsupported, buffer + " steps every " + std::to_string(b.stepRate) +
                                             " instances; the device allows " +
                                             std::to_string(caps.maxVertexStepRate));
    }
    if (reflection.colorOutputs > desc.colorFormats.size())
        fail(ErrorCode::InvalidArgument,
             name + ": the shader writes " + std::to_string(reflection.colorOutputs) +
                 " colour outputs but the pipeline has " + std::to_string(desc.colorFormats.size()) +
                 " colour attachment(s)");
}

// A compute shader's workgroup against the device, before the driver sees it (OpenGL would fail to link).
void validateComputeShader(const CompiledShader& shader, const Capabilities& caps) {
    const ShaderReflection& r = shader.reflection;
    if (r.workgroupSize[0] == 0) return;
    const std::string name = "shader '" + shader.name + "'";
    const Limits& l = caps.limits;
    uint64_t invocations = 1;
    for (uint32_t axis = 0; axis < 3; ++axis) {
        invocations *= r.workgroupSize[axis];
        if (r.workgroupSize[axis] > l.maxComputeWorkGroupSize[axis])
            fail(ErrorCode::Unsupported, name + ": local_size_" + std::string(1, "xyz"[axis]) + " = " +
                                             std::to_string(r.workgroupSize[axis]) + "; the device allows " +
                                             std::to_string(l.maxComputeWorkGroupSize[axis]));
    }
    if (invocations > l.maxComputeWorkGroupInvocations)
        fail(ErrorCode::Unsupported, name + ": a workgroup of " + std::to_string(invocations) +
                                         " invocations; the device allows " +
                                         std::to_string(l.maxComputeWorkGroupInvocations));
    if (r.sharedMemoryBytes > l.maxComputeSharedMemoryBytes)
        fail(ErrorCode::Unsupported, name + ": " + std::to_string(r.sharedMemoryBytes) +
                                         " bytes of shared memory; the device allows " +
                                         std::to_string(l.maxComputeSharedMemoryBytes));
}

void validateComputePipeline(const ComputePipelineDesc& desc) {
    const std::string name = "compute pipeline '" + desc.name + "'";
    if (!desc.shader || !desc.shader->valid()) fail(ErrorCode::InvalidArgument, name + " has no shader");
    if (desc.shader->reflection().workgroupSize[0] == 0)
        fail(ErrorCode::InvalidArgument,
             name + ": shader '" + desc.shader->name() + "' has no '#shader comp' section");
}

} // namespace

const char* toString(ObjectKind kind) {
    switch (kind) {
    case ObjectKind::Buffer:
        return "Buffer";
    case ObjectKind::Texture:
        return "Texture";
    case ObjectKind::Sampler:
        return "Sampler";
    case ObjectKind::Shader:
        return "Shader";
    case ObjectKind::Pipeline:
        return "GraphicsPipeline";
    case ObjectKind::CommandList:
        return "CommandList";
    case ObjectKind::GpuTimer:
        return "GpuTimer";
    case ObjectKind::Count:
        break;
    }
    return "object";
}

uint32_t DeviceStats::totalLiveObjects() const {
    uint32_t total = 0;
    for (uint32_t n : live) total += n;
    return total;
}

namespace {

// DeviceDesc::validation when the application leaves it unset.
bool defaultValidation() {
    if (const char* value = std::getenv("FACET_VALIDATION"); value && *value) {
        const std::string v = value;
        if (v != "0" && v != "1")
            fail(ErrorCode::InvalidArgument, "FACET_VALIDATION='" + v + "': use 0 (off) or 1 (on)");
        return v == "1";
    }
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

} // namespace

namespace {

// What each backend needs of a NativeSurface, checked before any API object exists.
void checkSurface(const DeviceDesc& desc) {
    if (!desc.surface) return;
    if (desc.window)
        fail(ErrorCode::InvalidArgument, "DeviceDesc: give a window or a native surface, not both");
    const NativeSurface& s = *desc.surface;
    std::string missing;
    auto need = [&](bool present, const char* what) {
        if (!present) missing += (missing.empty() ? "" : ", ") + std::string(what);
    };
    need(bool(s.framebufferSize), "framebufferSize");
    if (desc.backend == Backend::Vulkan) {
        need(bool(s.createVulkanSurface), "createVulkanSurface");
        need(!s.vulkanInstanceExtensions.empty(), "vulkanInstanceExtensions");
    } else {
        need(bool(s.glGetProcAddress), "glGetProcAddress");
        need(bool(s.glSwapBuffers), "glSwapBuffers");
    }
    if (!missing.empty())
        fail(ErrorCode::InvalidArgument,
             std::string("DeviceDesc: a native surface for ") + toString(desc.backend) + " needs " + missing);
}

} // namespace

DeviceDesc detail::resolveDeviceDesc(const DeviceDesc& desc) {
    checkSurface(desc);
    DeviceDesc resolved = desc;
    resolved.validation = desc.validation.value_or(defaultValidation());
    return resolved;
}

Device::Device(std::unique_ptr<detail::DeviceBackend> backend, ShaderCompilerOptions compilerOptions,
               bool validation)
    : backend_(std::move(backend)), compiler_(std::make_unique<ShaderCompiler>(std::move(compilerOptions))),
      validation_(validation) {}

Device::Device(Device&&) noexcept = default;

detail::DeviceBackend& Device::impl() const {
    if (!backend_) fail(ErrorCode::InvalidUsage, "use of a moved-from Device");
    return *backend_;
}
Device& Device::operator=(Device&&) noexcept = default;
Device::~Device() = default;

Backend Device::backend() const {
    return impl().backend();
}
const Capabilities& Device::capabilities() const {
    return impl().capabilities();
}
DeviceStats Device::stats() const {
    DeviceStats s = impl().stats();
    s.shaderCompileMs = shaderCompileMs_;
    s.shaderCreateMs = shaderCreateMs_;
    s.pipelineCreateMs = pipelineCreateMs_;
    return s;
}

namespace {

// Adds the wall time of its scope to `total`, however the scope ends.
class ScopeTimer {
public:
    explicit ScopeTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
    ~ScopeTimer() {
        total_ +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    ScopeTimer(const ScopeTimer&) = delete;
    ScopeTimer& operator=(const ScopeTimer&) = delete;

private:
    double& total_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace
ShaderCompiler& Device::shaderCompiler() {
    return *compiler_;
}
ShaderTarget Device::shaderTarget() const {
    return backend() == Backend::Vulkan ? ShaderTarget::Vulkan : ShaderTarget::OpenGL;
}

Buffer Device::createBuffer(const BufferDesc& desc, const void* initialData) {
    if (desc.size == 0) fail(ErrorCode::InvalidArgument, "buffer '" + desc.name + "' has size 0");
    if (desc.usage == BufferUsage::None)
        fail(ErrorCode::InvalidArgument, "buffer '" + desc.name + "' has no usage");
    if (const uint64_t limit = capabilities().limits.maxBufferSize; desc.size > limit)
        fail(ErrorCode::OutOfMemory, "buffer '" + desc.name + "' of " + std::to_string(desc.size) +
                                         " bytes is larger than the device allows (" + std::to_string(limit) +
                                         " bytes)");
    Buffer buffer(impl().createBuffer(desc, initialData));
    if (initialData) impl().countUpload(desc.size);
    return buffer;
}

Texture Device::createTexture(const TextureDesc& desc) {
    TextureDesc resolved = desc;
    if (resolved.mipLevels == kAllMips)
        resolved.mipLevels =
            fullMipCount(desc.width, desc.height, desc.type == TextureType::Texture3D ? desc.depth : 1);
    validateTexture(resolved, capabilities());
    return Texture(impl().createTexture(resolved));
}

Sampler Device::createSampler(const SamplerDesc& desc) {
    if (desc.maxAnisotropy < 1.0f)
        fail(ErrorCode::InvalidArgument, "sampler '" + desc.name + "': maxAnisotropy < 1");
    if (desc.minLod > desc.maxLod)
        fail(ErrorCode::InvalidArgument, "sampler '" + desc.name + "': minLod > maxLod");
    if (desc.compare && desc.maxAnisotropy > 1.0f)
        fail(ErrorCode::InvalidArgument,
             "sampler '" + desc.name + "': a comparison sampler cannot filter anisotropically");
    return Sampler(impl().createSampler(desc));
}

Shader Device::createShader(const CompiledShader& compiled) {
    if (compiled.target != shaderTarget())
        fail(ErrorCode::InvalidArgument, "shader '" + compiled.name + "' was compiled for " +
                                             toString(compiled.target) + ", not for this " +
                                             toString(backend()) + " device");
    validateComputeShader(compiled, capabilities());
    const ScopeTimer timer(shaderCreateMs_);
    return Shader(impl().createShader(compiled));
}

Shader Device::loadShader(const std::filesystem::path& file, const std::vector<ShaderDefine>& defines) {
    CompiledShader compiled;
    {
        const ScopeTimer timer(shaderCompileMs_);
        compiled = compiler_->compile(file, defines, shaderTarget());
    }
    return createShader(compiled);
}

std::vector<Shader> Device::loadShaders(const std::vector<ShaderRequest>& requests) {
    std::vector<CompiledShader> compiled(requests.size());
    std::vector<std::exception_ptr> failures(requests.size());
    {
        const ScopeTimer timer(shaderCompileMs_);
        const size_t threads =
            std::min<size_t>(requests.size(), std::max(1u, std::thread::hardware_concurrency()));
        std::atomic<size_t> next{0};
        auto work = [&](ShaderCompiler& compiler) {
            for (size_t i = next++; i < requests.size(); i = next++) try {
                    compiled[i] = compiler.compile(requests[i].file, requests[i].defines, shaderTarget());
                } catch (...) {
                    failures[i] = std::current_exception();
                }
        };
        if (threads <= 1) {
            work(*compiler_);
        } else {
            std::vector<std::thread> pool;
            for (size_t t = 0; t < threads; ++t)
                pool.emplace_back([&] {
                    ShaderCompiler compiler(compiler_->options());
                    work(compiler);
                });
            for (std::thread& t : pool) t.join();
        }
    }
    for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
    std::vector<Shader> shaders;
    for (const CompiledShader& c : compiled) shaders.push_back(createShader(c));
    return shaders;
}

GraphicsPipeline Device::createGraphicsPipeline(const GraphicsPipelineDesc& desc) {
    validatePipeline(desc, capabilities());
    const ScopeTimer timer(pipelineCreateMs_);
    return GraphicsPipeline(impl().createPipeline(desc));
}

ComputePipeline Device::createComputePipeline(const ComputePipelineDesc& desc) {
    validateComputePipeline(desc);
    const ScopeTimer timer(pipelineCreateMs_);
    return ComputePipeline(impl().createComputePipeline(desc));
}

CommandList Device::createCommandList(const std::string& name) {
    return CommandList(impl().createCommandList(name));
}

GpuTimer Device::createGpuTimer(const std::string& name) {
    if (!capabilities().timestamps) fail(ErrorCode::Unsupported, "this device has no GPU timestamps");
    return GpuTimer(impl().createGpuTimer(name));
}

void Device::submit(CommandList& commands) {
    commands.requireRecording("submit");
    if (commands.inPass_) fail(ErrorCode::InvalidUsage, "submit of a command list with an open render pass");
    if (commands.debugDepth_)
        fail(ErrorCode::InvalidUsage, "submit of command list '" + commands.object().name() + "' with " +
                                          std::to_string(commands.debugDepth_) +
                                          " debug group(s) still open");
    if (&commands.object().device() != &impl())
        fail(ErrorCode::InvalidUsage, "submit of a command list made by another device");
    impl().submit(commands.object());
    commands.state_ = CommandList::State::Submitted;
}

void Device::waitIdle() {
    impl().waitIdle();
}

bool Device::hasSwapchain() const {
    return impl().hasSwapchain();
}

Texture& Device::acquireSwapchainTexture() {
    if (!hasSwapchain()) fail(ErrorCode::InvalidUsage, "acquireSwapchainTexture on a headless device");
    return impl().acquireSwapchainTexture();
}

void Device::present() {
    if (!hasSwapchain()) fail(ErrorCode::InvalidUsage, "present on a headless device");
    impl().present();
}

} // namespace facet
