// A program outside Facet's tree that uses the renderer: the built-in default scene, headless, into a PNG,
// with a Dear ImGui window over it where Facet has Facet::ui. It gives SceneRenderer and ImGuiRenderer no
// shader folder, so it proves they find Facet's shaders wherever Facet is.
//   default-scene BACKEND OUT.png
#include <facet/facet.hpp>
#include <facet/renderer/default_scene.hpp>
#include <facet/renderer/scene_renderer.hpp>

#if FACET_CONSUMER_HAS_UI
#include <facet/ui/imgui_renderer.hpp>
#include <imgui.h>
#endif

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
        renderer.render(commands, image, facet::renderer::frameBounds(scene.worldBounds(), 320.0f / 180.0f),
                        {});
#if FACET_CONSUMER_HAS_UI
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::GetIO().DisplaySize = ImVec2(320, 180);
        {
            facet::ui::ImGuiRenderer ui(device);
            ImGui::NewFrame();
            ImGui::SetNextWindowPos(ImVec2(4, 4));
            ImGui::SetNextWindowSize(ImVec2(200, 40)); // an auto-sized window would wait a frame to show
            ImGui::Begin("consumer");
            ImGui::TextUnformatted("drawn by Facet::ui");
            ImGui::End();
            ImGui::Render();
            ui.render(commands, image, *ImGui::GetDrawData());
            device.submit(commands);
        }
        ImGui::DestroyContext();
#else
        device.submit(commands);
#endif
        facet::writePng(argv[2], image.read());
        std::printf("default-scene: %s wrote %s\n", argv[1], argv[2]);
        return 0;
    } catch (const facet::Error& error) {
        std::fprintf(stderr, "default-scene: %s\n", error.what());
        return 1;
    }
}
