#include "facet/renderer/scene_renderer.hpp"

#include "draw_list.hpp"
#include "facet/error.hpp"
#include "facet/log.hpp"
#include "facet/renderer/scene_lights.hpp"
#include "forward_targets.hpp"
#include "gpu_culling.hpp"
#include "gpu_scene.hpp"
#include "image_based_lighting.hpp"
#include "scene_pipelines.hpp"
#include "shadow_maps.hpp"
#include "sheen_albedo.hpp"
#include "visible_set.hpp"

#include <algorithm>
#include <cstring>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::renderer {
namespace {

using namespace detail;

// A uniform buffer that writes to the GPU only when its contents change.
template <class T>
struct ChangedUniform {
    Buffer buffer;
    T last{};
    bool written = false;
    void create(Device& device, const char* name) {
        buffer = device.createBuffer({sizeof(T), BufferUsage::Uniform, name});
    }
    void write(const T& value) {
        if (written && std::memcmp(&value, &last, sizeof(T)) == 0) return;
        buffer.upload(&value, sizeof(T));
        last = value;
        written = true;
    }
};

void bindUniform(CommandList& cmd, const std::optional<BindingSlot>& slot, const Buffer& buffer) {
    if (slot) cmd.bindUniformBuffer(slot->set, slot->binding, buffer);
}
void bindStorage(CommandList& cmd, const std::optional<BindingSlot>& slot, const Buffer& buffer) {
    if (slot) cmd.bindStorageBuffer(slot->set, slot->binding, buffer);
}

} // namespace

Background parseBackground(const std::string& name) {
    if (name == "environment") return Background::Environment;
    if (name == "blurred") return Background::Blurred;
    if (name == "color" || name == "colour") return Background::Color;
    fail(ErrorCode::InvalidArgument, "unknown background '" + name + "': use environment, blurred or color");
}

DiffuseIrradiance parseDiffuseIrradiance(const std::string& name) {
    if (name == "cube") return DiffuseIrradiance::LambertCube;
    if (name == "sh9") return DiffuseIrradiance::SphericalHarmonics;
    fail(ErrorCode::InvalidArgument, "unknown diffuse irradiance '" + name + "': use cube or sh9");
}

IblIntegration parseIblIntegration(const std::string& name) {
    if (name == "split-sum") return IblIntegration::SplitSum;
    if (name == "brute-force") return IblIntegration::BruteForce;
    fail(ErrorCode::InvalidArgument,
         "unknown environment integration '" + name + "': use split-sum or brute-force");
}

ToneMapper parseToneMapper(const std::string& name) {
    if (name == "none") return ToneMapper::None;
    if (name == "neutral" || name == "khronos-neutral") return ToneMapper::KhronosNeutral;
    if (name == "aces") return ToneMapper::Aces;
    fail(ErrorCode::InvalidArgument, "unknown tone mapper '" + name + "': use none, neutral or aces");
}

const char* toString(ToneMapper toneMapper) {
    switch (toneMapper) {
    case ToneMapper::None:
        return "none";
    case ToneMapper::KhronosNeutral:
        return "neutral";
    case ToneMapper::Aces:
        return "aces";
    }
    return "unknown";
}

const char* toString(Background background) {
    switch (background) {
    case Background::Environment:
        return "environment";
    case Background::Blurred:
        return "blurred";
    case Background::Color:
        return "color";
    }
    return "unknown";
}

const char* toString(IblIntegration integration) {
    return integration == IblIntegration::SplitSum ? "split-sum" : "brute-force";
}

const char* toString(DiffuseIrradiance irradiance) {
    return irradiance == DiffuseIrradiance::LambertCube ? "cube" : "sh9";
}

