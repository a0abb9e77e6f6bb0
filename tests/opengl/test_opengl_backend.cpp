// What only the OpenGL backend has: the program-binary cache.
#include "facet/facet.hpp"
#include "image_compare.hpp"
#include "temp_dir.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace facet;

namespace {

struct Drawn {
    test::Pixel pixel;
    uint32_t programBinaryLoads;
};

// A device over `cacheDir` draws a full-screen quad in one colour with a freshly made program.
Drawn drawWithCache(const std::filesystem::path& cacheDir) {
    DeviceDesc desc = test::testDeviceDesc();
    desc.backend = Backend::OpenGL;
    desc.shaderCompiler.cacheDir = cacheDir;
    Device device = Device::create(desc);
    Shader shader = device.loadShader(std::string(FACET_TEST_SHADER_DIR) + "/solid.glsl");
    GraphicsPipelineDesc p;
    p.shader = &shader;
    p.vertexLayout = {{{8, false}}, {{0, 0, VertexFormat::Float2, 0}}};
    p.colorFormats = {Format::RGBA8_UNORM};
    p.name = "cached program";
    GraphicsPipeline pipeline = device.createGraphicsPipeline(p);
    const float quad[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    Buffer vertices = device.createBuffer({sizeof quad, BufferUsage::Vertex, "quad"}, quad);
    Texture target = device.createTexture({.format = Format::RGBA8_UNORM,
                                           .width = 4,
                                           .height = 4,
                                           .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                           .name = "target"});
    CommandList commands = device.createCommandList("draw");
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &target});
    commands.beginRenderPass(pass);
    commands.bindPipeline(pipeline);
    commands.bindVertexBuffer(0, vertices);
    const float color[4] = {0.0f, 1.0f, 0.0f, 1.0f};
    commands.pushConstants(color, sizeof color);
    commands.draw(6);
    commands.endRenderPass();
    device.submit(commands);
    const Drawn drawn{test::pixelAt(target.read(), 2, 2), device.stats().programBinaryLoads};
    CHECK(device.stats().validationErrors == 0);
    return drawn;
}

std::vector<std::filesystem::path> programEntries(const std::filesystem::path& cacheDir) {
    std::vector<std::filesystem::path> entries;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(cacheDir / "opengl-programs", ec))
        entries.push_back(e.path());
    return entries;
}

} // namespace

TEST_CASE("linked programs persist as program binaries and a corrupt one is relinked", "[opengl][cache]") {
    test::TempDir dir("opengl-test");
    test::LogCapture log;
    const Drawn cold = drawWithCache(dir.path);
    const std::vector<std::filesystem::path> entries = programEntries(dir.path);
    if (entries.empty()) {
        // Reported, not assumed: a driver may offer no binary format.
        WARN("the OpenGL driver offers no program binary format; the cache is off");
        return;
    }
    REQUIRE(entries.size() == 1);
    CHECK(cold.programBinaryLoads == 0);
    CHECK(cold.pixel == test::Pixel{0, 1, 0, 1});

    const Drawn warm = drawWithCache(dir.path);
    CHECK(warm.programBinaryLoads == 1);
    CHECK(warm.pixel == cold.pixel);
    CHECK_FALSE(log.contains("OpenGL program cache entry"));

    const auto size = std::filesystem::file_size(entries[0]);
    SECTION("a flipped byte in the driver's binary") {
        std::fstream f(entries[0], std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(static_cast<std::streamoff>(size - 1));
        const char last = static_cast<char>(f.get());
        f.seekp(static_cast<std::streamoff>(size - 1));
        f.put(static_cast<char>(~last));
    }
    SECTION("a truncated entry") {
        std::filesystem::resize_file(entries[0], size / 2);
    }
    const Drawn relinked = drawWithCache(dir.path);
    CHECK(log.contains("is stale or corrupt, or the driver rejected it; relinking"));
    CHECK(relinked.programBinaryLoads == 0);
    CHECK(relinked.pixel == cold.pixel);
    // Remade from source and stored again: the next start loads it.
    CHECK(drawWithCache(dir.path).programBinaryLoads == 1);
}
