// What only the Vulkan backend has: the persisted pipeline cache and device selection.
#include "facet/facet.hpp"
#include "temp_dir.hpp"
#include "test_context.hpp"
#include "vk_common.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace facet;

namespace {

std::filesystem::path pipelineCacheFile(const std::filesystem::path& dir) {
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().filename().string().rfind("vulkan-pipelines-", 0) == 0) return e.path();
    return {};
}

void makePipeline(const std::filesystem::path& cacheDir, test::LogCapture& log) {
    DeviceDesc desc = test::testDeviceDesc();
    desc.backend = Backend::Vulkan;
    desc.shaderCompiler.cacheDir = cacheDir;
    Device device = Device::create(desc);
    Shader shader = device.loadShader(std::string(FACET_TEST_SHADER_DIR) + "/solid.glsl");
    GraphicsPipelineDesc p;
    p.shader = &shader;
    p.vertexLayout = {{{12, false}}, {{0, 0, VertexFormat::Float3, 0}}};
    p.colorFormats = {Format::RGBA8_UNORM};
    p.name = "cached";
    GraphicsPipeline pipeline = device.createGraphicsPipeline(p);
    CHECK(device.stats().validationErrors == 0);
    CHECK(device.stats().validationWarnings == 0);
    (void)log;
}

} // namespace

TEST_CASE("the pipeline cache persists beside the shader cache and a corrupt file is discarded",
          "[vulkan][cache]") {
    test::TempDir dir("vulkan-test");
    test::LogCapture log;
    makePipeline(dir.path, log);
    const std::filesystem::path file = pipelineCacheFile(dir.path);
    REQUIRE_FALSE(file.empty());
    const auto size = std::filesystem::file_size(file);
    // Facet's header (magic, 32-digit key, checksum), then at least the driver's 32 bytes.
    constexpr std::streamoff kFacetHeader = 8 + 32 + 8;
    REQUIRE(size >= kFacetHeader + 32);
    makePipeline(dir.path, log);
    CHECK_FALSE(log.contains("stale or corrupt"));

    SECTION("a flipped byte in the driver's data") {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(size - 1));
        f.put('\x5a' ^ static_cast<char>(size));
    }
    SECTION("a truncated file") {
        std::filesystem::resize_file(file, size / 2);
    }
    SECTION("another device's cache UUID") {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(kFacetHeader + 16);
        f.write("0123456789abcdef", 16);
    }
    makePipeline(dir.path, log);
    CHECK(log.contains("stale or corrupt; discarded"));
    REQUIRE(std::filesystem::file_size(pipelineCacheFile(dir.path)) >= kFacetHeader + 32);
}

TEST_CASE("FACET_VK_DEVICE picks a device by index or name, and a wrong one lists the devices",
          "[vulkan][device]") {
    DeviceDesc desc = test::testDeviceDesc();
    desc.backend = Backend::Vulkan;
    std::string firstName;
    {
        setenv("FACET_VK_DEVICE", "0", 1);
        Device device = Device::create(desc);
        firstName = device.capabilities().deviceName;
    }
    setenv("FACET_VK_DEVICE", firstName.substr(0, 4).c_str(), 1);
    CHECK(Device::create(desc).capabilities().deviceName == firstName);
    setenv("FACET_VK_DEVICE", "no-such-gpu", 1);
    try {
        Device::create(desc);
        FAIL("a device that does not exist was created");
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::BackendUnavailable);
        CHECK_THAT(std::string(e.what()),
                   Catch::Matchers::Contains("FACET_VK_DEVICE='no-such-gpu' names no usable device"));
        CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("0: " + firstName));
    }
    unsetenv("FACET_VK_DEVICE");
}

TEST_CASE("out-of-memory and device-lost results are errors the application can tell apart",
          "[vulkan][errors]") {
    // lavapipe cannot be made to lose its device, so the mapping every Vulkan call goes through is tested.
    auto codeOf = [](VkResult result) {
        try {
            vk::check(result, "vkQueueSubmit");
        } catch (const Error& e) {
            CHECK_THAT(std::string(e.what()),
                       Catch::Matchers::Contains("vkQueueSubmit failed with VK_ERROR_"));
            return e.code();
        }
        FAIL("no error");
        return ErrorCode::InvalidArgument;
    };
    CHECK(codeOf(VK_ERROR_OUT_OF_DEVICE_MEMORY) == ErrorCode::OutOfMemory);
    CHECK(codeOf(VK_ERROR_OUT_OF_HOST_MEMORY) == ErrorCode::OutOfMemory);
    CHECK(codeOf(VK_ERROR_DEVICE_LOST) == ErrorCode::DeviceLost);
    CHECK(codeOf(VK_ERROR_INITIALIZATION_FAILED) == ErrorCode::DeviceFailure);
}