namespace {

constexpr float kFramingFov = 0.8f; // vertical, radians

// The direction from the framed centre to the camera, for (yaw, pitch).
glm::vec3 framingDirection(float yaw, float pitch) {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

View viewFrom(const Bounds& b, const glm::vec3& direction, float distance, float aspect) {
    const float radius = std::max(glm::length(b.extent()) * 0.5f, 1e-6f);
    View v;
    v.position = b.center() + direction * distance;
    v.view = glm::lookAt(v.position, b.center(), glm::vec3(0, 1, 0));
    // Near and far from the bounds: near/far stays moderate whatever the model's scale.
    const float znear = std::max(distance - radius * 1.5f, distance * 0.01f);
    v.projection = glm::perspectiveRH_ZO(kFramingFov, aspect, znear, distance + radius * 1.5f);
    return v;
}

Bounds nonEmpty(const Bounds& bounds) {
    return bounds.empty() ? Bounds{glm::vec3(-1), glm::vec3(1)} : bounds;
}

} // namespace

View frameBounds(const Bounds& bounds, float aspect, float yaw, float pitch, float distanceScale) {
    const Bounds b = nonEmpty(bounds);
    const float radius = std::max(glm::length(b.extent()) * 0.5f, 1e-6f);
    const float distance = radius / std::sin(kFramingFov * 0.5f * std::min(aspect, 1.0f)) * distanceScale;
    return viewFrom(b, framingDirection(yaw, pitch), distance, aspect);
}

View fitBounds(const Bounds& bounds, float aspect, float yaw, float pitch, float distanceScale,
               float margin) {
    const Bounds b = nonEmpty(bounds);
    const glm::vec3 direction = framingDirection(yaw, pitch);
    // The camera's frame: it looks along -direction with +y up, as viewFrom's lookAt makes it.
    const glm::mat4 look = glm::lookAt(glm::vec3(0), -direction, glm::vec3(0, 1, 0));
    const float tanV = std::tan(kFramingFov * 0.5f) * (1.0f - margin), tanH = tanV * aspect;
    // A corner at (x, y) beside the axis and z in front of the centre is in view from distance d when
    // |x| <= (d + z) tanH and |y| <= (d + z) tanV: the nearest such d over the eight corners.
    float distance = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y,
                          corner & 4 ? b.max.z : b.min.z};
        const glm::vec3 q = glm::vec3(look * glm::vec4(p - b.center(), 0.0f));
        const float z = -q.z; // in front of the centre, away from the camera
        distance = std::max({distance, std::abs(q.x) / tanH - z, std::abs(q.y) / tanV - z});
    }
    const float radius = std::max(glm::length(b.extent()) * 0.5f, 1e-6f);
    return viewFrom(b, direction, std::max(distance, radius * 0.01f) * distanceScale, aspect);
}

View sceneCameraView(const Scene& scene, int index, float aspect) {
    if (index < 0 || size_t(index) >= scene.cameras.size())
        fail(ErrorCode::InvalidArgument, "camera " + std::to_string(index) +
                                             " does not exist (the scene has " +
                                             std::to_string(scene.cameras.size()) + ")");
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        if (scene.nodes[n].camera != index) continue;
        const Camera& c = scene.cameras[size_t(index)];
        const glm::mat4 world = scene.world(int(n));
        View v;
        v.position = glm::vec3(world[3]);
        v.view = glm::inverse(world);
        const float a = c.aspectRatio.value_or(aspect);
        if (c.type == Camera::Type::Orthographic)
            v.projection = glm::orthoRH_ZO(-c.xmag, c.xmag, -c.ymag, c.ymag, c.znear,
                                           c.zfar.value_or(c.znear + 1000.0f));
        else if (c.zfar)
            v.projection = glm::perspectiveRH_ZO(c.yfov, a, c.znear, *c.zfar);
        else
            v.projection = glm::infinitePerspective(c.yfov, a, c.znear);
        return v;
    }
    fail(ErrorCode::InvalidArgument,
         "camera " + std::to_string(index) + " is not placed by any node of the scene");
}

// scene -> GpuScene (resources), MeshDeformer (skinned and morphed vertices) -> DrawList (records, batches,
// pipelines) -> VisibleSet (culled, ordered, merged into draws) -> the commands recorded here.
struct SceneRenderer::Impl {
    Device& device;
    ScenePipelines pipelines;
    GpuScene gpu;
    MeshDeformer deformer;
    DrawList drawList;
    VisibleSet visible;
    ForwardTargets targets;
    std::optional<GpuCulling> gpuCulling;  // made on first use
    std::optional<ImageBasedLighting> ibl; // made by the first setEnvironment
    ShadowMaps shadowMaps;
    uint32_t frameShadowLayers = 0;
    bool environmentSet = false;
    double environmentPrefilterMs = 0;
    // RenderSettings::shading, plus IMAGE_BASED_LIGHTING when the environment lights the frame and SHADOWS
    // when a light has shadow layers; rebuilt only when any of them changes, so that a frame allocates
    // nothing.
    std::vector<ShaderDefine> frameShading, lastShading;
    bool lastLitByEnvironment = false, lastShadowed = false, lastShowCascades = false, lastBruteForce = false;
    bool lastFrameGpuCulled = false;
    const Scene* scene = nullptr;

