#include "scene_pipelines.hpp"

#include <algorithm>

namespace facet::renderer::detail {
namespace {

template <class Reflected>
std::optional<BindingSlot> slotOf(const Reflected* reflected) {
    if (!reflected) return std::nullopt;
    return BindingSlot{reflected->set, reflected->binding};
}

// One vertex buffer per stream, bound only where the shader reads it; returns the streams it reads.
uint32_t readStreams(const ShaderReflection& r, VertexLayout& layout) {
    uint32_t streams = 0;
    for (const StreamInfo& stream : kStreams) layout.buffers.push_back({stream.stride, false});
    for (const VertexInput& input : r.vertexInputs) {
        layout.attributes.push_back({input.location, input.location, kStreams[input.location].format, 0});
        streams |= 1u << input.location;
    }
    return streams;
}

} // namespace

void ScenePipelines::setTargets(Format color, Format depth, uint32_t samples) {
    if (color == color_ && depth == depth_ && samples == samples_) return;
    color_ = color, depth_ = depth, samples_ = samples;
    materials_.clear();
    sky_.reset();
    ++generation_;
}

std::string ScenePipelines::shaderKey(const std::string& file, const std::vector<ShaderDefine>& defines) {
    std::string key = file;
    for (const ShaderDefine& d : defines) key += "|" + d.name + "=" + d.value;
    return key;
}

void ScenePipelines::prepare(const std::vector<MaterialVariant>& variants) {
    std::vector<std::string> keys;
    std::vector<Device::ShaderRequest> requests;
    for (const MaterialVariant& v : variants) {
        std::string key = shaderKey(v.type->shader, v.defines);
        if (shaders_.count(key) || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
        keys.push_back(std::move(key));
        requests.push_back({shaderDir_ / v.type->shader, v.defines});
    }
    std::vector<Shader> made = device_.loadShaders(requests);
    for (size_t i = 0; i < made.size(); ++i) shaders_.emplace(keys[i], std::move(made[i]));
}

const Shader& ScenePipelines::shader(const std::string& file, const std::vector<ShaderDefine>& defines) {
    const std::string key = shaderKey(file, defines);
    auto it = shaders_.find(key);
    if (it == shaders_.end())
        it = shaders_.emplace(key, device_.loadShader(shaderDir_ / file, defines)).first;
    return it->second;
}

const MaterialPipeline& ScenePipelines::material(const MaterialVariant& variant) {
    const std::string key = variant.key();
    if (auto it = materials_.find(key); it != materials_.end()) return it->second;
    const Shader& s = shader(variant.type->shader, variant.defines);
    const ShaderReflection& r = s.reflection();
    GraphicsPipelineDesc d;
    d.shader = &s;
    MaterialPipeline p;
    p.streams = readStreams(r, d.vertexLayout);
    d.cullMode = variant.doubleSided ? CullMode::None : CullMode::Back;
    d.frontFace = variant.mirrored ? FrontFace::Clockwise : FrontFace::CounterClockwise;
    d.depth = {.testEnable = true, .writeEnable = !variant.blend, .compare = CompareOp::LessOrEqual};
    d.colorFormats = {color_};
    if (variant.blend) d.blend = {BlendState::alpha()};
    d.depthFormat = depth_;
    d.samples = samples_;
    d.name = key;
    p.pipeline = device_.createGraphicsPipeline(d);
    p.camera = slotOf(r.findUniformBlock("Camera"));
    p.lighting = slotOf(r.findUniformBlock("Lighting"));
    p.material = slotOf(r.findUniformBlock("MaterialParams"));
    p.objects = slotOf(r.findStorageBlock("Objects"));
    p.instances = slotOf(r.findStorageBlock("Instances"));
    for (uint32_t slot = 0; slot < TextureSlotCount; ++slot)
        p.textures[slot] = slotOf(r.findSampledImage(kTextureSlots[slot].shaderName));
    p.specularEnvironment = slotOf(r.findSampledImage("specularEnvironment"));
    p.diffuseEnvironment = slotOf(r.findSampledImage("diffuseEnvironment"));
    p.brdfLut = slotOf(r.findSampledImage("brdfLut"));
    p.environmentCube = slotOf(r.findSampledImage("environmentCube"));
    p.environmentDistribution = slotOf(r.findStorageBlock("EnvironmentDistribution"));
    p.shadows = slotOf(r.findUniformBlock("Shadows"));
    p.shadowMap = slotOf(r.findSampledImage("shadowMap"));
    p.sheenAlbedo = slotOf(r.findSampledImage("sheenAlbedoLut"));
    p.sheenEnvironment = slotOf(r.findSampledImage("sheenEnvironment"));
    p.transmissionImage = slotOf(r.findSampledImage("transmissionImage"));
    return materials_.emplace(key, std::move(p)).first->second;
}

const GraphicsPipeline& ScenePipelines::tonemap(ToneMapper mapper, Format output) {
    if (lastTonemap_.pipeline && lastTonemap_.mapper == mapper && lastTonemap_.output == output)
        return *lastTonemap_.pipeline;
    std::vector<ShaderDefine> defines;
    if (mapper == ToneMapper::KhronosNeutral) defines.push_back({"TONEMAP_NEUTRAL"});
    if (mapper == ToneMapper::Aces) defines.push_back({"TONEMAP_ACES"});
    if (output != Format::RGBA8_SRGB) defines.push_back({"MANUAL_SRGB"});
    std::string key = std::string(toString(output));
    for (const ShaderDefine& d : defines) key += "|" + d.name;
    auto it = tonemaps_.find(key);
    if (it == tonemaps_.end()) {
        GraphicsPipelineDesc d;
        d.shader = &shader("tonemap.glsl", defines);
        d.colorFormats = {output};
        d.name = "tonemap|" + key;
        it = tonemaps_.emplace(key, device_.createGraphicsPipeline(d)).first;
    }
    lastTonemap_ = {mapper, output, &it->second};
    return it->second;
}

const GraphicsPipeline& ScenePipelines::sky() {
    if (!sky_) {
        GraphicsPipelineDesc d;
        d.shader = &shader("sky.glsl", {});
        // At the far plane, behind everything drawn after it; it writes no depth.
        d.depth = {.testEnable = true, .writeEnable = false, .compare = CompareOp::LessOrEqual};
        d.colorFormats = {color_};
        d.depthFormat = depth_;
        d.samples = samples_;
        d.name = "sky";
        sky_ = device_.createGraphicsPipeline(d);
    }
    return *sky_;
}

const ShadowPipeline& ScenePipelines::shadow(const std::vector<ShaderDefine>& defines, Format depth,
                                             float biasConstant, float biasSlope) {
    std::string key = shaderKey("shadow_depth.glsl", defines) + "|" + std::string(toString(depth)) + "|" +
                      std::to_string(biasConstant) + "|" + std::to_string(biasSlope);
    if (auto it = shadows_.find(key); it != shadows_.end()) return it->second;
    const Shader& s = shader("shadow_depth.glsl", defines);
    const ShaderReflection& r = s.reflection();
    GraphicsPipelineDesc d;
    d.shader = &s;
    ShadowPipeline p;
    p.streams = readStreams(r, d.vertexLayout);
    // Both faces cast: open meshes and single planes have shadows too, and the bias keeps the lit side clean.
    d.cullMode = CullMode::None;
    d.depth = {.testEnable = true,
               .writeEnable = true,
               .compare = CompareOp::LessOrEqual,
               .biasConstant = biasConstant,
               .biasSlope = biasSlope};
    d.depthFormat = depth;
    d.name = key;
    p.pipeline = device_.createGraphicsPipeline(d);
    p.camera = slotOf(r.findUniformBlock("Camera"));
    p.objects = slotOf(r.findStorageBlock("Objects"));
    p.instances = slotOf(r.findStorageBlock("Instances"));
    p.material = slotOf(r.findUniformBlock("MaterialParams"));
    p.baseColorMap = slotOf(r.findSampledImage("baseColorMap"));
    return shadows_.emplace(std::move(key), std::move(p)).first->second;
}

} // namespace facet::renderer::detail
