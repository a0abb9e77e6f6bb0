#include "gl_device.hpp"

#include "facet/error.hpp"
#include "facet/log.hpp"
#include "gl_command_list.hpp"
#include "gl_formats.hpp"
#include "gl_objects.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

namespace facet::gl {
namespace {

void GLAD_API_PTR debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei,
                                const GLchar* message, const void* user) {
    static_cast<GLDevice*>(const_cast<void*>(user))->onDebugMessage(source, type, id, severity, message);
}

// Arrays, cube maps and 3D textures attach one layer, face or slice.
bool isLayered(GLuint texture) {
    GLint target = 0;
    glGetTextureParameteriv(texture, GL_TEXTURE_TARGET, &target);
    return target == GL_TEXTURE_2D_ARRAY || target == GL_TEXTURE_CUBE_MAP ||
           target == GL_TEXTURE_CUBE_MAP_ARRAY || target == GL_TEXTURE_3D;
}

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "";
}

} // namespace

GLDevice::GLDevice(const DeviceDesc& desc) : validation_(desc.validation.value()) {
    context_ = desc.surface  ? createNativeContext(*desc.surface)
               : desc.window ? createWindowContext(desc.window, desc.vsync)
                             : createHeadlessContext(validation_);
    if (!GLAD_GL_VERSION_4_5)
        fail(ErrorCode::BackendUnavailable, "OpenGL: the driver offers no 4.5 core context");
    if (validation_) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(debugCallback, this);
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    }
    // Facet's conventions (docs/architecture.md): clip-space depth 0..1, and row 0 of every image is its top,
    // which with the upper-left origin is also where NDC y = +1 lands.
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    queryCapabilities();
    programCache_ = GLProgramCache(desc.shaderCompiler.cacheDir);

    ring_.alignment = capabilities_.limits.storageBufferOffsetAlignment;
    glCreateBuffers(1, &ring_.buffer);
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    glNamedBufferStorage(ring_.buffer, PushRing::kChunkSize * PushRing::kChunks, nullptr, flags);
    ring_.mapped = static_cast<std::byte*>(
        glMapNamedBufferRange(ring_.buffer, 0, PushRing::kChunkSize * PushRing::kChunks, flags));
    label(GL_BUFFER, ring_.buffer, "facet push-constant ring");
    if (context_->windowed()) glCreateFramebuffers(1, &presentFramebuffer_);
}

GLDevice::~GLDevice() {
    context_->makeCurrent();
    glFinish();
    swapchain_ = Texture();
    releaseLiveObjects();
    for (auto& [key, fbo] : framebuffers_) glDeleteFramebuffers(1, &fbo);
    if (presentFramebuffer_) glDeleteFramebuffers(1, &presentFramebuffer_);
    for (GLsync fence : ring_.fences)
        if (fence) glDeleteSync(fence);
    glUnmapNamedBuffer(ring_.buffer);
    glDeleteBuffers(1, &ring_.buffer);
    if (validation_) glDebugMessageCallback(nullptr, nullptr);
}

