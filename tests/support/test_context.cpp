#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>

namespace facet::test {

Backend backendUnderTest() {
    const char* name = std::getenv("FACET_TEST_BACKEND");
    return name ? parseBackend(name) : Backend::OpenGL;
}

LogCapture::LogCapture() {
    previous_ = setLogSink([this](LogLevel level, std::string_view message) {
        messages_.emplace_back(std::string(level == LogLevel::Error     ? "error: "
                                           : level == LogLevel::Warning ? "warning: "
                                                                        : "") +
                               std::string(message));
    });
}

LogCapture::~LogCapture() {
    setLogSink(std::move(previous_));
}

bool LogCapture::contains(const std::string& text) const {
    for (const auto& m : messages_)
        if (m.find(text) != std::string::npos) return true;
    return false;
}

DeviceDesc testDeviceDesc() {
    DeviceDesc desc;
    desc.backend = backendUnderTest();
    desc.validation = true;
    desc.shaderCompiler.includeDirs = {FACET_TEST_SHADER_DIR};
    return desc;
}

Shader Context::shader(const std::string& file, const std::vector<ShaderDefine>& defines) {
    return device.loadShader(std::string(FACET_TEST_SHADER_DIR) + "/" + file, defines);
}

Texture Context::renderTarget(Format format, uint32_t width, uint32_t height, uint32_t samples,
                              const std::string& name) {
    TextureDesc desc;
    desc.format = format;
    desc.width = width;
    desc.height = height;
    desc.samples = samples;
    desc.usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc | TextureUsage::TransferDst;
    desc.name = name;
    return device.createTexture(desc);
}

Buffer Context::vertexBuffer(const void* data, uint64_t size, const std::string& name) {
    return device.createBuffer({size, BufferUsage::Vertex, name}, data);
}

void Context::run(const std::function<void(CommandList&)>& record) {
    CommandList commands = device.createCommandList("test commands");
    record(commands);
    device.submit(commands);
}

void runCase(const std::function<void(Context&)>& body) {
    LogCapture log;
    Context ctx{Device::create(testDeviceDesc()), &log};
    try {
        body(ctx);
    } catch (...) {
        for (const auto& m : log.messages()) UNSCOPED_INFO(m);
        throw;
    }
    ctx.device.waitIdle();
    const DeviceStats stats = ctx.device.stats();
    for (const auto& m : log.messages()) UNSCOPED_INFO(m);
    for (size_t k = 0; k < stats.live.size(); ++k)
        if (stats.live[k])
            UNSCOPED_INFO(stats.live[k] << " " << toString(static_cast<ObjectKind>(k))
                                        << "(s) outlived the case");
    CHECK(stats.totalLiveObjects() == 0);
    CHECK(stats.validationErrors == 0);
    CHECK(stats.validationWarnings == 0);
}

} // namespace facet::test
