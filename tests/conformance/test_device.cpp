// Device-level behaviour: capabilities, GPU timers, command-list life cycle, backend names.
#include "conformance_helpers.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace facet;
using namespace facet::test;

CONFORMANCE_CASE("capabilities describe the device", "[device]") {
    const Capabilities& caps = ctx.device.capabilities();
    CHECK(caps.apiName == (ctx.device.backend() == Backend::OpenGL ? "OpenGL" : "Vulkan"));
    CHECK_FALSE(caps.apiVersion.empty());
    CHECK_FALSE(caps.deviceName.empty());
    CHECK(caps.limits.maxTextureSize2D >= 4096);
    CHECK(caps.limits.maxColorAttachments >= 4);
    CHECK(caps.limits.maxVertexAttributes >= 16);
    CHECK(caps.limits.uniformBufferOffsetAlignment >= 1);
    CHECK(caps.limits.maxPushConstantBytes >= kMaxPushConstantBytes);
    for (Format f : kAllFormats) {
        INFO("format " << toString(f));
        CHECK(caps.supportsSampleCount(f, 1));
    }
    CHECK_FALSE(caps.supportsSampleCount(Format::RGBA8_UNORM, 3));
}

CONFORMANCE_CASE("a GPU timer measures submitted work", "[device][timer]") {
    if (!ctx.device.capabilities().timestamps) {
        WARN("no timestamps on this device");
        REQUIRE_FACET_ERROR(ctx.device.createGpuTimer(), ErrorCode::Unsupported, "timestamps");
        return;
    }
    GpuTimer timer = ctx.device.createGpuTimer("pass");
    REQUIRE_FACET_ERROR(timer.elapsedMilliseconds(), ErrorCode::InvalidUsage, "has not measured");
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 256, 256);
    ctx.run([&](CommandList& cmd) {
        cmd.beginTimer(timer);
        cmd.beginRenderPass(colorPass(target, rgba(1, 0, 0)));
        cmd.endRenderPass();
        cmd.endTimer(timer);
    });
    const double ms = timer.elapsedMilliseconds();
    REQUIRE(std::isfinite(ms));
    REQUIRE(ms >= 0.0);
}

CONFORMANCE_CASE("a submitted command list must be reset before recording again", "[device][commands]") {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4);
    CommandList cmd = ctx.device.createCommandList("reused");
    cmd.beginRenderPass(colorPass(target, rgba(1, 0, 0, 1)));
    REQUIRE_FACET_ERROR(ctx.device.submit(cmd), ErrorCode::InvalidUsage, "open render pass");
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(colorPass(target)), ErrorCode::InvalidUsage,
                        "inside a render pass");
    cmd.endRenderPass();
    ctx.device.submit(cmd);
    REQUIRE(cmd.submitted());
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(colorPass(target)), ErrorCode::InvalidUsage, "already submitted");
    REQUIRE_FACET_ERROR(ctx.device.submit(cmd), ErrorCode::InvalidUsage, "already submitted");
    cmd.reset();
    cmd.beginRenderPass(colorPass(target, rgba(0, 1, 0, 1)));
    cmd.endRenderPass();
    ctx.device.submit(cmd);
    requireImage(target.read(), everywhere(rgba(0, 1, 0, 1)), 0.0f);
}

CONFORMANCE_CASE("render passes of two command lists interleave correctly or are refused",
                 "[device][commands]") {
    Texture first = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4, 1, "first");
    Texture second = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4, 1, "second");
    CommandList a = ctx.device.createCommandList("a");
    CommandList b = ctx.device.createCommandList("b");
    a.beginRenderPass(colorPass(first, rgba(1, 0, 0, 1)));
    try {
        b.beginRenderPass(colorPass(second, rgba(0, 0, 1, 1)));
        b.endRenderPass();
        ctx.device.submit(b);
    } catch (const Error& e) {
        // OpenGL runs commands as they are recorded and refuses this rather than mixing the two passes'
        // state.
        INFO(e.what());
        REQUIRE(e.code() == ErrorCode::Unsupported);
        CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("cannot interleave"));
        b.reset();
        a.endRenderPass();
        ctx.device.submit(a);
        requireImage(first.read(), everywhere(rgba(1, 0, 0, 1)), 0.0f);
        return;
    }
    a.endRenderPass();
    ctx.device.submit(a);
    requireImage(first.read(), everywhere(rgba(1, 0, 0, 1)), 0.0f);
    requireImage(second.read(), everywhere(rgba(0, 0, 1, 1)), 0.0f);
}