void GLDevice::queryCapabilities() {
    Capabilities& c = capabilities_;
    c.apiName = "OpenGL";
    c.apiVersion = glString(GL_VERSION);
    c.driver = glString(GL_VENDOR);
    c.deviceName = glString(GL_RENDERER);
    auto integer = [](GLenum name) {
        GLint v = 0;
        glGetIntegerv(name, &v);
        return static_cast<uint32_t>(std::max(v, 0));
    };
    c.limits.maxTextureSize2D = integer(GL_MAX_TEXTURE_SIZE);
    // OpenGL has no such query: GLsizeiptr bounds the size, and the driver reports GL_OUT_OF_MEMORY.
    c.limits.maxBufferSize = uint64_t(std::numeric_limits<GLsizeiptr>::max());
    c.limits.maxTextureArrayLayers = integer(GL_MAX_ARRAY_TEXTURE_LAYERS);
    c.limits.maxTextureSize3D = integer(GL_MAX_3D_TEXTURE_SIZE);
    c.limits.maxTextureSizeCube = integer(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    c.cubeArrays = true; // core since 4.0
    c.depthClamp = true; // core since 3.2
    c.depthBiasClamp = GLAD_GL_ARB_polygon_offset_clamp != 0;
    c.limits.maxColorAttachments = std::min(integer(GL_MAX_COLOR_ATTACHMENTS), kMaxColorAttachments);
    c.limits.maxVertexAttributes = integer(GL_MAX_VERTEX_ATTRIBS);
    c.limits.maxUniformBufferRange = integer(GL_MAX_UNIFORM_BLOCK_SIZE);
    c.limits.uniformBufferOffsetAlignment = std::max(integer(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT), 1u);
    c.limits.maxPushConstantBytes = kMaxPushConstantBytes;
    c.limits.maxStorageBufferRange = integer(GL_MAX_SHADER_STORAGE_BLOCK_SIZE);
    c.limits.storageBufferOffsetAlignment = std::max(integer(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT), 1u);
    for (GLuint axis = 0; axis < 3; ++axis) {
        GLint count = 0, size = 0;
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, axis, &count);
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_SIZE, axis, &size);
        c.limits.maxComputeWorkGroupCount[axis] = static_cast<uint32_t>(std::max(count, 0));
        c.limits.maxComputeWorkGroupSize[axis] = static_cast<uint32_t>(std::max(size, 0));
    }
    c.limits.maxComputeWorkGroupInvocations = integer(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS);
    c.limits.maxComputeSharedMemoryBytes = integer(GL_MAX_COMPUTE_SHARED_MEMORY_SIZE);
    // Core since 4.3; the draw count is a GLsizei.
    c.multiDrawIndirect = true;
    c.vertexStepRate = true; // glVertexArrayBindingDivisor, core since 4.3
    c.maxVertexStepRate = std::numeric_limits<GLuint>::max();
    c.limits.maxDrawIndirectCount = uint32_t(std::numeric_limits<GLsizei>::max());
    c.drawIndirectCount = GLAD_GL_ARB_indirect_parameters != 0;
    c.indirectFirstInstance = GLAD_GL_ARB_shader_draw_parameters != 0;
    // OpenGL 4.5 requires image load/store for these formats (atomics: of the integer ones, only R32_UINT).
    for (Format f :
         {Format::RGBA8_UNORM, Format::RGBA16_FLOAT, Format::RGBA32_FLOAT, Format::R32_FLOAT,
          Format::R32_UINT, Format::R8_UNORM, Format::RG8_UNORM, Format::R16_FLOAT, Format::RG16_FLOAT,
          Format::RGBA16_UNORM, Format::RGB10A2_UNORM, Format::R11G11B10_FLOAT})
        c.formats[static_cast<size_t>(f)].storage = true;
    if (GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic) {
        GLfloat a = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &a);
        c.limits.maxSamplerAnisotropy = a;
    }
    GLint timestampBits = 0;
    glGetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &timestampBits);
    c.timestamps = timestampBits > 0;
    // SPIRV-Cross writes float16_t under either extension.
    GLint extensionCount = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &extensionCount);
    for (GLint i = 0; i < extensionCount; ++i) {
        const std::string name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        c.shaderFloat16 =
            c.shaderFloat16 || name == "GL_AMD_gpu_shader_half_float" || name == "GL_NV_gpu_shader5";
    }

    for (Format format : kAllFormats) {
        const GLenum internal = glFormat(format).internalFormat;
        // GL_FULL_SUPPORT or GL_CAVEAT_SUPPORT: supported; GL_NONE: not.
        auto supports = [&](GLenum what) {
            GLint support = GL_NONE;
            glGetInternalformativ(GL_TEXTURE_2D, internal, what, 1, &support);
            return support != GL_NONE;
        };
        FormatCapabilities& f = c.formats[static_cast<size_t>(format)];
        f.sampled = supports(GL_FRAGMENT_TEXTURE);
        f.linearFilter = f.sampled && supports(GL_FILTER);
        f.renderTarget = supports(GL_FRAMEBUFFER_RENDERABLE);
        // OpenGL skips blending for integer attachments (4.5 section 17.3.6) whatever the query says.
        f.blend = f.renderTarget && !isDepthFormat(format) && !formatInfo(format).isInteger &&
                  supports(GL_FRAMEBUFFER_BLEND);
        uint32_t mask = f.renderTarget ? 1 : 0;
        GLint count = 0;
        glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal, GL_NUM_SAMPLE_COUNTS, 1, &count);
        std::vector<GLint> samples(static_cast<size_t>(std::max(count, 0)));
        if (count > 0)
            glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal, GL_SAMPLES, count, samples.data());
        for (GLint s : samples)
            if (s > 1 && (s & (s - 1)) == 0) mask |= static_cast<uint32_t>(s);
        f.sampleCountMask = f.renderTarget ? mask : 0;
    }
}

