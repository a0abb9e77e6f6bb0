// The GPU side of image-based lighting: a panorama becomes a cube map (with mips), the specular cube
// prefiltered per roughness level, the diffuse cube and the split-sum BRDF table, all by compute passes
// recorded and submitted once per environment (never inside a frame).
#pragma once

#include "facet/device.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/scene_renderer.hpp"

#include <filesystem>
#include <optional>

namespace facet::renderer::detail {

class ImageBasedLighting {
public:
    ImageBasedLighting(Device& device, std::filesystem::path shaderDir);

    // Makes the cubes of `panorama` under `settings`, unless they were made from the same texels and settings
    // last time. Returns whether it prefiltered.
    bool set(const Panorama& panorama, const IblSettings& settings);
    // The wall time of the last prefiltering (record, submit, wait), in milliseconds.
    double prefilterMs() const { return prefilterMs_; }

    const Texture& environment() const { return environment_; } // the panorama as a cube, with mips
    const Texture& specular() const { return specular_; }
    const Texture& diffuse() const { return diffuse_; }
    const Texture& brdfLut() const { return brdfLut_; }
    // KHR_materials_sheen's environment: the cube convolved with the sheen's Charlie lobe per roughness level
    // (as many levels as the specular cube), made by the first call after set(), so that an environment
    // lighting no sheen pays nothing for it. Records, submits and waits: call it outside a frame's passes.
    const Texture& sheen();
    // The panorama's radiance as cumulative distributions over distributionSize() cells (for
    // IblIntegration::BruteForce).
    const Buffer& distribution() const { return distribution_; }
    glm::uvec2 distributionSize() const { return {distributionWidth_, distributionHeight_}; }
    const Sampler& cubeSampler() const { return cubeSampler_; }
    const Sampler& lutSampler() const { return lutSampler_; }
    // The specular cube's last level, which roughness 1 reads.
    float specularLastLevel() const { return float(specular_.desc().mipLevels - 1); }

private:
    void makeBrdfLut(CommandList& commands);
    // Records the prefiltering of `target`'s levels from the environment cube by `pipeline`'s lobe.
    void prefilter(CommandList& commands, const ComputePipeline& pipeline, Texture& target);

    void projectHarmonics(CommandList& commands, uint32_t cubeSize, uint32_t diffuseSize);

    Device& device_;
    ComputePipeline toCube_, downsample_, prefilter_, irradiance_, lut_, harmonics_, harmonicIrradiance_;
    Buffer harmonicCoefficients_; // nine RGB coefficients, as vec4s
    Buffer distribution_;
    uint32_t distributionWidth_ = 0, distributionHeight_ = 0;
    Texture panorama_, environment_, specular_, diffuse_, brdfLut_, sheen_;
    std::filesystem::path shaderDir_;
    std::optional<ComputePipeline> charlie_; // the sheen's prefilter, compiled with the first sheen()
    uint32_t specularSamples_ = 0;
    Sampler panoramaSampler_, cubeSampler_, lutSampler_;
    uint64_t key_ = 0;
    double prefilterMs_ = 0;
};

} // namespace facet::renderer::detail
