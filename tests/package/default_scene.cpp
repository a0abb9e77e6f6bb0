// A program outside Facet's tree that uses the renderer: the built-in default scene, headless, into a PNG. It
// gives SceneRenderer no shader folder, so it proves the renderer finds its own shaders wherever Facet is.
//   default-scene BACKEND OUT.png
#include <facet/facet.hpp>
#include <facet/renderer/default_scene.hpp>
#include <facet/renderer/scene_renderer.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: default-scene opengl|vulkan OUT.png\n");
        return 2;
    }
    try {
        facet::Device device = facet::Device::create({.backend = facet::parseBackend(argv[1])});
        facet::renderer::SceneRenderer renderer(device);
        const facet::renderer::Scene scene = facet::renderer::makeDefaultScene();
        renderer.setScene(scene);
        facet::Texture image = device.createTexture(
            {.format = facet::Format::RGBA8_SRGB,
             .width = 320,
             .height = 180,
             .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
             .name = "default scene"});
        facet::CommandList commands = device.createCommandList("frame");
        renderer.render(commands, image, facet::renderer::frameBounds(scene.worldBounds(), 320.0f / 180.0f), {});
        device.submit(commands);
        facet::writePng(argv[2], image.read());
        std::printf("default-scene: %s wrote %s\n", argv[1], argv[2]);
        return 0;
    } catch (const facet::Error& error) {
        std::fprintf(stderr, "default-scene: %s\n", error.what());
        return 1;
    }
}
