#include "gl_objects.hpp"

#include "facet/error.hpp"
#include "gl_device.hpp"
#include "gl_formats.hpp"

#include <cstring>

namespace facet::gl {
namespace {

GLuint compileStage(GLenum type, const std::string& source, const std::string& name) {
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log(4096, '\0');
        GLsizei length = 0;
        glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<size_t>(length));
        glDeleteShader(shader);
        fail(ErrorCode::ShaderCompilation,
             name + ": the OpenGL driver rejected the cross-compiled GLSL: " + log);
    }
    return shader;
}

GLenum stageType(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return GL_VERTEX_SHADER;
    case ShaderStage::Fragment:
        return GL_FRAGMENT_SHADER;
    case ShaderStage::Compute:
        return GL_COMPUTE_SHADER;
    }
    return GL_VERTEX_SHADER;
}

} // namespace

// ---- GLBuffer

GLBuffer::GLBuffer(GLDevice& device, const BufferDesc& desc, const void* initialData)
    : BufferObject(device, desc) {
    glCreateBuffers(1, &buffer_);
    device.allocateStorage(
        "buffer '" + name() + "' of " + std::to_string(desc.size) + " bytes",
        [&] {
            glNamedBufferStorage(buffer_, static_cast<GLsizeiptr>(desc.size), initialData,
                                 GL_DYNAMIC_STORAGE_BIT);
        },
        [&] { glDeleteBuffers(1, &buffer_); });
    device.label(GL_BUFFER, buffer_, this->name());
}

void GLBuffer::releaseApiObject() noexcept {
    static_cast<GLDevice&>(device()).bindings().objectDeleted();
    glDeleteBuffers(1, &buffer_);
}

void GLBuffer::upload(uint64_t offset, const void* data, uint64_t size) {
    glNamedBufferSubData(buffer_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(size), data);
}

void GLBuffer::read(uint64_t offset, void* out, uint64_t size) const {
    glGetNamedBufferSubData(buffer_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(size), out);
}

// ---- GLTexture

GLTexture::GLTexture(GLDevice& device, const TextureDesc& desc)
    : TextureObject(device, desc), glDevice_(device) {
    const GLFormat& f = glFormat(desc.format);
    const auto width = static_cast<GLsizei>(desc.width), height = static_cast<GLsizei>(desc.height);
    switch (desc.type) {
    case TextureType::Texture2D:
        target_ = desc.samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
        break;
    case TextureType::Texture2DArray:
        target_ = GL_TEXTURE_2D_ARRAY;
        break;
    case TextureType::Cube:
        target_ = GL_TEXTURE_CUBE_MAP;
        break;
    case TextureType::CubeArray:
        target_ = GL_TEXTURE_CUBE_MAP_ARRAY;
        break;
    case TextureType::Texture3D:
        target_ = GL_TEXTURE_3D;
        break;
    }
    layered_ = desc.type != TextureType::Texture2D;
    glCreateTextures(target_, 1, &texture_);
    const auto levels = static_cast<GLsizei>(desc.mipLevels);
    device.allocateStorage(
        "texture '" + name() + "' of " + std::to_string(desc.width) + "x" + std::to_string(desc.height),
        [&] {
            if (target_ == GL_TEXTURE_2D_MULTISAMPLE)
                glTextureStorage2DMultisample(texture_, static_cast<GLsizei>(desc.samples), f.internalFormat,
                                              width, height, GL_TRUE);
            else if (target_ == GL_TEXTURE_2D || target_ == GL_TEXTURE_CUBE_MAP)
                glTextureStorage2D(texture_, levels, f.internalFormat, width, height);
            else
                glTextureStorage3D(texture_, levels, f.internalFormat, width, height,
                                   static_cast<GLsizei>(target_ == GL_TEXTURE_3D ? desc.depth : desc.layers));
        },
        [&] { glDeleteTextures(1, &texture_); });
    device.label(GL_TEXTURE, texture_, this->name());
}