void GLDevice::label(GLenum identifier, GLuint name, const std::string& text) const {
    if (validation_ && !text.empty())
        glObjectLabel(identifier, name, static_cast<GLsizei>(text.size()), text.c_str());
}

void GLDevice::allocateStorage(const std::string& what, const std::function<void()>& allocate,
                               const std::function<void()>& release) {
    allocating_ = true;
    allocationMessage_.clear();
    allocate();
    allocating_ = false;
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) return;
    release();
    const std::string driver = allocationMessage_.empty() ? "" : " (driver: " + allocationMessage_ + ")";
    if (error == GL_OUT_OF_MEMORY) fail(ErrorCode::OutOfMemory, "OpenGL: out of memory for " + what + driver);
    fail(ErrorCode::DeviceFailure,
         "OpenGL: allocating " + what + " failed with error 0x" + std::to_string(error) + driver);
}

void GLDevice::onDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, const char* message) {
    if (allocating_ && type == GL_DEBUG_TYPE_ERROR) {
        allocationMessage_ = message; // reported by allocateStorage's error
        log(LogLevel::Debug, std::string("OpenGL debug message during allocation: ") + message);
        return;
    }
    const bool isError = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    const bool isWarning =
        !isError && (type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR || type == GL_DEBUG_TYPE_PORTABILITY ||
                     severity == GL_DEBUG_SEVERITY_HIGH);
    const std::string text = "OpenGL debug message " + std::to_string(id) + ": " + message;
    if (isError || isWarning) {
        log(isError ? LogLevel::Error : LogLevel::Warning, text);
        countValidationMessage(isError);
    } else {
        log(LogLevel::Debug, text);
    }
}

std::unique_ptr<detail::BufferObject> GLDevice::createBuffer(const BufferDesc& desc,
                                                             const void* initialData) {
    return std::make_unique<GLBuffer>(*this, desc, initialData);
}

std::unique_ptr<detail::BufferObject> GLDevice::cloneBuffer(const detail::BufferObject& source) {
    BufferDesc desc = source.desc();
    desc.name = source.name() + " (copy)";
    auto copy = std::make_unique<GLBuffer>(*this, desc, nullptr);
    glCopyNamedBufferSubData(static_cast<const GLBuffer&>(source).handle(), copy->handle(), 0, 0,
                             static_cast<GLsizeiptr>(desc.size));
    return copy;
}

std::unique_ptr<detail::TextureObject> GLDevice::createTexture(const TextureDesc& desc) {
    return std::make_unique<GLTexture>(*this, desc);
}

std::unique_ptr<detail::TextureObject> GLDevice::cloneTexture(const detail::TextureObject& source) {
    TextureDesc desc = source.desc();
    desc.name = source.name() + " (copy)";
    auto copy = std::make_unique<GLTexture>(*this, desc);
    const auto& src = static_cast<const GLTexture&>(source);
    for (uint32_t mip = 0; mip < desc.mipLevels; ++mip)
        glCopyImageSubData(
            src.handle(), src.target(), static_cast<GLint>(mip), 0, 0, 0, copy->handle(), copy->target(),
            static_cast<GLint>(mip), 0, 0, 0, static_cast<GLsizei>(mipExtent(desc.width, mip)),
            static_cast<GLsizei>(mipExtent(desc.height, mip)), static_cast<GLsizei>(layerCount(desc, mip)));
    return copy;
}