    ChangedUniform<CameraData> cameraUniforms;
    ChangedUniform<LightingData> lightingUniforms;
    ChangedUniform<DisplayData> displayUniforms;
    ChangedUniform<SkyData> skyUniforms;
    // The Instances block: the visible object ids, written where they differ from the last frame's.
    InstanceBuffer instances;
    FrameLights frameLights;
    RenderPassDesc forwardPass, tonemapPass;
    Sampler nearest, clampedLinear;
    // KHR_materials_sheen's albedo table, made for the first pipeline that samples it.
    Texture sheenAlbedo;
    // KHR_materials_transmission: the frame's opaque image with its mip chain, made for the first frame that
    // draws a transmissive surface, at the size of the frame.
    Texture transmissionImage;
    Sampler mipmappedClamped;
    bool warnedLights = false;

    std::filesystem::path shaderDir;

    Impl(Device& d, std::filesystem::path dir)
        : device(d), pipelines(d, dir), gpu(d), deformer(d, dir), drawList(d), shadowMaps(d),
          instances(d, "visible instances"), shaderDir(std::move(dir)) {
        cameraUniforms.create(device, "camera uniforms");
        lightingUniforms.create(device, "lighting uniforms");
        displayUniforms.create(device, "display uniforms");
        skyUniforms.create(device, "sky uniforms");
        nearest = device.createSampler({.minFilter = Filter::Nearest,
                                        .magFilter = Filter::Nearest,
                                        .mipFilter = MipFilter::None,
                                        .wrapU = WrapMode::ClampToEdge,
                                        .wrapV = WrapMode::ClampToEdge,
                                        .name = "nearest"});
        clampedLinear = device.createSampler({.mipFilter = MipFilter::None,
                                              .wrapU = WrapMode::ClampToEdge,
                                              .wrapV = WrapMode::ClampToEdge,
                                              .name = "clamped linear"});
        mipmappedClamped = device.createSampler(
            {.wrapU = WrapMode::ClampToEdge, .wrapV = WrapMode::ClampToEdge, .name = "clamped mipmapped"});
        forwardPass.colors.resize(1);
        forwardPass.label = "forward";
        tonemapPass.colors.resize(1);
        tonemapPass.label = "tone mapping";
    }

    void setScene(const Scene& s) {
        scene = &s;
        gpu.upload(s);
        deformer.upload(s);
        drawList.prepare(s, gpu, deformer, true);
        instances.reserve(drawList.records().size());
        shadowMaps.forgetScene();
    }

    // After Scene::touch(): the records again, and only the object and material data that changed.
    void refreshScene() {
        if (scene->revision() == drawList.revision()) return;
        gpu.refreshMaterials(*scene);
        deformer.pose(*scene);
        drawList.prepare(*scene, gpu, deformer, false);
        instances.reserve(drawList.records().size());
    }

    void setEnvironment(const Panorama& panorama, const IblSettings& settings) {
        if (!ibl) ibl.emplace(device, shaderDir);
        environmentPrefilterMs = ibl->set(panorama, settings) ? ibl->prefilterMs() : 0.0;
        environmentSet = true;
    }

    bool litByEnvironment(const RenderSettings& settings) const {
        return environmentSet && settings.imageBasedLighting;
    }

    const std::vector<ShaderDefine>& shadingFor(const RenderSettings& settings) {
        const bool lit = litByEnvironment(settings);
        const bool shadowed = frameShadowLayers > 0;
        const bool showCascades = shadowed && settings.shadow.showCascades;
        const bool bruteForce = lit && settings.iblIntegration == IblIntegration::BruteForce;
        if (settings.shading != lastShading || lit != lastLitByEnvironment || shadowed != lastShadowed ||
            showCascades != lastShowCascades || bruteForce != lastBruteForce) {
            lastShading = settings.shading;
            lastLitByEnvironment = lit;
            lastShadowed = shadowed;
            lastShowCascades = showCascades;
            lastBruteForce = bruteForce;
            frameShading = settings.shading;
            if (lit) frameShading.push_back({"IMAGE_BASED_LIGHTING"});
            if (bruteForce) frameShading.push_back({"IBL_BRUTE_FORCE"});
            if (shadowed) frameShading.push_back({"SHADOWS"});
            if (showCascades) frameShading.push_back({"SHOW_SHADOW_CASCADES"});
        }
        return frameShading;
    }

