// The frame's shadow maps: which lights get which layers of one depth array, each layer's light view
// (cascades fitted to the camera's view and the scene's bounds and snapped to whole texels, spot and point
// perspectives from the light), the casters each layer sees, and the depth passes that draw them.
#pragma once

#include "draw_list.hpp"
#include "facet/device.hpp"
#include "facet/renderer/scene_lights.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "gpu_layouts.hpp"
#include "gpu_scene.hpp"
#include "scene_pipelines.hpp"
#include "visible_set.hpp"

#include <array>
#include <optional>
#include <vector>

namespace facet::renderer::detail {

// A layer's light view, as a View for culling and its world -> clip matrix for drawing and lookups.
struct ShadowLayer {
    View view;
    glm::mat4 viewProjection{1.0f};
    glm::vec4 texel{0.0f}; // as ShadowData::layerTexel
};

// The layers `lights` get under `settings`, in light order while kMaxShadowLayers last: the first directional
// light its cascades, each spot light one layer, each point light six. `firstLayer[i]` is light i's first
// layer, -1 for lights without. Cascades cover the view depths `receiverDepths` (near, far) spans, and in
// the light's direction all of `scene`; `splits` receives their far view depths. Reuses `out`'s storage.
void planShadowLayers(const std::vector<WorldLight>& lights, const View& view, const Bounds& scene,
                      glm::vec2 receiverDepths, const ShadowSettings& settings, std::vector<ShadowLayer>& out,
                      std::array<int, kMaxLights>& firstLayer, glm::vec4& splits);

// Throws InvalidArgument naming the setting the renderer cannot honour on this device.
void checkShadowSettings(const ShadowSettings& settings, const Capabilities& caps);

class ShadowMaps {
public:
    explicit ShadowMaps(Device& device);
    // A new scene: batch pipelines are chosen again.
    void forgetScene();

    // Plans the frame's layers, writes each light's first layer into `lightData[i].cone.z` and the lookup
    // block, and culls every layer's casters. Returns the number of layers (0: nothing casts this frame).
    uint32_t prepare(const std::vector<WorldLight>& lights, const View& view, const Scene& scene,
                     const DrawList& list, const ShadowSettings& settings, bool instancing,
                     LightData* lightData);
    // Each batch's shadow pipeline (none for blended ones); recomputed when the scene or the bias changes.
    void choosePipelines(const Scene& scene, const DrawList& list, ScenePipelines& pipelines,
                         const ShadowSettings& settings);
    // The depth passes of the prepared layers.
    void record(CommandList& cmd, const DrawList& list, const GpuScene& gpu, const Buffer& camera,
                FrameStats& stats);

    const Texture& map() const { return map_; }
    const Sampler& sampler() const { return sampler_; }
    const Buffer& uniforms() const { return uniforms_; }

    static constexpr Format kDepthFormat = Format::D32_FLOAT;

private:
    void ensureMap(uint32_t size, uint32_t layers);

    Device& device_;
    Texture map_;
    Sampler sampler_;
    Buffer uniforms_;
    ShadowData lastData_{};
    bool dataWritten_ = false;
    std::vector<ShadowLayer> layers_;
    std::array<VisibleSet, kMaxShadowLayers> casters_;
    std::array<uint32_t, kMaxShadowLayers> firstId_{}; // each layer's ids start here in `ids_`
    std::vector<uint32_t> ids_;
    InstanceBuffer instances_;
    // What each layer holds: a layer whose matrix, scene revision and bias are those it was drawn with is
    // kept (casters cannot move without a new revision), so that lights and scenes that stand still cost no
    // depth pass. `pending_` is this frame's, committed as record() draws it.
    struct LayerContent {
        glm::mat4 viewProjection;
        uint64_t revision;
        float biasConstant, biasSlope;
        bool operator==(const LayerContent&) const = default;
    };
    std::array<std::optional<LayerContent>, kMaxShadowLayers> drawn_;
    std::array<LayerContent, kMaxShadowLayers> pending_{};
    std::array<bool, kMaxShadowLayers> kept_{};
    RenderPassDesc pass_;
    // Chosen for this scene revision and bias.
    std::vector<const ShadowPipeline*> batchPipelines_;
    uint64_t chosenRevision_ = ~0ull;
    float chosenBias_[2] = {0, 0};
};

} // namespace facet::renderer::detail