std::shared_ptr<const detail::SamplerObject> GLDevice::createSampler(const SamplerDesc& desc) {
    return std::make_shared<GLSampler>(*this, desc);
}

std::shared_ptr<const detail::ShaderObject> GLDevice::createShader(const CompiledShader& compiled) {
    return std::make_shared<GLShader>(*this, compiled);
}

void GLDevice::checkShaderOwner(const Shader* shader, const std::string& pipeline) const {
    if (dynamic_cast<const GLShader*>(&shader->object()) == nullptr)
        fail(ErrorCode::InvalidArgument,
             "pipeline '" + pipeline + "': its shader belongs to another backend");
    if (&shader->object().device() != this)
        fail(ErrorCode::InvalidArgument, "pipeline '" + pipeline + "': its shader belongs to another device");
}

std::shared_ptr<const detail::PipelineObject> GLDevice::createPipeline(const GraphicsPipelineDesc& desc) {
    checkShaderOwner(desc.shader, desc.name);
    return std::make_shared<GLPipeline>(*this, desc);
}

std::shared_ptr<const detail::ComputePipelineObject>
GLDevice::createComputePipeline(const ComputePipelineDesc& desc) {
    checkShaderOwner(desc.shader, desc.name);
    return std::make_shared<GLComputePipeline>(*this, desc);
}

std::unique_ptr<detail::CommandListObject> GLDevice::createCommandList(const std::string& name) {
    return std::make_unique<GLCommandList>(*this, name);
}

std::unique_ptr<detail::GpuTimerObject> GLDevice::createGpuTimer(const std::string& name) {
    return std::make_unique<GLTimer>(*this, name);
}

void GLDevice::submit(detail::CommandListObject& commands) {
    // Storage writes are incoherent: make them visible to whatever comes after the list (later lists and
    // host reads), as the end of a Vulkan submission does.
    if (static_cast<const GLCommandList&>(commands).wroteStorage()) glMemoryBarrier(GL_ALL_BARRIER_BITS);
    // OpenGL ran each command as it was recorded; submitting hands the batch to the driver.
    glFlush();
}

void GLDevice::waitIdle() {
    glFinish();
}

GLuint GLDevice::framebuffer(const FramebufferKey& key, GLsizei colorCount, GLenum depthAttachmentPoint) {
    if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return it->second;
    GLuint fbo = 0;
    glCreateFramebuffers(1, &fbo);
    auto attach = [&](GLenum point, const std::array<GLuint, 3>& a, bool layered) {
        if (layered)
            glNamedFramebufferTextureLayer(fbo, point, a[0], static_cast<GLint>(a[1]),
                                           static_cast<GLint>(a[2]));
        else
            glNamedFramebufferTexture(fbo, point, a[0], static_cast<GLint>(a[1]));
    };
    std::array<GLenum, kMaxColorAttachments> drawBuffers{};
    for (GLsizei i = 0; i < colorCount; ++i) {
        const auto& a = key.attachments[static_cast<size_t>(i)];
        attach(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), a, isLayered(a[0]));
        drawBuffers[static_cast<size_t>(i)] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    }
    const auto& depth = key.attachments[kMaxColorAttachments];
    if (depth[0]) {
        attach(depthAttachmentPoint, depth, isLayered(depth[0]));
    }
    glNamedFramebufferDrawBuffers(fbo, colorCount, drawBuffers.data());
    if (colorCount == 0) glNamedFramebufferReadBuffer(fbo, GL_NONE);
    const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &fbo);
        fail(
            ErrorCode::Unsupported,
            "OpenGL: this combination of attachments is not renderable (framebuffer status 0x" +
                [status] {
                    char hex[16];
                    std::snprintf(hex, sizeof hex, "%x", status);
                    return std::string(hex);
                }() +
                ")");
    }
    framebuffers_.emplace(key, fbo);
    return fbo;
}