    glm::vec4 environmentParams(const RenderSettings& settings, float level) const {
        const float angle = glm::radians(settings.environmentRotation);
        return {settings.environmentIntensity, level, std::cos(angle), std::sin(angle)};
    }

    uint32_t writeFrame(const View& view, const RenderSettings& settings) {
        cameraUniforms.write({view.projection * view.view, glm::vec4(view.position, 1.0f)});
        LightingData l{};
        l.ambient = glm::vec4(settings.ambient, 0.0f);
        if (litByEnvironment(settings)) {
            l.environment = environmentParams(settings, ibl->specularLastLevel());
            const glm::uvec2 cells = ibl->distributionSize();
            l.bruteForce = {float(settings.bruteForceSamples), 0.0f, float(cells.x), float(cells.y)};
        }
        collectLights(*scene, view.view, settings.defaultLight, kMaxLights, frameLights);
        if (frameLights.dropped && !warnedLights) {
            log(LogLevel::Warning,
                "the scene has " + std::to_string(frameLights.lights.size() + frameLights.dropped) +
                    " lights; the renderer keeps the directional ones and then the most intense, 8 in all");
            warnedLights = true;
        }
        const size_t count = frameLights.lights.size();
        for (size_t i = 0; i < count; ++i) {
            const WorldLight& w = frameLights.lights[i];
            const float type = w.type == Light::Type::Directional ? 0.0f
                               : w.type == Light::Type::Point     ? 1.0f
                                                                  : 2.0f;
            l.lights[i] = {glm::vec4(w.position, w.range), glm::vec4(w.direction, type),
                           glm::vec4(w.radiantColor, 1.0f), glm::vec4(w.coneScale, w.coneOffset, -1.0f, 0)};
        }
        frameShadowLayers = settings.shadows
                                ? shadowMaps.prepare(frameLights.lights, view, *scene, drawList,
                                                     settings.shadow, settings.instancing, l.lights)
                                : 0;
        lightingUniforms.write(l);
        return uint32_t(count);
    }

    void bindEnvironment(CommandList& cmd, const MaterialPipeline& p) {
        cmd.bindTexture(p.specularEnvironment->set, p.specularEnvironment->binding, ibl->specular(),
                        ibl->cubeSampler());
        if (p.diffuseEnvironment)
            cmd.bindTexture(p.diffuseEnvironment->set, p.diffuseEnvironment->binding, ibl->diffuse(),
                            ibl->cubeSampler());
        if (p.brdfLut) cmd.bindTexture(p.brdfLut->set, p.brdfLut->binding, ibl->brdfLut(), ibl->lutSampler());
        if (p.environmentCube)
            cmd.bindTexture(p.environmentCube->set, p.environmentCube->binding, ibl->environment(),
                            ibl->cubeSampler());
        bindStorage(cmd, p.environmentDistribution, ibl->distribution());
    }

    // The environment behind the scene, drawn first at the far plane.
    void recordBackground(CommandList& cmd, const View& view, const RenderSettings& settings) {
        const bool blurred = settings.background == Background::Blurred;
        // Halfway up the specular cube's roughness: the environment's shapes, not its detail.
        const float level = blurred ? 0.5f * ibl->specularLastLevel() : 0.0f;
        const glm::mat4 rotation = glm::mat4(glm::mat3(view.view));
        skyUniforms.write({glm::inverse(view.projection * rotation), environmentParams(settings, level)});
        cmd.bindPipeline(pipelines.sky());
        cmd.bindTexture("environment", blurred ? ibl->specular() : ibl->environment(), ibl->cubeSampler());
        cmd.bindUniformBuffer("Sky", skyUniforms.buffer);
        cmd.draw(3);
    }

