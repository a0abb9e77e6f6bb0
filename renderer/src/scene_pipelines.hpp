// The scene's shaders and pipelines, made on first use and kept; each material pipeline comes with the
// (set, binding) of every resource its shader reads, resolved from the reflection once, so that drawing
// looks nothing up by name.
#pragma once

#include "facet/device.hpp"
#include "facet/renderer/material_variant.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "material_slots.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace facet::renderer::detail {

struct BindingSlot {
    uint32_t set = 0, binding = 0;
};

struct MaterialPipeline {
    GraphicsPipeline pipeline;
    std::optional<BindingSlot> camera, lighting, material, objects, instances;
    std::optional<BindingSlot> specularEnvironment, diffuseEnvironment, brdfLut; // IMAGE_BASED_LIGHTING
    std::optional<BindingSlot> environmentCube, environmentDistribution;         // IBL_BRUTE_FORCE
    std::optional<BindingSlot> shadows, shadowMap;                               // SHADOWS
    std::optional<BindingSlot> sheenAlbedo, sheenEnvironment;                    // SHEEN
    std::optional<BindingSlot> transmissionImage;                                // TRANSMISSION
    std::array<std::optional<BindingSlot>, TextureSlotCount> textures;
    uint32_t streams = 0; // bit per Stream the shader reads
};

// A shadow-map pass pipeline (shaders/shadow_depth.glsl): depth only, both faces, biased.
struct ShadowPipeline {
    GraphicsPipeline pipeline;
    std::optional<BindingSlot> camera, objects, instances, material, baseColorMap;
    uint32_t streams = 0;
};

class ScenePipelines {
public:
    ScenePipelines(Device& device, std::filesystem::path shaderDir)
        : device_(device), shaderDir_(std::move(shaderDir)) {}

    // For the forward pass's targets; a change of them drops every pipeline made for the old ones.
    void setTargets(Format color, Format depth, uint32_t samples);
    // Bumped by every setTargets that dropped pipelines: a MaterialPipeline pointer older than it is gone.
    uint64_t generation() const { return generation_; }

    // Compiles the shaders of these variants that are not made yet, in parallel (Device::loadShaders).
    void prepare(const std::vector<MaterialVariant>& variants);
    const MaterialPipeline& material(const MaterialVariant& variant);
    const GraphicsPipeline& tonemap(ToneMapper mapper, Format output);
    // The background pass's, for the forward pass's targets.
    const GraphicsPipeline& sky();
    // The shadow pass's for these shadow_depth.glsl defines and depth bias; the forward targets do not
    // matter to it.
    const ShadowPipeline& shadow(const std::vector<ShaderDefine>& defines, Format depth, float biasConstant,
                                 float biasSlope);

private:
    static std::string shaderKey(const std::string& file, const std::vector<ShaderDefine>& defines);
    const Shader& shader(const std::string& file, const std::vector<ShaderDefine>& defines);

    Device& device_;
    std::filesystem::path shaderDir_;
    Format color_ = Format::Undefined, depth_ = Format::Undefined;
    uint32_t samples_ = 0;
    uint64_t generation_ = 0;
    std::map<std::string, Shader> shaders_;
    std::map<std::string, MaterialPipeline> materials_;
    std::map<std::string, GraphicsPipeline> tonemaps_;
    std::optional<GraphicsPipeline> sky_;
    std::map<std::string, ShadowPipeline> shadows_;
    struct LastTonemap {
        ToneMapper mapper;
        Format output;
        const GraphicsPipeline* pipeline = nullptr;
    } lastTonemap_; // what the previous frame asked for: asking again builds no key
};

} // namespace facet::renderer::detail