void GLDevice::forgetTexture(GLuint texture) noexcept {
    for (auto it = framebuffers_.begin(); it != framebuffers_.end();) {
        const bool uses = std::any_of(it->first.attachments.begin(), it->first.attachments.end(),
                                      [texture](const auto& a) { return a[0] == texture; });
        if (uses) {
            glDeleteFramebuffers(1, &it->second);
            it = framebuffers_.erase(it);
        } else {
            ++it;
        }
    }
}

void GLDevice::enterRenderPass(const detail::CommandListObject& commands) {
    if (passOwner_ && passOwner_ != &commands)
        fail(ErrorCode::Unsupported,
             "OpenGL: command list '" + commands.name() + "' begins a render pass while '" +
                 passOwner_->name() +
                 "' is inside one; OpenGL runs commands as they are recorded, so render "
                 "passes of two command lists cannot interleave");
    passOwner_ = &commands;
}

void GLDevice::leaveRenderPass(const detail::CommandListObject& commands) noexcept {
    if (passOwner_ == &commands) passOwner_ = nullptr;
}

void GLDevice::bindPushConstants(GLuint binding, const void* data, uint32_t size) {
    constexpr GLsizeiptr chunk = PushRing::kChunkSize;
    const int previous = ring_.offset > 0 ? static_cast<int>((ring_.offset - 1) / chunk) : -1;
    GLsizeiptr offset = (ring_.offset + ring_.alignment - 1) / ring_.alignment * ring_.alignment;
    int current = static_cast<int>(offset / chunk);
    if (current >= PushRing::kChunks || offset + size > GLsizeiptr(current + 1) * chunk) {
        // Never straddle chunks: each one is fenced on its own.
        current = (previous + 1) % PushRing::kChunks;
        offset = current * chunk;
    }
    if (previous >= 0 && current != previous) {
        // Leaving a chunk: fence it, and wait until the GPU is done with the one we enter.
        if (ring_.fences[previous]) glDeleteSync(ring_.fences[previous]);
        ring_.fences[previous] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        if (GLsync fence = ring_.fences[current]) {
            glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, ~GLuint64(0));
            glDeleteSync(fence);
            ring_.fences[current] = nullptr;
        }
    }
    std::memcpy(ring_.mapped + offset, data, size);
    countUpload(size);
    bindings_.storageBuffer(binding, ring_.buffer, offset, GLsizeiptr(size)); // a new range: always issued
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, binding, ring_.buffer, offset, size);
    ring_.offset = offset + size;
}

Texture& GLDevice::acquireSwapchainTexture() {
    int width = 0, height = 0;
    context_->framebufferSize(width, height);
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (!swapchain_ || swapchain_.width() != uint32_t(width) || swapchain_.height() != uint32_t(height)) {
        TextureDesc desc;
        desc.format = Format::RGBA8_UNORM;
        desc.width = uint32_t(width);
        desc.height = uint32_t(height);
        desc.usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc;
        desc.name = "swapchain";
        swapchain_ = Texture(createTexture(desc));
    }
    return swapchain_;
}

void GLDevice::present() {
    if (!swapchain_) fail(ErrorCode::InvalidUsage, "present before acquireSwapchainTexture");
    const auto& texture = static_cast<const GLTexture&>(swapchain_.object());
    glNamedFramebufferTexture(presentFramebuffer_, GL_COLOR_ATTACHMENT0, texture.handle(), 0);
    const auto w = static_cast<GLint>(swapchain_.width()), h = static_cast<GLint>(swapchain_.height());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    // Row 0 of Facet's image is its top; row 0 of the window's framebuffer is its bottom.
    glBlitNamedFramebuffer(presentFramebuffer_, 0, 0, 0, w, h, 0, h, w, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_SCISSOR_TEST);
    context_->swapBuffers();
}

} // namespace facet::gl
