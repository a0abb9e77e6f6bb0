// The drawstress workload (shared/notes/bench-workloads.md), through Facet and through raw OpenGL and Vulkan,
// to measure what Facet's RHI costs per draw.
#pragma once

#include "facet/facet.hpp"
#include "timing.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet::bench {

struct DrawstressWorkload {
    uint32_t draws = 0;
    bool noFragments = false;
    std::vector<float> vertices;    // 24 vertices of position (3), uv (2), brightness (1): a 24-byte stride
    std::vector<uint16_t> indices;  // 36, clockwise front faces
    std::vector<glm::vec4> perDraw; // offset (xyz) and brightness (w), one per draw
    std::array<std::vector<uint8_t>, 3> textures; // 8x8 RGBA8 each
    static constexpr uint32_t kWidth = 1280, kHeight = 720;
};

DrawstressWorkload makeDrawstress(uint32_t draws, bool noFragments);
// The orbiting camera's view-projection for a frame.
glm::mat4 drawstressCamera(uint32_t frame);

// The frame times, and the last frame's colour image (RGBA8, rows top to bottom) to check that Facet and a
// baseline drew the same picture.
struct DrawstressResult {
    FrameTimes times;
    std::vector<uint8_t> image;
};

DrawstressResult runDrawstressFacet(Backend backend, const DrawstressWorkload& w, uint32_t warmup,
                                    uint32_t frames, const std::filesystem::path& shaderDir);
// How a raw OpenGL baseline feeds each draw its 16 bytes: glUniform4fv into a default-block uniform (as
// sokol_gfx and LLGL do), or glBindBufferRange of a uniform buffer filled once (the shader's PER_DRAW_BLOCK
// variant).
enum class RawGlPerDraw : uint8_t { Uniform, BufferRange };
const char* toString(RawGlPerDraw variant);
// Raw OpenGL 4.5 through its own EGL context, with the GLSL Facet's shader pipeline makes of the same source.
DrawstressResult runDrawstressRawGl(const DrawstressWorkload& w, uint32_t warmup, uint32_t frames,
                                    const CompiledShader& shader, RawGlPerDraw variant);
// Raw Vulkan 1.3 through its own instance and device (chosen by Facet's rule), with Facet's SPIR-V.
DrawstressResult runDrawstressRawVulkan(const DrawstressWorkload& w, uint32_t warmup, uint32_t frames,
                                        const CompiledShader& shader);
// The fraction of pixels whose channels differ by more than 1/255 between two such images.
double imageMismatch(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

} // namespace facet::bench