    // Binds only what changes from one draw to the next: the pipeline's frame resources when the pipeline
    // changes, the material's block and maps when the material does, the vertex streams when the primitive
    // does, the instance list when the draws go from GPU-culled to CPU-culled ones.
    void recordDraws(CommandList& cmd, FrameStats& stats, uint32_t first, uint32_t end) {
        const MaterialPipeline* boundPipeline = nullptr;
        const GpuPrimitive* boundPrimitive = nullptr;
        const DeformedInstance* boundDeformed = nullptr;
        const Buffer* boundInstances = nullptr;
        int boundMaterial = 0;
        for (uint32_t i = first; i < end; ++i) {
            const DrawCall& d = visible.draws()[i];
            const Batch& b = drawList.batches()[d.batch];
            const MaterialPipeline& p = *b.pipeline;
            const bool newPipeline = &p != boundPipeline;
            if (newPipeline) {
                cmd.bindPipeline(p.pipeline);
                bindUniform(cmd, p.camera, cameraUniforms.buffer);
                bindUniform(cmd, p.lighting, lightingUniforms.buffer);
                bindStorage(cmd, p.objects, drawList.objects());
                if (p.specularEnvironment) bindEnvironment(cmd, p);
                bindUniform(cmd, p.shadows, shadowMaps.uniforms());
                if (p.shadowMap)
                    cmd.bindTexture(p.shadowMap->set, p.shadowMap->binding, shadowMaps.map(),
                                    shadowMaps.sampler());
                if (p.sheenAlbedo)
                    cmd.bindTexture(p.sheenAlbedo->set, p.sheenAlbedo->binding, sheenAlbedo, clampedLinear);
                if (p.sheenEnvironment)
                    cmd.bindTexture(p.sheenEnvironment->set, p.sheenEnvironment->binding, ibl->sheen(),
                                    ibl->cubeSampler());
                if (p.transmissionImage)
                    cmd.bindTexture(p.transmissionImage->set, p.transmissionImage->binding, transmissionImage,
                                    mipmappedClamped);
                boundPipeline = &p;
            }
            const Buffer& list = d.indirect ? gpuCulling->instances() : instances.buffer();
            if (newPipeline || &list != boundInstances) {
                bindStorage(cmd, p.instances, list);
                boundInstances = &list;
            }
            if (newPipeline || b.material != boundMaterial) {
                const GpuMaterial& m = gpu.material(b.material);
                bindUniform(cmd, p.material, m.uniforms);
                for (uint32_t slot = 0; slot < TextureSlotCount; ++slot)
                    if (p.textures[slot] && m.textures[slot])
                        cmd.bindTexture(p.textures[slot]->set, p.textures[slot]->binding, *m.textures[slot],
                                        *m.samplers[slot]);
                boundMaterial = b.material;
            }
            const GpuPrimitive& prim = *b.primitive;
            if (newPipeline || &prim != boundPrimitive || b.deformed != boundDeformed) {
                bindGeometry(cmd, b, p.streams);
                boundPrimitive = &prim;
                boundDeformed = b.deformed;
            }
            if (d.indirect)
                cmd.drawIndexedIndirect(gpuCulling->draws(), GpuCulling::drawOffset(d.batch));
            else
                cmd.drawIndexed(prim.indexCount, d.instanceCount, 0, 0, d.firstInstance);
            ++stats.draws;
            stats.instances += d.instanceCount;
        }
    }

    std::vector<std::pair<int, int>> visiblePrimitives() const {
        std::vector<std::pair<int, int>> out;
        const std::vector<Batch>& batches = drawList.batches();
        auto add = [&](uint32_t batch, uint32_t objectId) {
            out.emplace_back(drawList.objectNode(objectId), int(batches[batch].primitiveIndex));
        };
        std::vector<uint32_t> gpuIds;
        std::vector<DrawIndexedIndirectCommand> gpuDraws;
        if (lastFrameGpuCulled) {
            const std::vector<std::byte> ids = gpuCulling->instances().read();
            gpuIds.resize(ids.size() / sizeof(uint32_t));
            std::memcpy(gpuIds.data(), ids.data(), gpuIds.size() * sizeof(uint32_t));
            const std::vector<std::byte> draws = gpuCulling->draws().read();
            gpuDraws.resize(draws.size() / sizeof(DrawIndexedIndirectCommand));
            std::memcpy(gpuDraws.data(), draws.data(), gpuDraws.size() * sizeof(DrawIndexedIndirectCommand));
        }
        for (const DrawCall& d : visible.draws()) {
            if (d.indirect) {
                const DrawIndexedIndirectCommand& c = gpuDraws[d.batch];
                for (uint32_t i = 0; i < c.instanceCount; ++i) add(d.batch, gpuIds[c.firstInstance + i]);
            } else {
                for (uint32_t i = 0; i < d.instanceCount; ++i)
                    add(d.batch, visible.objectIds()[d.firstInstance + i]);
            }
        }
        std::sort(out.begin(), out.end());
        return out;
    }

