// Dear ImGui drawn through Facet's RHI, on either backend: one shader (shaders/imgui.glsl), vertex and index
// buffers refilled each frame, the font atlas as a texture, ImGui's clip rectangles as scissors, and any
// Facet texture shown by ImGui::Image through textureId().
//
//   ImGui::CreateContext();                              // the application owns the context and its input
//   facet::ui::ImGuiRenderer ui(device);
//   ... ImGui::NewFrame(); widgets; ImGui::Render();
//   ui.render(commands, target, *ImGui::GetDrawData()); // a render pass that draws over target's contents
#pragma once

#include "facet/facet.hpp"

#include <filesystem>
#include <map>

struct ImDrawData;

namespace facet::ui {

class ImGuiRenderer {
public:
    // Builds the current ImGui context's font atlas into a texture (ImGui must have a context); `shaderDir`
    // holds imgui.glsl (Facet's shaders folder).
    ImGuiRenderer(Device& device, const std::filesystem::path& shaderDir);
#ifdef FACET_SHADER_DIR_DEFAULT
    explicit ImGuiRenderer(Device& device) : ImGuiRenderer(device, defaultShaderDir()) {}
#endif
    ~ImGuiRenderer();
    ImGuiRenderer(const ImGuiRenderer&) = delete;
    ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

    // Records ImGui's frame as a render pass over `target` (loaded, not cleared), whose size must be the
    // display's size times its framebuffer scale; a pipeline is made the first time a target format is seen.
    // The vertices and indices are uploaded into one pair of buffers: record one render() per submitted
    // command list (a second into the same list would overwrite the first's). The textures the draw data
    // names must outlive the submission.
    void render(CommandList& commands, Texture& target, const ImDrawData& data);

    // What ImGui::Image takes to show `texture` (sampled with linear filtering, clamped): the handle's
    // address, so the handle must stay where it is (not moved, not in a vector that grows) while ImGui draws
    // it.
    static void* textureId(const Texture& texture);

    // What the last render() drew: for tests and statistics.
    struct Stats {
        uint32_t drawCalls = 0;
        uint32_t vertices = 0;
        uint32_t indices = 0;
        uint32_t clippedAway = 0; // commands whose clip rectangle left nothing of the target
    };
    const Stats& stats() const {
        return stats_;
    }

private:
    const GraphicsPipeline& pipelineFor(Format format);

    Device& device_;
    std::filesystem::path shaderDir_;
    std::map<Format, GraphicsPipeline> pipelines_;
    Texture fontAtlas_;
    Sampler sampler_;
    Buffer vertices_, indices_;
    Stats stats_;
};

} // namespace facet::ui