CONFORMANCE_CASE("render passes reject attachments that cannot work together", "[device][validation]") {
    Texture small = ctx.renderTarget(Format::RGBA8_UNORM, 4, 4, 1, "small");
    Texture large = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8, 1, "large");
    Texture sampledOnly = ctx.device.createTexture({.width = 4, .height = 4, .name = "sampled only"});
    Texture depth = ctx.renderTarget(Format::D32_FLOAT, 4, 4, 1, "depth");
    CommandList cmd = ctx.device.createCommandList();
    RenderPassDesc mixed;
    mixed.colors = {{.texture = &small}, {.texture = &large}};
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(mixed), ErrorCode::InvalidArgument, "unlike the others");
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(colorPass(sampledOnly)), ErrorCode::InvalidUsage,
                        "without TextureUsage::RenderTarget");
    REQUIRE_FACET_ERROR(cmd.beginRenderPass(colorPass(depth)), ErrorCode::InvalidArgument,
                        "has the depth format");
    REQUIRE_FACET_ERROR(depth.upload(nullptr, 3), ErrorCode::InvalidArgument, "holds 64");
    ctx.device.submit(cmd);
}

CONFORMANCE_CASE("backend names parse, and unknown ones list the valid names", "[device]") {
    CHECK(parseBackend("opengl") == Backend::OpenGL);
    CHECK(parseBackend("GL") == Backend::OpenGL);
    CHECK(parseBackend("vulkan") == Backend::Vulkan);
    CHECK(parseBackend("vk") == Backend::Vulkan);
    REQUIRE_FACET_ERROR(parseBackend("metal"), ErrorCode::InvalidArgument,
                        "valid names are opengl (or gl) and vulkan (or vk)");
}

CONFORMANCE_CASE("resources destroyed right after the submission that uses them stay valid for it",
                 "[device][lifetime]") {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 8, 8);
    {
        Shader shader = ctx.shader("solid.glsl");
        GraphicsPipeline pipeline =
            ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, positions3D()));
        std::vector<Vec3> quad;
        for (const Vec2& v : kFullscreenQuad) quad.push_back({v.x, v.y, 0});
        Buffer vbo = ctx.vertexBuffer(quad.data(), quad.size() * sizeof(Vec3));
        CommandList cmd = ctx.device.createCommandList("short-lived");
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        cmd.pushConstants(rgba(0, 1, 1, 1));
        cmd.draw(6);
        cmd.endRenderPass();
        ctx.device.submit(cmd);
        // Everything the submission uses dies here, before the GPU is known to be done with it.
    }
    REQUIRE(ctx.device.stats().totalLiveObjects() == 1);
    requireImage(target.read(), everywhere(rgba(0, 1, 1, 1)), 0.0f);
}