    // Whether a draw from the first transmissive or blended one on samples the opaque image.
    bool transmits() const {
        for (uint32_t i = visible.seeThroughStart(); i < visible.draws().size(); ++i)
            if (drawList.batches()[visible.draws()[i].batch].pipeline->transmissionImage) return true;
        return false;
    }

    // The opaque image into the transmission texture's base level, the rest of its chain filtered from it.
    void copyTransmissionImage(CommandList& cmd, const Texture& source) {
        if (!transmissionImage.valid() || transmissionImage.width() != source.width() ||
            transmissionImage.height() != source.height() || transmissionImage.format() != source.format())
            transmissionImage = device.createTexture(
                {.format = source.format(),
                 .width = source.width(),
                 .height = source.height(),
                 .mipLevels = kAllMips,
                 .usage = TextureUsage::Sampled | TextureUsage::TransferDst | TextureUsage::TransferSrc,
                 .name = "transmission image"});
        cmd.copyTexture(source, 0, 0, transmissionImage, 0, 0);
        cmd.generateMips(transmissionImage);
    }

    FrameStats render(CommandList& cmd, Texture& output, const View& view, const RenderSettings& settings) {
        if (!scene) fail(ErrorCode::InvalidUsage, "SceneRenderer::render before setScene");
        for (const ShaderDefine& option : settings.shading)
            if (option.name == "HALF_PRECISION" && !device.capabilities().shaderFloat16)
                fail(ErrorCode::Unsupported,
                     "HALF_PRECISION shading needs 16-bit float arithmetic in shaders, which " +
                         device.capabilities().deviceName + " lacks (Capabilities::shaderFloat16)");
        if (settings.shadows) checkShadowSettings(settings.shadow, device.capabilities());
        if (settings.bruteForceSamples < 1 || settings.bruteForceSamples > 65536)
            fail(ErrorCode::InvalidArgument, "RenderSettings::bruteForceSamples " +
                                                 std::to_string(settings.bruteForceSamples) +
                                                 " is outside 1..65536");
        // Linear output asks for the HDR image as it is: the tone-mapping pass would only copy it.
        const bool linear = settings.toneMapper == ToneMapper::None && settings.exposure == 1.0f &&
                            output.format() == settings.hdrFormat;
        if (targets.ensure(device, output.width(), output.height(), settings.msaa, settings.hdrFormat,
                           linear))
            pipelines.setTargets(settings.hdrFormat, ForwardTargets::kDepthFormat, settings.msaa);
        const uint64_t uploadedBefore = device.stats().bytesUploaded;
        const CommandStats commandsBefore = cmd.stats();
        refreshScene();
        FrameStats stats;
        stats.deformed = deformer.record(cmd);
        stats.lights = writeFrame(view, settings);
        drawList.choosePipelines(*scene, pipelines, shadingFor(settings), stats.lights);
        for (const Batch& b : drawList.batches()) {
            if (b.pipeline->sheenAlbedo && !sheenAlbedo.valid()) sheenAlbedo = makeSheenAlbedoTexture(device);
            // Made now, outside the frame's passes, when the environment is new.
            if (b.pipeline->sheenEnvironment) ibl->sheen();
        }
        const bool gpuCulled = settings.gpuCulling && device.capabilities().indirectFirstInstance;
        visible.build(drawList, view, settings.frustumCulling, settings.instancing, gpuCulled);
        instances.write(visible.objectIds());
        stats.submitted = uint32_t(drawList.records().size());
        stats.culled = visible.culled();
        stats.gpuCulled = visible.gpuCulled();
        lastFrameGpuCulled = gpuCulled;
        if (gpuCulled) {
            if (!gpuCulling) gpuCulling.emplace(device, shaderDir);
            gpuCulling->prepare(drawList);
            const std::array<glm::vec4, 6> planes = frustumPlanes(view.projection * view.view);
            gpuCulling->record(cmd, settings.frustumCulling ? &planes : nullptr);
        }

        if (frameShadowLayers) {
            shadowMaps.choosePipelines(*scene, drawList, pipelines, settings.shadow);
            shadowMaps.record(cmd, drawList, gpu, cameraUniforms.buffer, stats);
        }

        const uint32_t samples = targets.samples;
        Texture& color = linear && samples == 1 ? output : targets.hdr;
        Texture* resolved = samples > 1 ? (linear ? &output : &targets.hdrResolved) : nullptr;
        const uint32_t drawCount = uint32_t(visible.draws().size());
        const uint32_t seeThrough = transmits() ? visible.seeThroughStart() : drawCount;
        // With transmissive surfaces in view the pass is two: what they see, kept for the second to go on
        // with.
        const bool split = seeThrough < drawCount;
        forwardPass.colors[0] = {
            .texture = &color,
            .store = samples > 1 && !split ? StoreOp::DontCare : StoreOp::Store,
            .clearColor = {settings.clearColor.r, settings.clearColor.g, settings.clearColor.b, 1.0f},
            .resolveTarget = resolved};
        forwardPass.depth = {.texture = &targets.depth, .store = split ? StoreOp::Store : StoreOp::DontCare};
        cmd.beginRenderPass(forwardPass);
        if (litByEnvironment(settings) && settings.background != Background::Color)
            recordBackground(cmd, view, settings);
        recordDraws(cmd, stats, 0, seeThrough);
        cmd.endRenderPass();
        ++stats.passes;
        if (split) {
            copyTransmissionImage(cmd, resolved ? *resolved : color);
            forwardPass.colors[0].load = LoadOp::Load;
            forwardPass.colors[0].store = samples > 1 ? StoreOp::DontCare : StoreOp::Store;
            forwardPass.depth = {.texture = &targets.depth, .load = LoadOp::Load, .store = StoreOp::DontCare};
            cmd.beginRenderPass(forwardPass);
            recordDraws(cmd, stats, seeThrough, drawCount);
            cmd.endRenderPass();
            ++stats.passes;
        }

        if (!linear) {
            tonemapPass.colors[0] = {.texture = &output, .load = LoadOp::DontCare};
            cmd.beginRenderPass(tonemapPass);
            cmd.bindPipeline(pipelines.tonemap(settings.toneMapper, output.format()));
            cmd.bindTexture("hdrImage", samples > 1 ? targets.hdrResolved : targets.hdr, nearest);
            displayUniforms.write({glm::vec4(settings.exposure)});
            cmd.bindUniformBuffer("Display", displayUniforms.buffer);
            cmd.draw(3);
            cmd.endRenderPass();
            ++stats.passes;
        }
        const CommandStats commandsAfter = cmd.stats();
        stats.bindsRequested = commandsAfter.requested.total() - commandsBefore.requested.total();
        stats.bindsIssued = commandsAfter.issued.total() - commandsBefore.issued.total();
        stats.bytesUploaded = device.stats().bytesUploaded - uploadedBefore;
        return stats;
    }
};

