// The shaders' numerics on both backends: the BRDF against the CPU reference, and a scene built to break
// them.
#include "facet/facet.hpp"
#include "facet/renderer/reference_brdf.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

using namespace facet;

namespace {

DeviceDesc deviceFor(Backend backend) {
    DeviceDesc desc = test::testDeviceDesc();
    desc.backend = backend;
    desc.shaderCompiler.includeDirs.push_back(std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
    return desc;
}

} // namespace

TEST_CASE("the shaders' BRDF matches the double-precision reference within 1e-3 on both backends",
          "[stability][gpu]") {
    constexpr uint32_t kWidth = 16 * 8, kHeight = 16 * 4 * 2;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Device device = Device::create(deviceFor(backend));
        TextureData grid;
        {
            Shader shader =
                device.loadShader(std::string(FACET_SOURCE_DIR) + "/tests/stability/shaders/brdf_grid.glsl");
            GraphicsPipelineDesc desc;
            desc.shader = &shader;
            desc.colorFormats = {Format::RGBA32_FLOAT};
            desc.name = "brdf grid";
            GraphicsPipeline pipeline = device.createGraphicsPipeline(desc);
            Texture target =
                device.createTexture({.format = Format::RGBA32_FLOAT,
                                      .width = kWidth,
                                      .height = kHeight,
                                      .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                      .name = "grid"});
            CommandList commands = device.createCommandList();
            RenderPassDesc pass;
            pass.colors.push_back({.texture = &target});
            commands.beginRenderPass(pass);
            commands.bindPipeline(pipeline);
            commands.draw(3);
            commands.endRenderPass();
            device.submit(commands);
            grid = target.read();
        }
        const ImageRGBA32F gpu = toRGBA32F(grid);
        double worst = 0, worstValue = 0;
        uint32_t compared = 0;
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x) {
                const double NdotV = ((x / 8) + 0.5) / 16.0, roughness = double(x % 8) / 7.0;
                const uint32_t row = y / 2;
                const double NdotL = ((row / 4) + 0.5) / 16.0, azimuth = double(row % 4) * 0.785398,
                             metallic = double(y % 2);
                const double s = std::sqrt(1 - NdotL * NdotL);
                const glm::dvec3 exact = renderer::reference::brdfTimesCosine(
                    glm::dvec3(0, 0, 1), glm::dvec3(std::sqrt(1 - NdotV * NdotV), 0, NdotV),
                    glm::dvec3(s * std::cos(azimuth), s * std::sin(azimuth), NdotL),
                    glm::dvec3(0.9, 0.5, 0.1), metallic, roughness);
                for (int c = 0; c < 3; ++c) {
                    // Relative error where the value is meaningful; below 1e-4 radiance per unit irradiance,
                    // the absolute error is what counts, scaled the same way.
                    const double error =
                        std::abs(double(gpu.at(x, y)[c]) - exact[c]) / std::max(exact[c], 1e-4);
                    if (error > worst) worst = error, worstValue = exact[c];
                    ++compared;
                }
            }
        std::printf(
            "%s: BRDF over %u grid values, largest relative error against fp64 %.3g (at a value of %.3g)\n",
            toString(backend), compared, worst, worstValue);
        CHECK(worst <= 1e-3);
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
    }
}
