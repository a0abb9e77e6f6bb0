// The CPU ground truth: the same scene, camera, lights, materials and textures as SceneRenderer, rendered in
// double precision by casting rays against the triangles (through a BVH) with stratified supersampling, and
// shaded with reference_brdf.hpp — no code shared with the shaders.
//
// What it models: the glTF BRDF per light, the ambient term times occlusion, emission, base-colour and vertex
// colours, morph targets and skins (each vertex morphed in bind space, then moved by its weighted joint
// matrices, in double), normal maps (supplied tangents, else the triangle's own UV frame), alpha MASK (rays
// pass where alpha is below the cutoff) and BLEND (composited front to back along the ray), single-sided
// culling, and an environment's light integrated by Monte Carlo: directions drawn from the panorama's power
// and from the BRDF, combined by multiple importance sampling (power heuristic), through the glTF BRDF plus
// the Kulla-Conty multiple-scattering lobe the GPU's energy compensation stands for, optionally shadowed by
// the scene (any triangle blocks: masked and blended ones too). No prefiltering, no split sum: the integral
// the GPU approximates; and shadow rays toward punctual lights, blocked as the GPU's shadow maps are (opaque
// and masked surfaces above their cutoff, either face; blended ones cast none), but exactly: no map
// resolution, bias or filter. What it does not: texture filtering beyond bilinear sampling of the base level
// (supersampling integrates the rest), anything the forward pass does not do.
#pragma once

#include "facet/image.hpp"
#include "facet/renderer/scene.hpp"
#include "facet/renderer/scene_renderer.hpp"

namespace facet::renderer {

struct ReferenceSettings {
    uint32_t width = 0, height = 0;
    uint32_t samplesPerPixel = 64; // rounded down to a square: stratified in an n x n grid
    glm::dvec3 ambient{0.08};
    bool defaultLight = true;
    bool shadows = true;                      // punctual lights cast shadows (RenderSettings::shadows)
    glm::dvec3 background{0.02, 0.02, 0.025}; // the GPU renderer's clear colour
    // Image-based light from this panorama (none when null), scaled and turned as RenderSettings does.
    const Panorama* environment = nullptr;
    double environmentIntensity = 1.0, environmentRotation = 0.0;
    bool environmentBackground =
        false;                      // rays that leave the scene see the environment instead of `background`
    bool environmentShadows = true; // the scene blocks environment light (the GPU's split sum does not)
    uint32_t environmentSamples =
        2; // pairs of (environment, BRDF) directions per shading point and pixel sample
};

// Linear HDR radiance, rows from the top.
ImageRGBA32F renderReference(const Scene& scene, const View& view, const ReferenceSettings& settings);

// The GPU renderer's tone mapping and sRGB encoding in C++, for comparing tone-mapped images.
ImageRGBA32F toneMap(const ImageRGBA32F& hdr, ToneMapper mapper, float exposure);

// Portable float map (little-endian, rows from the bottom as the format wants).
void writePfm(const std::filesystem::path& path, const ImageRGBA32F& image);

} // namespace facet::renderer
