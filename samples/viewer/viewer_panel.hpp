// facet-viewer's panel, drawn with Dear ImGui: what the device and the renderer are doing, and what a user
// changes while looking (settings, camera, animation, variant, materials).
#pragma once

#include "facet/facet.hpp"
#include "facet/renderer/scene_renderer.hpp"

#include <array>
#include <string>
#include <vector>

namespace viewer {

// The last frames' CPU and GPU times, for the panel's plots.
class FrameHistory {
public:
    static constexpr size_t kFrames = 120;
    void add(float cpuMs, float gpuMs);
    const float* cpu() const { return cpu_.data(); }
    const float* gpu() const { return gpu_.data(); }
    // Where the oldest entry is, as ImGui::PlotLines's offset takes it.
    int offset() const { return static_cast<int>(next_); }
    float meanCpu() const;
    float meanGpu() const;
    size_t count() const { return count_; }

private:
    std::array<float, kFrames> cpu_{}, gpu_{};
    size_t next_ = 0, count_ = 0;
};

// What the panel shows and edits; the viewer owns all of it.
struct PanelState {
    // Shown.
    std::string backend, device, sceneName;
    std::string message; // the last load error or screenshot, shown until the next one
    bool messageIsError = false;
    std::vector<uint32_t> msaaCounts; // what the device offers for the HDR target
    uint32_t framesInFlight = 1;
    facet::renderer::FrameStats stats;
    FrameHistory history;
    // Edited.
    facet::renderer::RenderSettings* settings = nullptr;
    facet::renderer::Scene* scene = nullptr;
    int* camera = nullptr;            // -1: the orbit camera
    std::string* animation = nullptr; // an index, "none" or "all"
    bool* paused = nullptr;
    std::string* variant = nullptr;
    std::string* environment = nullptr;    // "default", "none" or a file
    std::vector<std::string> environments; // what the environment list offers
};

// What the user asked for in this frame, for the viewer to carry out.
struct PanelActions {
    bool frameModel = false;
    bool screenshot = false;
    bool animationChanged = false;
    bool variantChanged = false;
    bool environmentChanged = false;
};

class ViewerPanel {
public:
    // Between ImGui::NewFrame and ImGui::Render. Material edits touch the scene.
    PanelActions draw(PanelState& state);

private:
    void sceneTree(PanelState& state, int node);
    void materialInspector(PanelState& state);
    int selectedNode_ = -1;
};

} // namespace viewer
