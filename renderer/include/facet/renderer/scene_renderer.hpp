// The forward renderer: uploads a Scene once (buffers, textures, samplers, per-instance transforms), then
// draws it into an HDR target (MSAA when asked), resolves, and tone maps into the output texture. Opaque
// first, then alpha-masked, then blended back to front; the visible instances of one primitive and material
// are one instanced draw. After the first frame of a scene, a frame allocates nothing and submits nothing of
// its own.
#pragma once

#include "facet/device.hpp"
#include "facet/program_paths.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/material_variant.hpp"
#include "facet/renderer/scene.hpp"

#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace facet::renderer {

enum class ToneMapper : uint8_t { None, KhronosNeutral, Aces };
ToneMapper parseToneMapper(const std::string& name); // "none", "neutral", "aces"
const char* toString(ToneMapper toneMapper);         // the name parseToneMapper takes

// What lies behind the scene: the environment itself, a blurred level of it, or the clear colour.
enum class Background : uint8_t { Environment, Blurred, Color };
Background parseBackground(const std::string& name); // "environment", "blurred", "color"
const char* toString(Background background);         // the name parseBackground takes

// How the environment's light is integrated per pixel: from the prefiltered cubes and the BRDF table (the
// split-sum approximation, the default), or by sampling the environment per pixel (many times slower; for
// measuring what the split sum costs in accuracy).
enum class IblIntegration : uint8_t { SplitSum, BruteForce };
IblIntegration parseIblIntegration(const std::string& name); // "split-sum", "brute-force"
const char* toString(IblIntegration integration);            // the name parseIblIntegration takes

// How the diffuse cube is made: from the environment's projection onto nine spherical harmonics (the default:
// as close to the CPU reference as the Lambert cube, within 0.2 dB on every shared environment, and cheaper
// to make), or by cosine-weighted sampling of the environment (a prefiltered Lambert cube).
enum class DiffuseIrradiance : uint8_t { LambertCube, SphericalHarmonics };
DiffuseIrradiance parseDiffuseIrradiance(const std::string& name); // "cube", "sh9"
const char* toString(DiffuseIrradiance irradiance);                // the name parseDiffuseIrradiance takes

// How an environment is turned into light (docs/pbr.md; facet-bench measures what each costs and gains).
struct IblSettings {
    uint32_t cubeSize = 0;       // the environment cube's face; 0: a quarter of the panorama's width, 16-512
    uint32_t specularSize = 128; // level 0 of the prefiltered specular cube, whose levels go down to 4 texels
    uint32_t specularSamples = 64; // GGX samples per texel and level (filtered importance sampling)
    uint32_t diffuseSize = 32;     // the diffuse (irradiance) cube's face
    uint32_t diffuseSamples = 256; // cosine-weighted samples per texel (LambertCube)
    DiffuseIrradiance diffuse = DiffuseIrradiance::SphericalHarmonics;
};

// Shadow maps of the frame's punctual lights (docs/pbr.md, "Shadows"): the first directional light gets
// cascades fitted to the view and the scene, each spot light one perspective map, each point light a cube
// map of six faces; all of them layers of one depth array, in light order, while layers last.
struct ShadowSettings {
    uint32_t mapSize = 1024; // texels on a side of every layer; at most Limits::maxTextureSize2D
    uint32_t cascades = 3;   // of the directional light, 1 to kMaxShadowCascades
    // Percentage-closer filtering: (2 filterRadius + 1)^2 bilinear comparisons a texel apart, so radius 1 is
    // a 4x4-texel footprint; 0 is one bilinear comparison.
    uint32_t filterRadius = 1;
    float depthBiasConstant = 2.0f;   // in the depth format's smallest step
    float depthBiasSlope = 2.0f;      // times the polygon's depth slope
    float normalOffset = 1.5f;        // receivers are looked up this many shadow texels along their normal
    float cascadeSplitLambda = 0.75f; // 0: uniform splits, 1: logarithmic
    float maxDistance = 0.0f;  // how far from the camera directional shadows reach; 0: the scene's depth
    bool showCascades = false; // tint what each cascade covers (red, green, blue, yellow)
    // Keep a layer from the last frame that drew it while its light's matrix, the scene and the bias are the
    // same (a still light and scene cost no depth pass; a moving camera redraws only the cascades). Off,
    // every layer is drawn every frame: facet-bench times the passes so.
    bool keepUnchangedLayers = true;
};
inline constexpr uint32_t kMaxShadowCascades = 4;
inline constexpr uint32_t kMaxShadowLayers = 16;