CONFORMANCE_CASE("thousands of draws with fresh bindings in one command list", "[device][bindings]") {
    // Each draw rebinds its texture, so backends that allocate descriptors per draw must grow their pools.
    Shader shader = ctx.shader("textured.glsl");
    struct TexturedVertex {
        Vec2 position, uv;
    };
    VertexLayout layout;
    layout.buffers = {{sizeof(TexturedVertex), false}};
    layout.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float2, 8}};
    GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, layout));
    constexpr uint32_t kSide = 64;
    std::vector<TexturedVertex> vertices;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x)
            for (const Vec2& v : pixelRect(float(x), float(y), float(x + 1), float(y + 1), kSide, kSide))
                vertices.push_back({v, {0.5f, 0.5f}});
    Buffer vbo = ctx.vertexBuffer(vertices.data(), vertices.size() * sizeof(TexturedVertex));
    const uint8_t red[] = {255, 0, 0, 255}, blue[] = {0, 0, 255, 255};
    Texture redTexture = ctx.device.createTexture({.name = "red"});
    Texture blueTexture = ctx.device.createTexture({.name = "blue"});
    redTexture.upload(red, 4);
    blueTexture.upload(blue, 4);
    Sampler sampler = ctx.device.createSampler(
        {.minFilter = Filter::Nearest, .magFilter = Filter::Nearest, .mipFilter = MipFilter::None});
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, kSide, kSide);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        cmd.bindVertexBuffer(0, vbo);
        for (uint32_t i = 0; i < kSide * kSide; ++i) {
            cmd.bindTexture("image", (i % 3 == 0) ? redTexture : blueTexture, sampler);
            cmd.draw(6, 1, i * 6);
        }
        cmd.endRenderPass();
    });
    requireImage(
        target.read(),
        [](uint32_t x, uint32_t y) {
            return ((y * kSide + x) % 3 == 0) ? rgba(1, 0, 0, 1) : rgba(0, 0, 1, 1);
        },
        0.0f);
}

CONFORMANCE_CASE("validation follows DeviceDesc, else FACET_VALIDATION, else the build", "[device]") {
    CHECK(ctx.device.validationEnabled()); // the tests ask for it
    const char* previous = std::getenv("FACET_VALIDATION");
    const std::string saved = previous ? previous : "";
    struct Restore {
        const char* previous;
        std::string saved;
        ~Restore() { previous ? setenv("FACET_VALIDATION", saved.c_str(), 1) : unsetenv("FACET_VALIDATION"); }
    } restore{previous, saved};
    DeviceDesc desc = testDeviceDesc();
    desc.validation.reset();
    setenv("FACET_VALIDATION", "0", 1);
    CHECK_FALSE(Device::create(desc).validationEnabled());
    setenv("FACET_VALIDATION", "1", 1);
    CHECK(Device::create(desc).validationEnabled());
    desc.validation = false; // an explicit choice wins over the variable
    CHECK_FALSE(Device::create(desc).validationEnabled());
    desc.validation.reset();
    setenv("FACET_VALIDATION", "maybe", 1);
    REQUIRE_FACET_ERROR(Device::create(desc), ErrorCode::InvalidArgument,
                        "FACET_VALIDATION='maybe': use 0 (off) or 1 (on)");
    unsetenv("FACET_VALIDATION");
#ifdef NDEBUG
    CHECK_FALSE(Device::create(desc).validationEnabled()); // an optimised build
#else
    CHECK(Device::create(desc).validationEnabled()); // a debug build
#endif
}

CONFORMANCE_CASE("loadShaders compiles several shaders at once and gives each its own reflection",
                 "[device][shaders]") {
    const std::string dir = FACET_TEST_SHADER_DIR;
    const std::vector<Device::ShaderRequest> requests = {
        {dir + "/solid.glsl", {}}, {dir + "/textured.glsl", {{"ARRAY"}}}, {dir + "/compute_fill.glsl", {}}};
    const double compiledBefore = ctx.device.stats().shaderCompileMs;
    const std::vector<Shader> shaders = ctx.device.loadShaders(requests);
    REQUIRE(shaders.size() == 3);
    for (size_t i = 0; i < shaders.size(); ++i)
        CHECK(shaders[i].reflection() ==
              ctx.shader(requests[i].file.filename().string(), requests[i].defines).reflection());
    CHECK(ctx.device.stats().shaderCompileMs > compiledBefore);
    // One broken source among good ones: its error, at its line, once every compile has finished.
    const std::filesystem::path broken =
        std::filesystem::temp_directory_path() / "facet-broken-parallel.glsl";
    std::ofstream(broken) << "#shader vert\nvoid main() { gl_Position = vec4(missing); }\n";
    REQUIRE_THROWS_WITH(ctx.device.loadShaders({{dir + "/solid.glsl", {}}, {broken, {}}}),
                        Catch::Contains("facet-broken-parallel.glsl:2: error: 'missing'"));
    std::filesystem::remove(broken);
}