void GLTexture::releaseApiObject() noexcept {
    glDevice_.forgetTexture(texture_);
    glDevice_.bindings().objectDeleted();
    glDeleteTextures(1, &texture_);
}

void GLTexture::upload(uint32_t mip, uint32_t layer, const void* data, uint64_t) {
    const GLFormat& f = glFormat(desc().format);
    const auto w = static_cast<GLsizei>(mipExtent(desc().width, mip)),
               h = static_cast<GLsizei>(mipExtent(desc().height, mip));
    if (layered_)
        glTextureSubImage3D(texture_, static_cast<GLint>(mip), 0, 0, static_cast<GLint>(layer), w, h, 1,
                            f.format, f.type, data);
    else
        glTextureSubImage2D(texture_, static_cast<GLint>(mip), 0, 0, w, h, f.format, f.type, data);
}

TextureData GLTexture::read(uint32_t mip, uint32_t layer) const {
    const GLFormat& f = glFormat(desc().format);
    TextureData data;
    data.format = desc().format;
    data.width = mipExtent(desc().width, mip);
    data.height = mipExtent(desc().height, mip);
    data.bytes.resize(size_t(data.width) * data.height * formatInfo(data.format).bytesPerTexel);
    glGetTextureSubImage(texture_, static_cast<GLint>(mip), 0, 0, static_cast<GLint>(layer),
                         static_cast<GLsizei>(data.width), static_cast<GLsizei>(data.height), 1, f.format,
                         f.type, static_cast<GLsizei>(data.bytes.size()), data.bytes.data());
    if (data.format == Format::D24_UNORM_S8_UINT) {
        // GL packs depth in the high 24 bits; Facet's layout (as Vulkan's) keeps depth low and stencil high.
        for (size_t i = 0; i < data.bytes.size(); i += 4) {
            uint32_t v;
            std::memcpy(&v, &data.bytes[i], 4);
            v = (v >> 8) | (v << 24);
            std::memcpy(&data.bytes[i], &v, 4);
        }
    }
    return data;
}

// ---- GLSampler

