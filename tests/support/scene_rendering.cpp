#include "scene_rendering.hpp"

#include "test_context.hpp"

#include <cmath>

namespace facet::test {

RenderedScene renderScene(Backend backend, const renderer::Scene& scene, const renderer::View& view,
                          const renderer::RenderSettings& settings, uint32_t width, uint32_t height,
                          const renderer::Panorama* environment) {
    DeviceDesc desc = testDeviceDesc();
    desc.backend = backend;
    Device device = Device::create(desc);
    RenderedScene result;
    {
        renderer::SceneRenderer sceneRenderer(device,
                                              std::filesystem::path(FACET_TEST_SOURCE_DIR) / "shaders");
        sceneRenderer.setScene(scene);
        if (environment) sceneRenderer.setEnvironment(*environment);
        Texture output =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = width,
                                  .height = height,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "output"});
        CommandList commands = device.createCommandList("frame");
        sceneRenderer.render(commands, output, view, settings);
        device.submit(commands);
        result.output = output.read();
        result.hdr = sceneRenderer.hdrImage().read();
    }
    result.stats = device.stats();
    return result;
}

renderer::RenderSettings environmentOnlySettings() {
    renderer::RenderSettings s;
    s.msaa = 1;
    s.ambient = glm::vec3(0.0f);
    s.defaultLight = false;
    s.background = renderer::Background::Color;
    s.clearColor = glm::vec3(0.0f);
    s.hdrFormat = Format::RGBA32_FLOAT;
    return s;
}

size_t nonFiniteCount(const TextureData& data) {
    size_t bad = 0;
    for (const auto& p : toRGBA32F(data).pixels)
        for (float c : p) bad += !std::isfinite(c);
    return bad;
}

} // namespace facet::test
