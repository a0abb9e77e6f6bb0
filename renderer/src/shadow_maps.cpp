#include "shadow_maps.hpp"

#include "facet/error.hpp"
#include "facet/renderer/material_variant.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace facet::renderer::detail {
namespace {

constexpr std::array<glm::vec3, 6> kFaceAxes{
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

glm::mat4 lookAlong(const glm::vec3& eye, const glm::vec3& direction) {
    const glm::vec3 up = std::abs(direction.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    return glm::lookAtRH(eye, eye + direction, up);
}

std::array<glm::vec3, 8> cornersOf(const Bounds& b) {
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i)
        c[size_t(i)] = {i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z};
    return c;
}

// The point at view depth `depth` (distance along -z) on the view ray through NDC (x, y): perspective,
// orthographic and infinite projections alike.
glm::vec3 viewPointAt(const glm::mat4& inverseProjection, float x, float y, float depth) {
    glm::vec4 a = inverseProjection * glm::vec4(x, y, 0.0f, 1.0f);
    glm::vec4 b = inverseProjection * glm::vec4(x, y, 0.5f, 1.0f);
    a /= a.w;
    b /= b.w;
    const glm::vec3 along = glm::vec3(b - a);
    const float t = std::abs(along.z) > 0.0f ? (-depth - a.z) / along.z : 0.0f;
    return glm::vec3(a) + t * along;
}

// The view depth NDC depth `z` maps to; +infinity for an infinite projection's far plane.
float viewDepthOf(const glm::mat4& inverseProjection, float z) {
    const glm::vec4 p = inverseProjection * glm::vec4(0.0f, 0.0f, z, 1.0f);
    if (std::abs(p.w) < 1e-30f) return std::numeric_limits<float>::infinity();
    return -p.z / p.w;
}

// Rounds a radius up to 7 significant bits, so that float noise in fitting leaves the texel size unchanged.
float quantisedUp(float radius) {
    const float step = std::exp2(std::floor(std::log2(radius)) - 6.0f);
    return std::ceil(radius / step) * step;
}

void addCascades(const WorldLight& light, const View& view, const Bounds& scene, glm::vec2 receiverDepths,
                 const ShadowSettings& settings, std::vector<ShadowLayer>& out, glm::vec4& splits) {
    const glm::mat4 inverseProjection = glm::inverse(view.projection);
    const glm::mat4 inverseView = glm::inverse(view.view);
    const std::array<glm::vec3, 8> sceneCorners = cornersOf(scene);
    // The part of the view that visible geometry fills, and no farther than the settings allow.
    const float nearDepth = std::max(viewDepthOf(inverseProjection, 0.0f), receiverDepths.x);
    float farDepth = std::min(viewDepthOf(inverseProjection, 1.0f), receiverDepths.y);
    if (settings.maxDistance > 0.0f) farDepth = std::min(farDepth, settings.maxDistance);
    if (!(farDepth > nearDepth) || !std::isfinite(farDepth)) return;
    const float logNear = std::max(nearDepth, farDepth * 1e-4f);

    const glm::vec3 direction = glm::normalize(light.direction);
    const glm::mat4 lightView = lookAlong(glm::vec3(0.0f), direction);
    float zMin = std::numeric_limits<float>::infinity(), zMax = -zMin;
    for (const glm::vec3& c : sceneCorners) {
        const float z = (lightView * glm::vec4(c, 1.0f)).z;
        zMin = std::min(zMin, z);
        zMax = std::max(zMax, z);
    }
    const float margin = 1e-3f * (zMax - zMin) + 1e-6f;
    const uint32_t count = settings.cascades;
    float sliceNear = nearDepth;
    for (uint32_t c = 0; c < count; ++c) {
        const float share = float(c + 1) / float(count);
        const float uniform = nearDepth + (farDepth - nearDepth) * share;
        const float logarithmic = logNear * std::pow(farDepth / logNear, share);
        const float sliceFar =
            c + 1 == count ? farDepth
                           : std::max(glm::mix(uniform, logarithmic, settings.cascadeSplitLambda), sliceNear);
        splits[int(c)] = sliceFar;
        // The slice's bounding sphere: its size does not change as the camera turns, so neither do the
        // cascade's texels.
        std::array<glm::vec3, 8> corners;
        for (int i = 0; i < 8; ++i)
            corners[size_t(i)] = glm::vec3(
                inverseView * glm::vec4(viewPointAt(inverseProjection, i & 1 ? 1.0f : -1.0f,
                                                    i & 2 ? 1.0f : -1.0f, i & 4 ? sliceFar : sliceNear),
                                        1.0f));
        glm::vec3 center(0.0f);
        for (const glm::vec3& p : corners) center += p / 8.0f;
        float radius = 0.0f;
        for (const glm::vec3& p : corners) radius = std::max(radius, glm::length(p - center));
        // One texel more, so that snapping the centre to a texel leaves the slice inside.
        radius = quantisedUp(std::max(radius, 1e-6f) / (1.0f - 2.0f / float(settings.mapSize)));
        // Snapped to whole texels in the light's frame: a moving camera moves the cascade by texels, so a
        // shadow's edge stays where it is.
        const float texel = 2.0f * radius / float(settings.mapSize);
        glm::vec3 inLight = glm::vec3(lightView * glm::vec4(center, 1.0f));
        inLight.x = std::floor(inLight.x / texel) * texel;
        inLight.y = std::floor(inLight.y / texel) * texel;
        // In depth, the whole scene: casters between the light and the slice are in the map.
        const glm::mat4 projection =
            glm::orthoRH_ZO(inLight.x - radius, inLight.x + radius, inLight.y - radius, inLight.y + radius,
                            -zMax - margin, -zMin + margin);
        ShadowLayer layer;
        layer.view = {lightView, projection, glm::vec3(inverseView[3])};
        layer.viewProjection = projection * lightView;
        layer.texel = {texel, 0.0f, 0.0f, 0.0f};
        out.push_back(layer);
        sliceNear = sliceFar;
    }
}

// How far a light at `position` sees: its range, else to the scene's farthest corner.
float lightReach(const WorldLight& light, const Bounds& scene) {
    if (light.range > 0.0f) return light.range;
    float reach = 0.0f;
    for (const glm::vec3& c : cornersOf(scene)) reach = std::max(reach, glm::length(c - light.position));
    return std::max(reach, 1e-3f);
}

void addPerspective(const glm::vec3& position, const glm::vec3& direction, float fov, float reach,
                    uint32_t mapSize, std::vector<ShadowLayer>& out) {
    const glm::mat4 view = lookAlong(position, direction);
    const glm::mat4 projection = glm::perspectiveRH_ZO(fov, 1.0f, reach * 1e-3f, reach);
    ShadowLayer layer;
    layer.view = {view, projection, position};
    layer.viewProjection = projection * view;
    layer.texel = {2.0f * std::tan(0.5f * fov) / float(mapSize), 1.0f, 0.0f, 0.0f};
    out.push_back(layer);
}

// The view depths the records inside the view span: what the cascades must cover.
glm::vec2 receiverDepths(const DrawList& list, const View& view, const glm::vec4& depthRow) {
    const std::array<glm::vec4, 6> planes = frustumPlanes(view.projection * view.view);
    const glm::vec3 rowAbs = glm::abs(glm::vec3(depthRow));
    glm::vec2 range{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    for (const DrawRecord& r : list.records()) {
        if (!intersects(planes, r.worldBounds)) continue;
        const float centre = glm::dot(depthRow, glm::vec4(r.worldBounds.center(), 1.0f));
        const float half = 0.5f * glm::dot(rowAbs, r.worldBounds.extent());
        range = {std::min(range.x, centre - half), std::max(range.y, centre + half)};
    }
    return range;
}

} // namespace

void planShadowLayers(const std::vector<WorldLight>& lights, const View& view, const Bounds& scene,
                      glm::vec2 receiverDepths, const ShadowSettings& settings, std::vector<ShadowLayer>& out,
                      std::array<int, kMaxLights>& firstLayer, glm::vec4& splits) {
    out.clear();
    firstLayer.fill(-1);
    splits = glm::vec4(0.0f);
    if (scene.empty()) return;
    bool cascaded = false;
    for (size_t i = 0; i < lights.size() && i < kMaxLights; ++i) {
        const WorldLight& light = lights[i];
        const auto first = int(out.size());
        const size_t room = kMaxShadowLayers - out.size();
        if (light.type == Light::Type::Directional) {
            if (cascaded || room < settings.cascades) continue;
            addCascades(light, view, scene, receiverDepths, settings, out, splits);
            cascaded = true;
        } else if (light.type == Light::Type::Spot) {
            if (room < 1) continue;
            const float cosOuter =
                light.coneScale > 0.0f ? std::clamp(-light.coneOffset / light.coneScale, 0.0f, 1.0f) : 0.0f;
            // A texel beyond the cone on each side, for the filter.
            const float fov = std::min(2.0f * std::acos(cosOuter) * (1.0f + 4.0f / float(settings.mapSize)),
                                       glm::radians(170.0f));
            addPerspective(light.position, glm::normalize(light.direction), fov, lightReach(light, scene),
                           settings.mapSize, out);
        } else {
            if (room < 6) continue;
            // Faces a little wider than 90 degrees, so that the filter's taps near a face's edge stay on it.
            const float guard = 2.0f * (float(settings.filterRadius) + 1.5f) / float(settings.mapSize);
            const float fov = 2.0f * std::atan(1.0f / (1.0f - guard));
            const float reach = lightReach(light, scene);
            for (const glm::vec3& axis : kFaceAxes)
                addPerspective(light.position, axis, fov, reach, settings.mapSize, out);
        }
        if (int(out.size()) > first) firstLayer[i] = first;
    }
}

void checkShadowSettings(const ShadowSettings& s, const Capabilities& caps) {
    auto refuse = [](const std::string& what) {
        fail(ErrorCode::InvalidArgument, "ShadowSettings::" + what);
    };
    if (s.mapSize < 16 || s.mapSize > caps.limits.maxTextureSize2D)
        refuse("mapSize " + std::to_string(s.mapSize) + " is outside 16.." +
               std::to_string(caps.limits.maxTextureSize2D) + " (Limits::maxTextureSize2D of " +
               caps.deviceName + ")");
    if (s.cascades < 1 || s.cascades > kMaxShadowCascades)
        refuse("cascades " + std::to_string(s.cascades) + " is outside 1.." +
               std::to_string(kMaxShadowCascades));
    if (kMaxShadowLayers > caps.limits.maxTextureArrayLayers)
        refuse("layers: " + caps.deviceName + " has only " +
               std::to_string(caps.limits.maxTextureArrayLayers) + " array layers, the shadow map needs " +
               std::to_string(kMaxShadowLayers));
    if (s.filterRadius > 4) refuse("filterRadius " + std::to_string(s.filterRadius) + " is above 4");
    auto finiteNonNegative = [](float v) { return std::isfinite(v) && v >= 0.0f; };
    if (!finiteNonNegative(s.depthBiasConstant) || !finiteNonNegative(s.depthBiasSlope))
        refuse("depthBiasConstant and depthBiasSlope must be finite and not negative");
    if (!finiteNonNegative(s.normalOffset)) refuse("normalOffset must be finite and not negative");
    if (!(s.cascadeSplitLambda >= 0.0f && s.cascadeSplitLambda <= 1.0f))
        refuse("cascadeSplitLambda must lie in 0..1");
    if (!finiteNonNegative(s.maxDistance)) refuse("maxDistance must be finite and not negative");
}

ShadowMaps::ShadowMaps(Device& device) : device_(device), instances_(device, "shadow casters") {
    sampler_ = device.createSampler({.minFilter = Filter::Linear,
                                     .magFilter = Filter::Linear,
                                     .mipFilter = MipFilter::None,
                                     .wrapU = WrapMode::ClampToEdge,
                                     .wrapV = WrapMode::ClampToEdge,
                                     .wrapW = WrapMode::ClampToEdge,
                                     .compare = CompareOp::LessOrEqual,
                                     .name = "shadow comparison"});
    uniforms_ = device.createBuffer({sizeof(ShadowData), BufferUsage::Uniform, "shadow uniforms"});
    pass_.label = "shadow map";
}

void ShadowMaps::ensureMap(uint32_t size, uint32_t layers) {
    if (map_.valid() && map_.width() == size && map_.desc().layers >= layers) return;
    drawn_.fill(std::nullopt);
    map_ = device_.createTexture({.type = TextureType::Texture2DArray,
                                  .format = kDepthFormat,
                                  .width = size,
                                  .height = size,
                                  .layers = std::max(layers, 1u),
                                  .usage = TextureUsage::Sampled | TextureUsage::RenderTarget,
                                  .name = "shadow map"});
}

void ShadowMaps::forgetScene() {
    chosenRevision_ = ~0ull;
    drawn_.fill(std::nullopt);
}

uint32_t ShadowMaps::prepare(const std::vector<WorldLight>& lights, const View& view, const Scene& scene,
                             const DrawList& list, const ShadowSettings& settings, bool instancing,
                             LightData* lightData) {
    std::array<int, kMaxLights> firstLayer{};
    ShadowData data{};
    const glm::vec4 depthRow{-view.view[0][2], -view.view[1][2], -view.view[2][2], -view.view[3][2]};
    planShadowLayers(lights, view, scene.worldBounds(), receiverDepths(list, view, depthRow), settings,
                     layers_, firstLayer, data.cascadeSplits);
    for (size_t i = 0; i < lights.size() && i < kMaxLights; ++i) lightData[i].cone.z = float(firstLayer[i]);
    if (layers_.empty()) return 0;
    ensureMap(settings.mapSize, uint32_t(layers_.size()));
    const bool cascaded = data.cascadeSplits.x > 0.0f;
    for (size_t l = 0; l < layers_.size(); ++l) {
        data.matrices[l] = layers_[l].viewProjection;
        data.layerTexel[l] = layers_[l].texel;
    }
    data.viewDepthRow = depthRow;
    data.params = {cascaded ? float(settings.cascades) : 0.0f, 1.0f / float(settings.mapSize),
                   settings.normalOffset, float(settings.filterRadius)};
    if (!dataWritten_ || std::memcmp(&data, &lastData_, sizeof data) != 0) {
        uniforms_.upload(&data, sizeof data);
        lastData_ = data;
        dataWritten_ = true;
    }
    ids_.clear();
    for (size_t l = 0; l < layers_.size(); ++l) {
        pending_[l] = {layers_[l].viewProjection, list.revision(), settings.depthBiasConstant,
                       settings.depthBiasSlope};
        kept_[l] = settings.keepUnchangedLayers && drawn_[l] == pending_[l];
        firstId_[l] = uint32_t(ids_.size());
        if (kept_[l]) continue;
        casters_[l].build(list, layers_[l].view, true, instancing, false);
        ids_.insert(ids_.end(), casters_[l].objectIds().begin(), casters_[l].objectIds().end());
    }
    instances_.write(ids_);
    return uint32_t(layers_.size());
}

void ShadowMaps::choosePipelines(const Scene& scene, const DrawList& list, ScenePipelines& pipelines,
                                 const ShadowSettings& settings) {
    const std::vector<Batch>& batches = list.batches();
    if (chosenRevision_ == list.layoutRevision() && batchPipelines_.size() == batches.size() &&
        chosenBias_[0] == settings.depthBiasConstant && chosenBias_[1] == settings.depthBiasSlope)
        return;
    static const Material kDefault;
    batchPipelines_.assign(batches.size(), nullptr);
    for (size_t i = 0; i < batches.size(); ++i) {
        const Batch& b = batches[i];
        if (b.pass == Pass::Blend) continue;
        std::vector<ShaderDefine> defines;
        if (b.pass == Pass::Mask) {
            const Material& m = b.material >= 0 ? scene.materials[size_t(b.material)] : kDefault;
            const GpuPrimitive& p = *b.primitive;
            const MaterialVariant v = selectVariant(m, {p.has(Tangent), p.has(Color), p.has(UV1)});
            for (const ShaderDefine& d : v.defines)
                if (d.name == "ALPHA_MASK" || d.name == "HAS_BASE_COLOR_MAP" ||
                    d.name == "HAS_VERTEX_COLOR" || d.name == "HAS_UV1")
                    defines.push_back(d);
        }
        batchPipelines_[i] =
            &pipelines.shadow(defines, kDepthFormat, settings.depthBiasConstant, settings.depthBiasSlope);
    }
    chosenRevision_ = list.layoutRevision();
    chosenBias_[0] = settings.depthBiasConstant;
    chosenBias_[1] = settings.depthBiasSlope;
}

void ShadowMaps::record(CommandList& cmd, const DrawList& list, const GpuScene& gpu, const Buffer& camera,
                        FrameStats& stats) {
    auto bind = [&](const std::optional<BindingSlot>& slot, const Buffer& buffer, bool storage) {
        if (!slot) return;
        if (storage)
            cmd.bindStorageBuffer(slot->set, slot->binding, buffer);
        else
            cmd.bindUniformBuffer(slot->set, slot->binding, buffer);
    };
    for (size_t l = 0; l < layers_.size(); ++l) {
        ++stats.shadowLayers;
        if (kept_[l]) {
            ++stats.shadowLayersKept;
            continue;
        }
        drawn_[l] = pending_[l];
        pass_.depth = {.texture = &map_, .layer = uint32_t(l), .store = StoreOp::Store};
        cmd.beginRenderPass(pass_);
        const ShadowPipeline* bound = nullptr;
        const GpuPrimitive* boundPrimitive = nullptr;
        const DeformedInstance* boundDeformed = nullptr;
        int boundMaterial = 0;
        for (const DrawCall& d : casters_[l].draws()) {
            const ShadowPipeline* p = batchPipelines_[d.batch];
            if (!p) continue;
            const Batch& b = list.batches()[d.batch];
            const bool newPipeline = p != bound;
            if (newPipeline) {
                cmd.bindPipeline(p->pipeline);
                cmd.pushConstants(layers_[l].viewProjection);
                bind(p->camera, camera, false);
                bind(p->objects, list.objects(), true);
                bind(p->instances, instances_.buffer(), true);
                bound = p;
            }
            if (p->material && (newPipeline || b.material != boundMaterial)) {
                const GpuMaterial& m = gpu.material(b.material);
                bind(p->material, m.uniforms, false);
                if (p->baseColorMap && m.textures[BaseColorMap])
                    cmd.bindTexture(p->baseColorMap->set, p->baseColorMap->binding, *m.textures[BaseColorMap],
                                    *m.samplers[BaseColorMap]);
                boundMaterial = b.material;
            }
            const GpuPrimitive& prim = *b.primitive;
            if (newPipeline || &prim != boundPrimitive || b.deformed != boundDeformed) {
                bindGeometry(cmd, b, p->streams);
                boundPrimitive = &prim;
                boundDeformed = b.deformed;
            }
            cmd.drawIndexed(prim.indexCount, d.instanceCount, 0, 0, firstId_[l] + d.firstInstance);
            ++stats.shadowDraws;
            stats.shadowCasters += d.instanceCount;
        }
        cmd.endRenderPass();
        ++stats.passes;
    }
}

} // namespace facet::renderer::detail