struct RenderSettings {
    uint32_t msaa = 4; // must be a count the device supports for RGBA16_FLOAT
    ToneMapper toneMapper = ToneMapper::KhronosNeutral;
    float exposure = 1.0f;
    glm::vec3 ambient{0.08f}; // a uniform ambient radiance, added to the environment's light; occluded
    // The environment given to SceneRenderer::setEnvironment lights the scene (when there is one and this is
    // on), scaled by `environmentIntensity` and turned by `environmentRotation` degrees about +Y.
    bool imageBasedLighting = true;
    float environmentIntensity = 1.0f;
    float environmentRotation = 0.0f;
    IblIntegration iblIntegration = IblIntegration::SplitSum;
    uint32_t bruteForceSamples = 256; // IblIntegration::BruteForce: direction triples per pixel, 1-65536
    Background background = Background::Environment; // the clear colour when there is no environment
    glm::vec3 clearColor{0.02f, 0.02f, 0.025f};      // linear
    bool defaultLight = true;                // scenes without lights of their own get a 3 lux key light
    Format hdrFormat = Format::RGBA16_FLOAT; // or RGBA32_FLOAT
    // Shading variants for the materials that accept them: FAST_VISIBILITY, FRESNEL_POW, SPECULAR_AA and
    // HALF_PRECISION (pbr_brdf.glsl; the last needs Capabilities::shaderFloat16, else render() refuses it).
    std::vector<ShaderDefine> shading;
    bool frustumCulling = true; // skip primitives whose world bounds lie outside the view
    // Visible instances of one primitive with one material are drawn by one instanced draw; off, each is a
    // draw of its own (the same pixels, for comparison).
    bool instancing = true;
    // Opaque and masked instances culled by a compute pass that writes their indirect draws, instead of on
    // the CPU; blended ones stay on the CPU, which keeps their back-to-front order. Needs
    // Capabilities::indirectFirstInstance; without it the CPU culls everything.
    bool gpuCulling = false;
    // Opaque and alpha-masked primitives cast shadows from the lights ShadowSettings covers; blended ones
    // cast none.
    bool shadows = true;
    ShadowSettings shadow;
};

struct View {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 position{0.0f};
};

// A perspective view looking at the bounds' centre from (yaw, pitch), at distanceScale times the distance at
// which their bounding sphere fills the narrower field of view. The benchmarks' and tests' fixed views.
View frameBounds(const Bounds& bounds, float aspect, float yaw = 0.6f, float pitch = 0.35f,
                 float distanceScale = 1.0f);
// The nearest perspective view from (yaw, pitch) that shows all eight corners of the bounds, each at least
// `margin` (a share of the half field of view) inside the frame, whatever the box's shape and the aspect;
// distanceScale < 1 moves closer. How the viewer frames a model.
View fitBounds(const Bounds& bounds, float aspect, float yaw = 0.6f, float pitch = 0.35f,
               float distanceScale = 1.0f, float margin = 0.05f);
// The view through camera `index` of the scene (its first node using that camera).
View sceneCameraView(const Scene& scene, int index, float aspect);

struct FrameStats {
    uint32_t submitted = 0; // primitives the scene draws (one per mesh instance and primitive)
    uint32_t culled = 0;    // of those, wholly outside the view frustum
    uint32_t draws = 0;     // draw calls recorded
    uint32_t instances = 0; // primitives those draws drew: submitted - culled - gpuCulled
    uint32_t gpuCulled =
        0; // handed to the GPU's culling, whose outcome only the GPU knows (visiblePrimitives)
    uint32_t lights = 0;
    uint32_t bindsRequested = 0;   // state binds the frame asked the RHI for
    uint32_t bindsIssued = 0;      // of those, the ones that changed something and reached the API
    uint64_t bytesUploaded = 0;    // host data written into GPU resources while recording the frame
    uint32_t passes = 0;           // render passes: forward and tone mapping (1 when it was skipped), shadows
    uint32_t shadowLayers = 0;     // shadow-map layers in use (cascades, spot maps, six per point light)
    uint32_t shadowLayersKept = 0; // of those, kept from an earlier frame: same light, casters and bias
    uint32_t shadowDraws = 0;      // draw calls into the others
    uint32_t shadowCasters = 0;    // primitive instances drawn into them, summed over layers
    uint32_t deformed = 0; // skinned or morphed primitive instances deformed on the GPU for this frame
};

class SceneRenderer {
public:
    // `shaderDir` holds the renderer's shaders (Facet's shaders/ folder).
    SceneRenderer(Device& device, std::filesystem::path shaderDir);
#ifdef FACET_SHADER_DIR_DEFAULT
    // Finds the shaders by facet::defaultShaderDir() (program_paths.hpp).
    explicit SceneRenderer(Device& device) : SceneRenderer(device, defaultShaderDir()) {}
#endif
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    void setScene(const Scene& scene);
    // Lights the following frames by `panorama`: converts it to cube maps and prefilters them on the GPU
    // (recorded and submitted here, waited for), unless the last environment had the same texels and
    // settings. clearEnvironment() goes back to punctual lights and the ambient term.
    void setEnvironment(const Panorama& panorama, const IblSettings& settings = {});
    void clearEnvironment();
    // The wall time of the last setEnvironment's prefiltering, in milliseconds; 0 when it reused its cubes.
    double environmentPrefilterMs() const;
    // Records the frame into `commands`; `output` is RGBA8_SRGB, RGBA8_UNORM or BGRA8_UNORM (encoded by
    // hand), or, for linear output, the HDR format itself: with ToneMapper::None and exposure 1 the frame is
    // then rendered (or resolved) straight into `output`, and the tone-mapping pass is skipped.
    FrameStats render(CommandList& commands, Texture& output, const View& view,
                      const RenderSettings& settings);
    // The resolved HDR image of the last frame (RenderSettings::hdrFormat); an InvalidUsage error after a
    // frame with linear output, whose HDR image is the output.
    const Texture& hdrImage() const;
    // What the last frame drew, as (node, primitive index within the node's mesh), sorted; with GPU culling
    // read back from the GPU (waiting for the frame). For tests and tools.
    std::vector<std::pair<int, int>> visiblePrimitives() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace facet::renderer