SceneRenderer::SceneRenderer(Device& device, std::filesystem::path shaderDir)
    : impl_(std::make_unique<Impl>(device, std::move(shaderDir))) {}
SceneRenderer::~SceneRenderer() = default;
void SceneRenderer::setScene(const Scene& scene) {
    impl_->setScene(scene);
}
FrameStats SceneRenderer::render(CommandList& commands, Texture& output, const View& view,
                                 const RenderSettings& settings) {
    return impl_->render(commands, output, view, settings);
}
void SceneRenderer::setEnvironment(const Panorama& panorama, const IblSettings& settings) {
    impl_->setEnvironment(panorama, settings);
}
void SceneRenderer::clearEnvironment() {
    impl_->environmentSet = false;
}
double SceneRenderer::environmentPrefilterMs() const {
    return impl_->environmentPrefilterMs;
}
std::vector<std::pair<int, int>> SceneRenderer::visiblePrimitives() const {
    return impl_->visiblePrimitives();
}
const Texture& SceneRenderer::hdrImage() const {
    const ForwardTargets& t = impl_->targets;
    if (t.linearOutput)
        fail(ErrorCode::InvalidUsage,
             "the last frame was rendered with linear output: its HDR image is the output "
             "texture itself");
    return t.samples > 1 ? t.hdrResolved : t.hdr;
}

} // namespace facet::renderer