GLSampler::GLSampler(GLDevice& device, const SamplerDesc& desc) : SamplerObject(device, desc) {
    glCreateSamplers(1, &sampler_);
    glSamplerParameteri(sampler_, GL_TEXTURE_MIN_FILTER,
                        static_cast<GLint>(glMinFilter(desc.minFilter, desc.mipFilter)));
    glSamplerParameteri(sampler_, GL_TEXTURE_MAG_FILTER,
                        desc.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    glSamplerParameteri(sampler_, GL_TEXTURE_WRAP_S, static_cast<GLint>(glWrap(desc.wrapU)));
    glSamplerParameteri(sampler_, GL_TEXTURE_WRAP_T, static_cast<GLint>(glWrap(desc.wrapV)));
    glSamplerParameteri(sampler_, GL_TEXTURE_WRAP_R, static_cast<GLint>(glWrap(desc.wrapW)));
    const float borders[][4] = {{0, 0, 0, 0}, {0, 0, 0, 1}, {1, 1, 1, 1}};
    glSamplerParameterfv(sampler_, GL_TEXTURE_BORDER_COLOR, borders[static_cast<size_t>(desc.borderColor)]);
    if (desc.compare) {
        glSamplerParameteri(sampler_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glSamplerParameteri(sampler_, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(glCompare(*desc.compare)));
    }
    glSamplerParameterf(sampler_, GL_TEXTURE_MIN_LOD, desc.minLod);
    // Without a mip filter only the base level is read, as in Vulkan with maxLod clamped to 0.
    glSamplerParameterf(sampler_, GL_TEXTURE_MAX_LOD, desc.mipFilter == MipFilter::None ? 0.0f : desc.maxLod);
    const float maxAnisotropy = device.capabilities().limits.maxSamplerAnisotropy;
    if (desc.maxAnisotropy > 1.0f && maxAnisotropy > 1.0f)
        glSamplerParameterf(sampler_, GL_TEXTURE_MAX_ANISOTROPY, std::min(desc.maxAnisotropy, maxAnisotropy));
    device.label(GL_SAMPLER, sampler_, this->name());
}

void GLSampler::releaseApiObject() noexcept {
    static_cast<GLDevice&>(device()).bindings().objectDeleted();
    glDeleteSamplers(1, &sampler_);
}

// ---- GLShader

GLShader::GLShader(GLDevice& device, const CompiledShader& compiled) : ShaderObject(device, compiled) {
    const GLProgramCache& cache = device.programCache();
    const std::string key = cache.enabled() ? cache.key(compiled.stages) : std::string();
    program_ = glCreateProgram();
    if (cache.enabled() && cache.load(program_, key)) {
        device.countProgramBinaryLoad();
    } else {
        // Whatever a failed load left in the program, it is made afresh from source.
        glDeleteProgram(program_);
        program_ = glCreateProgram();
        linkFromSource(compiled);
        if (cache.enabled()) cache.store(program_, key);
    }
    baseInstanceLocation_ = glGetUniformLocation(program_, "SPIRV_Cross_BaseInstance");
    if (const auto& push = reflection().pushConstants; push && push->glUniforms())
        for (size_t index = 0; index < push->members.size(); ++index) {
            const BlockMember& m = push->members[index];
            const std::string name = glPushConstantUniform(index);
            // A member the stages do not read has no location; an array is found by its first element.
            GLint location = glGetUniformLocation(program_, name.c_str());
            if (location < 0 && m.type.arraySize > 1)
                location = glGetUniformLocation(program_, (name + "[0]").c_str());
            if (location >= 0) pushMembers_.push_back({location, m.type, m.offset, m.size});
        }
    device.label(GL_PROGRAM, program_, this->name());
}

void GLShader::linkFromSource(const CompiledShader& compiled) {
    std::vector<GLuint> stages;
    try {
        for (const ShaderStageCode& stage : compiled.stages) {
            if (stage.glsl.empty())
                fail(ErrorCode::InvalidArgument,
                     "shader '" + compiled.name + "' has no GLSL for the OpenGL backend");
            stages.push_back(compileStage(stageType(stage.stage), stage.glsl, compiled.name));
        }
    } catch (...) {
        for (GLuint s : stages) glDeleteShader(s);
        glDeleteProgram(program_);
        program_ = 0;
        throw;
    }
    for (GLuint s : stages) glAttachShader(program_, s);
    glProgramParameteri(program_, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    glLinkProgram(program_);
    for (GLuint s : stages) {
        glDetachShader(program_, s);
        glDeleteShader(s);
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string log(4096, '\0');
        GLsizei length = 0;
        glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<size_t>(length));
        glDeleteProgram(program_);
        program_ = 0;
        fail(ErrorCode::ShaderCompilation,
             compiled.name + ": the OpenGL driver cannot link the program: " + log);
    }
}

void GLShader::setPushConstants(const std::byte* data) const {
    // glProgramUniform names the program, so the values cannot land in whichever program happens to be
    // current.
    const GLuint p = program_;
    for (const PushMember& m : pushMembers_) {
        if (std::memcmp(pushed_.data() + m.offset, data + m.offset, m.size) == 0) continue;
        std::memcpy(pushed_.data() + m.offset, data + m.offset, m.size);
        const void* values = data + m.offset;
        const auto count = static_cast<GLsizei>(m.type.arraySize);
        const auto* f = static_cast<const GLfloat*>(values);
        const auto* i = static_cast<const GLint*>(values);
        const auto* u = static_cast<const GLuint*>(values);
        if (m.type.columns > 1) {
            const uint32_t shape = m.type.columns * 10 + m.type.vecSize;
            if (shape == 44) glProgramUniformMatrix4fv(p, m.location, count, GL_FALSE, f);
            if (shape == 34) glProgramUniformMatrix3x4fv(p, m.location, count, GL_FALSE, f);
            if (shape == 24) glProgramUniformMatrix2x4fv(p, m.location, count, GL_FALSE, f);
            if (shape == 22) glProgramUniformMatrix2fv(p, m.location, count, GL_FALSE, f);
            if (shape == 32) glProgramUniformMatrix3x2fv(p, m.location, count, GL_FALSE, f);
            if (shape == 42) glProgramUniformMatrix4x2fv(p, m.location, count, GL_FALSE, f);
            continue;
        }
        switch (m.type.base) {
        case ShaderBaseType::Float:
            (m.type.vecSize == 1   ? glProgramUniform1fv
             : m.type.vecSize == 2 ? glProgramUniform2fv
             : m.type.vecSize == 3 ? glProgramUniform3fv
                                   : glProgramUniform4fv)(p, m.location, count, f);
            break;
        case ShaderBaseType::Int:
            (m.type.vecSize == 1   ? glProgramUniform1iv
             : m.type.vecSize == 2 ? glProgramUniform2iv
             : m.type.vecSize == 3 ? glProgramUniform3iv
                                   : glProgramUniform4iv)(p, m.location, count, i);
            break;
        default:
            (m.type.vecSize == 1   ? glProgramUniform1uiv
             : m.type.vecSize == 2 ? glProgramUniform2uiv
             : m.type.vecSize == 3 ? glProgramUniform3uiv
                                   : glProgramUniform4uiv)(p, m.location, count, u);
            break;
        }
    }
}

void GLShader::releaseApiObject() noexcept {
    static_cast<GLDevice&>(device()).bindings().objectDeleted();
    if (program_) glDeleteProgram(program_);
}

// ---- GLPipeline

GLPipeline::GLPipeline(GLDevice& device, const GraphicsPipelineDesc& desc)
    : PipelineObject(device, desc), shader_(static_cast<const GLShader&>(PipelineObject::shader().object())),
      topology_(glTopology(desc.topology)) {
    glCreateVertexArrays(1, &vertexArray_);
    for (const VertexAttribute& a : desc.vertexLayout.attributes) {
        const GLVertexFormat f = glVertexFormat(a.format);
        glEnableVertexArrayAttrib(vertexArray_, a.location);
        if (f.integer)
            glVertexArrayAttribIFormat(vertexArray_, a.location, f.components, f.type, a.offset);
        else
            glVertexArrayAttribFormat(vertexArray_, a.location, f.components, f.type, f.normalized, a.offset);
        glVertexArrayAttribBinding(vertexArray_, a.location, a.bufferSlot);
    }
    for (size_t slot = 0; slot < desc.vertexLayout.buffers.size(); ++slot)
        glVertexArrayBindingDivisor(
            vertexArray_, static_cast<GLuint>(slot),
            desc.vertexLayout.buffers[slot].perInstance ? desc.vertexLayout.buffers[slot].stepRate : 0);
    device.label(GL_VERTEX_ARRAY, vertexArray_, this->name());
}

void GLPipeline::releaseApiObject() noexcept {
    glDeleteVertexArrays(1, &vertexArray_);
}

void GLPipeline::applyState(uint32_t stencilReference) const {
    const GraphicsPipelineDesc& d = desc();
    glUseProgram(shader_.program());
    glBindVertexArray(vertexArray_);

    const DepthState& depth = d.depth;
    const GLenum offsetModes[] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
    const bool biased = depth.biasConstant != 0.0f || depth.biasSlope != 0.0f;
    for (GLenum mode : offsetModes) biased ? glEnable(mode) : glDisable(mode);
    if (biased && GLAD_GL_ARB_polygon_offset_clamp)
        glPolygonOffsetClamp(depth.biasSlope, depth.biasConstant, depth.biasClamp);
    else if (biased)
        glPolygonOffset(depth.biasSlope, depth.biasConstant);
    depth.clamp ? glEnable(GL_DEPTH_CLAMP) : glDisable(GL_DEPTH_CLAMP);
    d.alphaToCoverage ? glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE) : glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    if (d.stencil.enable) {
        glEnable(GL_STENCIL_TEST);
        for (const auto& [face, s] :
             {std::pair{GL_FRONT, d.stencil.front}, std::pair{GL_BACK, d.stencil.back}})
            glStencilOpSeparate(face, glStencilOp(s.fail), glStencilOp(s.depthFail), glStencilOp(s.pass));
        glStencilMask(d.stencil.writeMask);
        applyStencilReference(stencilReference);
    } else {
        glDisable(GL_STENCIL_TEST);
    }

    if (d.cullMode == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(d.cullMode == CullMode::Front ? GL_FRONT : GL_BACK);
    }
    // Winding is judged in NDC, where +y is up for every backend.
    glFrontFace(d.frontFace == FrontFace::CounterClockwise ? GL_CCW : GL_CW);

    if (d.depthFormat != Format::Undefined && d.depth.testEnable) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(glCompare(d.depth.compare));
    } else if (d.depthFormat != Format::Undefined && d.depth.writeEnable) {
        glEnable(GL_DEPTH_TEST); // GL writes depth only while the test is enabled
        glDepthFunc(GL_ALWAYS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(d.depth.writeEnable ? GL_TRUE : GL_FALSE);

    for (GLuint i = 0; i < kMaxColorAttachments; ++i) {
        const BlendState b = i < d.blend.size() ? d.blend[i] : BlendState{};
        if (b.enable) {
            glEnablei(GL_BLEND, i);
            glBlendFuncSeparatei(i, glBlendFactor(b.srcColor), glBlendFactor(b.dstColor),
                                 glBlendFactor(b.srcAlpha), glBlendFactor(b.dstAlpha));
            glBlendEquationSeparatei(i, glBlendOp(b.colorOp), glBlendOp(b.alphaOp));
        } else {
            glDisablei(GL_BLEND, i);
        }
        glColorMaski(i, hasAny(b.writeMask, ColorMask::R), hasAny(b.writeMask, ColorMask::G),
                     hasAny(b.writeMask, ColorMask::B), hasAny(b.writeMask, ColorMask::A));
    }
}

// ---- GLComputePipeline

GLComputePipeline::GLComputePipeline(GLDevice& device, const ComputePipelineDesc& desc)
    : ComputePipelineObject(device, desc),
      shader_(static_cast<const GLShader&>(ComputePipelineObject::shader().object())) {}

void GLPipeline::applyStencilReference(uint32_t reference) const {
    const StencilState& s = desc().stencil;
    if (!s.enable) return;
    const auto ref = static_cast<GLint>(reference);
    glStencilFuncSeparate(GL_FRONT, glCompare(s.front.compare), ref, s.readMask);
    glStencilFuncSeparate(GL_BACK, glCompare(s.back.compare), ref, s.readMask);
}

// ---- GLTimer

GLTimer::GLTimer(GLDevice& device, const std::string& name) : GpuTimerObject(device, name) {
    glCreateQueries(GL_TIMESTAMP, 2, queries_.data());
}

void GLTimer::releaseApiObject() noexcept {
    glDeleteQueries(2, queries_.data());
}

void GLTimer::begin() {
    glQueryCounter(queries_[0], GL_TIMESTAMP);
    begun_ = true;
    ended_ = false;
}

void GLTimer::end() {
    if (!begun_) fail(ErrorCode::InvalidUsage, "endTimer on timer '" + name() + "' that was not begun");
    glQueryCounter(queries_[1], GL_TIMESTAMP);
    ended_ = true;
}

double GLTimer::elapsedMilliseconds() const {
    if (!ended_) fail(ErrorCode::InvalidUsage, "timer '" + name() + "' has not measured anything yet");
    GLuint64 start = 0, stop = 0;
    glGetQueryObjectui64v(queries_[0], GL_QUERY_RESULT, &start);
    glGetQueryObjectui64v(queries_[1], GL_QUERY_RESULT, &stop);
    return stop >= start ? double(stop - start) * 1e-6 : 0.0;
}

} // namespace facet::gl
