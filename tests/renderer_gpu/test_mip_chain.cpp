// The scene textures' mip levels, made on the CPU (renderer/src/mip_chain.cpp), against what each backend's
// generateMips makes of the same image: the renderer stopped using the GPU's levels, not their values.
#include "facet/facet.hpp"
#include "mip_chain.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

using namespace facet;

TEST_CASE("CPU mip levels of sRGB and linear textures match generateMips on both backends",
          "[renderer-gpu][mip]") {
    constexpr uint32_t kWidth = 64, kHeight = 32;
    std::mt19937 random(20261219);
    std::vector<uint8_t> image(size_t(kWidth) * kHeight * 4);
    for (uint8_t& v : image) v = uint8_t(random());
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (const bool srgb : {true, false}) {
            INFO(toString(backend) << (srgb ? ", sRGB" : ", linear"));
            DeviceDesc desc = test::testDeviceDesc();
            desc.backend = backend;
            Device device = Device::create(desc);
            Texture texture = device.createTexture(
                {.format = srgb ? Format::RGBA8_SRGB : Format::RGBA8_UNORM,
                 .width = kWidth,
                 .height = kHeight,
                 .mipLevels = kAllMips,
                 .usage = TextureUsage::Sampled | TextureUsage::TransferSrc | TextureUsage::TransferDst,
                 .name = "noise"});
            texture.upload(image.data(), image.size());
            CommandList commands = device.createCommandList("mips");
            commands.generateMips(texture);
            device.submit(commands);
            device.waitIdle();
            // Each level from the GPU's level above it (one step of each filter), and the whole chain from
            // the image (where each side's rounding accumulates).
            auto largestDifference = [](const std::vector<uint8_t>& a, const TextureData& b) {
                REQUIRE(b.bytes.size() == a.size());
                int largest = 0;
                for (size_t i = 0; i < a.size(); ++i)
                    largest =
                        std::max(largest, std::abs(int(a[i]) - int(std::to_integer<uint8_t>(b.bytes[i]))));
                return largest;
            };
            std::vector<uint8_t> chain = image, above = image;
            int step = 0, drift = 0;
            for (uint32_t mip = 1; mip < texture.desc().mipLevels; ++mip) {
                const uint32_t w = texture.width(mip - 1), h = texture.height(mip - 1);
                chain = renderer::detail::halveRgba8(chain, w, h, srgb);
                const TextureData gpu = texture.read(mip);
                step =
                    std::max(step, largestDifference(renderer::detail::halveRgba8(above, w, h, srgb), gpu));
                drift = std::max(drift, largestDifference(chain, gpu));
                above.assign(reinterpret_cast<const uint8_t*>(gpu.bytes.data()),
                             reinterpret_cast<const uint8_t*>(gpu.bytes.data()) + gpu.bytes.size());
            }
            std::printf("%s, %s: CPU mips against generateMips, one level %d/255, the whole chain %d/255\n",
                        toString(backend), srgb ? "sRGB" : "linear", step, drift);
            // One step: each side rounds once (the CPU to nearest, in 16 bits of linear light for sRGB).
            CHECK(step <= 1);
            CHECK(drift <= 2);
            CHECK(device.stats().validationErrors == 0);
        }
}
