#include "facet/renderer/scene_renderer.hpp"

#include "facet/error.hpp"
#include "facet/log.hpp"
#include "facet/renderer/scene_lights.hpp"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::renderer {
namespace {

constexpr int kMaxLights = 8;

// std140 mirrors of the blocks in shaders/pbr.glsl.
struct LightData {
    glm::vec4 positionRange;
    glm::vec4 directionType;
    glm::vec4 colorIntensity;
    glm::vec4 cone;
};
struct CameraData {
    glm::mat4 viewProjection;
    glm::vec4 cameraPosition;
};
struct LightingData {
    glm::vec4 ambient;
    LightData lights[kMaxLights];
};
struct DisplayData {
    glm::vec4 exposure;
};
struct MaterialData {
    glm::vec4 baseColorFactor;
    glm::vec4 emissive;
    glm::vec4 factors;
    glm::vec4 alpha;
    glm::ivec4 texCoordSets;
    glm::ivec4 texCoordSets2;
    glm::mat4 uvTransforms[5];
};
struct ObjectData {
    glm::mat4 model;
    glm::mat4 normalMatrix;
};
constexpr size_t kObjectsPerChunk = 128; // 16 KiB: the smallest uniform block range every device allows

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

// The six planes of a Vulkan-convention (depth 0..1) view-projection, as (n, d) with n.p + d >= 0 inside.
std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& m) {
    const glm::vec4 r0{m[0][0], m[1][0], m[2][0], m[3][0]}, r1{m[0][1], m[1][1], m[2][1], m[3][1]},
        r2{m[0][2], m[1][2], m[2][2], m[3][2]}, r3{m[0][3], m[1][3], m[2][3], m[3][3]};
    return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
}

// False only when the box lies wholly outside one plane: partly visible boxes are kept.
bool intersects(const std::array<glm::vec4, 6>& planes, const Bounds& b) {
    for (const glm::vec4& p : planes) {
        const glm::vec3 far{p.x >= 0 ? b.max.x : b.min.x, p.y >= 0 ? b.max.y : b.min.y,
                            p.z >= 0 ? b.max.z : b.min.z};
        if (glm::dot(glm::vec3(p), far) + p.w < 0) return false;
    }
    return true;
}

enum Stream { Position, Normal, Tangent, UV0, UV1, Color, StreamCount };

struct GpuPrimitive {
    std::array<Buffer, StreamCount> streams;
    Buffer indices;
    uint32_t indexCount = 0;
    int material = -1;
    Bounds bounds;
};

struct GpuMaterial {
    Buffer uniforms;
    // Textures by binding 1..5; empty where the material has no such map.
    std::array<int, 5> textures{-1, -1, -1, -1, -1};
};

glm::mat4 asMat4(const glm::mat3& m) {
    return glm::mat4(m);
}

} // namespace

ToneMapper parseToneMapper(const std::string& name) {
    if (name == "none") return ToneMapper::None;
    if (name == "neutral" || name == "khronos-neutral") return ToneMapper::KhronosNeutral;
    if (name == "aces") return ToneMapper::Aces;
    fail(ErrorCode::InvalidArgument, "unknown tone mapper '" + name + "': use none, neutral or aces");
}

View frameBounds(const Bounds& bounds, float aspect, float yaw, float pitch, float distanceScale) {
    const Bounds b = bounds.empty() ? Bounds{glm::vec3(-1), glm::vec3(1)} : bounds;
    const float radius = std::max(glm::length(b.extent()) * 0.5f, 1e-6f);
    const float fov = 0.8f;
    const float distance = radius / std::sin(fov * 0.5f * std::min(aspect, 1.0f)) * distanceScale;
    const glm::vec3 dir{std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
    View v;
    v.position = b.center() + dir * distance;
    v.view = glm::lookAt(v.position, b.center(), glm::vec3(0, 1, 0));
    // Near and far from the bounds: near/far stays moderate whatever the model's scale.
    const float znear = std::max(distance - radius * 1.5f, distance * 0.01f);
    v.projection = glm::perspectiveRH_ZO(fov, aspect, znear, distance + radius * 1.5f);
    return v;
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

struct SceneRenderer::Impl {
    Device& device;
    std::filesystem::path shaderDir;
    const Scene* scene = nullptr;

    std::vector<std::vector<GpuPrimitive>> meshes;
    std::vector<GpuMaterial> materials;
    GpuMaterial defaultMaterial;
    // One GPU texture per (scene texture, colour space): colour maps are sRGB, data maps linear.
    std::map<std::pair<int, bool>, Texture> textures;
    std::vector<Sampler> samplers;
    Sampler defaultSampler;

    std::map<std::string, Shader> shaders;
    std::map<std::string, GraphicsPipeline> pipelines;
    uint64_t pipelineGeneration = 0; // counts clears of `pipelines`, which invalidate DrawRecord::pipeline
    ChangedUniform<CameraData> cameraUniforms;
    ChangedUniform<LightingData> lightingUniforms;
    ChangedUniform<DisplayData> displayUniforms;

    // One draw per (mesh instance, primitive), rebuilt when the scene's revision changes. Its pipeline is
    // chosen once per set of shading options, light count and targets, not per frame.
    struct DrawRecord {
        const GpuPrimitive* prim;
        int material; // -1: the default material
        uint32_t objectSlot;
        Bounds worldBounds;
        int pass; // 0 opaque, 1 mask, 2 blend
        const GraphicsPipeline* pipeline = nullptr;
        uint32_t pipelineOrder = 0; // first-use order of the pipeline, the primary sort key
    };
    std::vector<DrawRecord> records;
    uint64_t sceneRevision = 0;
    std::string recordsVariantKey;
    // Per-object transforms, one slot per mesh instance, in buffers of kObjectsPerChunk
    // (scene_interface.glsl); a chunk is written where its slots changed. Separate small buffers rather than
    // offsets into one large one: a draw then names its slot by first instance and binds nothing while the
    // chunk stays the same.
    std::vector<Buffer> objectChunks;
    std::vector<ObjectData> objectShadow;
    std::vector<MaterialData> materialShadow;

    // Targets, made once per size and sample count.
    uint32_t width = 0, height = 0, samples = 0;
    Format hdrFormat = Format::Undefined;
    bool linearOutput = false;
    Texture hdr, hdrResolved, depth;
    Sampler nearest;
    bool warnedLights = false;

    Impl(Device& d, std::filesystem::path dir) : device(d), shaderDir(std::move(dir)) {
        cameraUniforms.create(device, "camera uniforms");
        lightingUniforms.create(device, "lighting uniforms");
        displayUniforms.create(device, "display uniforms");
        nearest = device.createSampler({.minFilter = Filter::Nearest,
                                        .magFilter = Filter::Nearest,
                                        .mipFilter = MipFilter::None,
                                        .wrapU = WrapMode::ClampToEdge,
                                        .wrapV = WrapMode::ClampToEdge,
                                        .name = "nearest"});
        defaultSampler = device.createSampler({.maxAnisotropy = 8.0f, .name = "default"});
    }

    const Shader& shader(const std::string& file, const std::vector<ShaderDefine>& defines) {
        std::string key = file;
        for (const ShaderDefine& d : defines) key += "|" + d.name;
        auto it = shaders.find(key);
        if (it == shaders.end())
            it = shaders.emplace(key, device.loadShader(shaderDir / file, defines)).first;
        return it->second;
    }

    Texture& textureFor(int index, bool srgb) {
        auto it = textures.find({index, srgb});
        if (it != textures.end()) return it->second;
        const SceneTexture& t = scene->textures.at(size_t(index));
        const Image& img = scene->images.at(size_t(t.image));
        if (img.width == 0 || img.height == 0 || img.rgba.size() != size_t(img.width) * img.height * 4)
            fail(ErrorCode::InvalidArgument, "image '" + img.name + "' has no decoded pixels");
        Texture tex = device.createTexture({.format = srgb ? Format::RGBA8_SRGB : Format::RGBA8_UNORM,
                                            .width = img.width,
                                            .height = img.height,
                                            .mipLevels = kAllMips,
                                            .name = img.name + (srgb ? " (sRGB)" : " (linear)")});
        tex.upload(img.rgba.data(), img.rgba.size());
        CommandList cmd = device.createCommandList("mip generation");
        cmd.generateMips(tex);
        device.submit(cmd);
        return textures.emplace(std::make_pair(index, srgb), std::move(tex)).first->second;
    }

    static MaterialData materialData(const Material& m) {
        MaterialData data{};
        data.baseColorFactor = m.baseColorFactor;
        data.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
        data.factors = {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength};
        data.alpha = {m.alphaCutoff, 0, 0, 0};
        const TextureRef* refs[5] = {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion,
                                     &m.emissive};
        for (int i = 0; i < 5; ++i) {
            data.uvTransforms[i] = asMat4(refs[i]->transform.matrix());
            const int set = int(refs[i]->texCoord);
            if (i < 4)
                data.texCoordSets[i] = set;
            else
                data.texCoordSets2.x = set;
        }
        return data;
    }

    GpuMaterial makeMaterial(const Material& m, const std::string& name) {
        const MaterialData data = materialData(m);
        GpuMaterial g;
        const TextureRef* refs[5] = {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion,
                                     &m.emissive};
        for (int i = 0; i < 5; ++i) g.textures[size_t(i)] = refs[i]->texture;
        g.uniforms =
            device.createBuffer({sizeof(MaterialData), BufferUsage::Uniform, "material " + name}, &data);
        return g;
    }

    // After Scene::touch(): the draw records again, and only the object and material data that changed.
    void refreshScene() {
        if (scene->revision() == sceneRevision && !records.empty()) return;
        sceneRevision = scene->revision();
        records.clear();
        recordsVariantKey.clear();
        std::vector<ObjectData> objects;
        for (size_t n = 0; n < scene->nodes.size(); ++n) {
            const int mesh = scene->nodes[n].mesh;
            if (mesh < 0) continue;
            const glm::mat4& world = scene->world(int(n));
            const auto slot = uint32_t(objects.size());
            objects.push_back({world, asMat4(glm::inverseTranspose(glm::mat3(world)))});
            for (const GpuPrimitive& p : meshes[size_t(mesh)]) {
                const AlphaMode alpha =
                    p.material >= 0 ? scene->materials[size_t(p.material)].alphaMode : AlphaMode::Opaque;
                const int pass = alpha == AlphaMode::Opaque ? 0 : alpha == AlphaMode::Mask ? 1 : 2;
                records.push_back({&p, p.material, slot, p.bounds.transformed(world), pass});
            }
        }
        const size_t chunks = (objects.size() + kObjectsPerChunk - 1) / kObjectsPerChunk;
        if (objectChunks.size() != chunks) objectShadow.clear();
        while (objectChunks.size() < chunks)
            objectChunks.push_back(device.createBuffer(
                {kObjectsPerChunk * sizeof(ObjectData), BufferUsage::Uniform, "object uniforms"}));
        objectChunks.resize(chunks);
        // Per chunk, one upload of the span between its first and last changed slot: uploads cost per call
        // (Vulkan stages each one), bytes are cheap.
        for (size_t chunk = 0; chunk < chunks; ++chunk) {
            const size_t begin = chunk * kObjectsPerChunk,
                         end = std::min(objects.size(), begin + kObjectsPerChunk);
            size_t first = end, last = begin;
            for (size_t i = begin; i < end; ++i)
                if (i >= objectShadow.size() ||
                    std::memcmp(&objects[i], &objectShadow[i], sizeof(ObjectData)) != 0) {
                    first = std::min(first, i);
                    last = i;
                }
            if (first < end)
                objectChunks[chunk].upload(&objects[first], (last - first + 1) * sizeof(ObjectData),
                                           (first - begin) * sizeof(ObjectData));
        }
        objectShadow = std::move(objects);
        for (size_t i = 0; i < scene->materials.size() && i < materials.size(); ++i) {
            const MaterialData data = materialData(scene->materials[i]);
            if (i < materialShadow.size() && std::memcmp(&data, &materialShadow[i], sizeof data) == 0)
                continue;
            materials[i].uniforms.upload(&data, sizeof data);
            if (i < materialShadow.size()) materialShadow[i] = data;
        }
    }

    void upload(const Scene& s) {
        scene = &s;
        meshes.clear();
        materials.clear();
        textures.clear();
        samplers.clear(); // indexed by the scene's textures, like `textures`
        materialShadow.clear();
        for (size_t i = 0; i < s.materials.size(); ++i) {
            materials.push_back(makeMaterial(s.materials[i], s.materials[i].name));
            materialShadow.push_back(materialData(s.materials[i]));
        }
        records.clear();
        defaultMaterial = makeMaterial(Material{}, "default");
        for (const Mesh& mesh : s.meshes) {
            std::vector<GpuPrimitive> prims;
            for (const Primitive& p : mesh.primitives) {
                GpuPrimitive g;
                auto buffer = [&](const auto& data, const char* what) {
                    return data.empty() ? Buffer()
                                        : device.createBuffer({data.size() * sizeof(data[0]),
                                                               BufferUsage::Vertex, mesh.name + " " + what},
                                                              data.data());
                };
                g.streams[Position] = buffer(p.positions, "positions");
                g.streams[Normal] = buffer(p.normals, "normals");
                g.streams[Tangent] = buffer(p.tangents, "tangents");
                g.streams[UV0] = buffer(p.uv0, "uv0");
                g.streams[UV1] = buffer(p.uv1, "uv1");
                g.streams[Color] = buffer(p.colors, "colours");
                g.indices = device.createBuffer(
                    {p.indices.size() * 4, BufferUsage::Index, mesh.name + " indices"}, p.indices.data());
                g.indexCount = static_cast<uint32_t>(p.indices.size());
                g.material = p.material;
                g.bounds = p.bounds;
                prims.push_back(std::move(g));
            }
            meshes.push_back(std::move(prims));
        }
        // Textures are made on first use, so that unused images cost nothing.
    }

    // With linear output the forward pass writes (or resolves) straight into the output: no HDR colour target
    // of its own when single-sampled, no resolve target when multisampled.
    void ensureTargets(uint32_t w, uint32_t h, uint32_t msaa, Format format, bool linear) {
        if (w == width && h == height && msaa == samples && format == hdrFormat && linear == linearOutput)
            return;
        if (format != Format::RGBA16_FLOAT && format != Format::RGBA32_FLOAT)
            fail(ErrorCode::InvalidArgument,
                 "the HDR target must be RGBA16_FLOAT or RGBA32_FLOAT, not " + std::string(toString(format)));
        const Capabilities& caps = device.capabilities();
        if (!caps.supportsSampleCount(format, msaa) || !caps.supportsSampleCount(Format::D32_FLOAT, msaa)) {
            std::string list;
            for (uint32_t s : caps.sampleCounts(format))
                if (caps.supportsSampleCount(Format::D32_FLOAT, s))
                    list += (list.empty() ? "" : ", ") + std::to_string(s);
            fail(ErrorCode::Unsupported,
                 "MSAA " + std::to_string(msaa) + "x is not supported by this device; supported: " + list);
        }
        width = w, height = h, samples = msaa, hdrFormat = format, linearOutput = linear;
        const TextureUsage target = TextureUsage::RenderTarget | TextureUsage::TransferSrc;
        hdr = linear && msaa == 1
                  ? Texture()
                  : device.createTexture({.format = format,
                                          .width = w,
                                          .height = h,
                                          .samples = msaa,
                                          .usage = msaa > 1 ? target : target | TextureUsage::Sampled,
                                          .name = "hdr colour"});
        depth = device.createTexture({.format = Format::D32_FLOAT,
                                      .width = w,
                                      .height = h,
                                      .samples = msaa,
                                      .usage = TextureUsage::RenderTarget,
                                      .name = "depth"});
        hdrResolved = msaa > 1 && !linear ? device.createTexture({.format = format,
                                                                  .width = w,
                                                                  .height = h,
                                                                  .usage = target | TextureUsage::Sampled,
                                                                  .name = "hdr resolved"})
                                          : Texture();
        pipelines.clear();
        ++pipelineGeneration;
    }

    const GraphicsPipeline& materialPipeline(const MaterialVariant& variant) {
        const std::string key = variant.key();
        if (auto it = pipelines.find(key); it != pipelines.end()) return it->second;
        const Shader& s = shader(variant.type->shader, variant.defines);
        GraphicsPipelineDesc d;
        d.shader = &s;
        // One buffer per stream, bound only where the variant's shader reads it.
        static const VertexFormat formats[StreamCount] = {VertexFormat::Float3, VertexFormat::Float3,
                                                          VertexFormat::Float4, VertexFormat::Float2,
                                                          VertexFormat::Float2, VertexFormat::Float4};
        static const uint32_t strides[StreamCount] = {12, 12, 16, 8, 8, 16};
        for (uint32_t stream = 0; stream < StreamCount; ++stream)
            d.vertexLayout.buffers.push_back({strides[stream], false});
        for (const VertexInput& input : s.reflection().vertexInputs)
            d.vertexLayout.attributes.push_back({input.location, input.location, formats[input.location], 0});
        d.cullMode = variant.doubleSided ? CullMode::None : CullMode::Back;
        d.depth = {.testEnable = true, .writeEnable = !variant.blend, .compare = CompareOp::LessOrEqual};
        d.colorFormats = {hdrFormat};
        if (variant.blend) {
            BlendState b = BlendState::alpha();
            d.blend = {b};
        }
        d.depthFormat = Format::D32_FLOAT;
        d.samples = samples;
        d.name = key;
        return pipelines.emplace(key, device.createGraphicsPipeline(d)).first->second;
    }

    const GraphicsPipeline& tonemapPipeline(ToneMapper mapper, Format output) {
        std::vector<ShaderDefine> defines;
        if (mapper == ToneMapper::KhronosNeutral) defines.push_back({"TONEMAP_NEUTRAL"});
        if (mapper == ToneMapper::Aces) defines.push_back({"TONEMAP_ACES"});
        if (output != Format::RGBA8_SRGB) defines.push_back({"MANUAL_SRGB"});
        std::string key = "tonemap|" + std::string(toString(output));
        for (const ShaderDefine& d : defines) key += "|" + d.name;
        if (auto it = pipelines.find(key); it != pipelines.end()) return it->second;
        const Shader& s = shader("tonemap.glsl", defines);
        GraphicsPipelineDesc d;
        d.shader = &s;
        d.colorFormats = {output};
        d.name = key;
        return pipelines.emplace(key, device.createGraphicsPipeline(d)).first->second;
    }

    uint32_t writeFrame(const View& view, const RenderSettings& settings) {
        cameraUniforms.write({view.projection * view.view, glm::vec4(view.position, 1.0f)});
        LightingData l{};
        l.ambient = glm::vec4(settings.ambient, 0.0f);
        const FrameLights frameLights = collectLights(*scene, view.view, settings.defaultLight, kMaxLights);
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
                           glm::vec4(w.radiantColor, 1.0f), glm::vec4(w.coneScale, w.coneOffset, 0, 0)};
        }
        lightingUniforms.write(l);
        return uint32_t(count);
    }

    // Each record's pipeline for these options; recomputed only when they, the light count or the targets
    // change.
    void choosePipelines(const RenderSettings& settings, uint32_t lightCount) {
        std::string key = std::to_string(lightCount) + "|" + std::to_string(pipelineGeneration);
        for (const ShaderDefine& d : settings.shading) key += "|" + d.name + "=" + d.value;
        if (key == recordsVariantKey) return;
        static const Material kDefault;
        std::map<const GraphicsPipeline*, uint32_t> order;
        for (DrawRecord& r : records) {
            const Material& m = r.material >= 0 ? scene->materials[size_t(r.material)] : kDefault;
            const PrimitiveTraits traits{r.prim->streams[Tangent].valid(), r.prim->streams[Color].valid(),
                                         r.prim->streams[UV1].valid()};
            r.pipeline = &materialPipeline(selectVariant(m, traits, settings.shading, lightCount));
            r.pipelineOrder = order.emplace(r.pipeline, uint32_t(order.size())).first->second;
        }
        recordsVariantKey = key;
    }

    FrameStats render(CommandList& cmd, Texture& output, const View& view, const RenderSettings& settings) {
        if (!scene) fail(ErrorCode::InvalidUsage, "SceneRenderer::render before setScene");
        for (const ShaderDefine& option : settings.shading)
            if (option.name == "HALF_PRECISION" && !device.capabilities().shaderFloat16)
                fail(ErrorCode::Unsupported,
                     "HALF_PRECISION shading needs 16-bit float arithmetic in shaders, which " +
                         device.capabilities().deviceName + " lacks (Capabilities::shaderFloat16)");
        // Linear output asks for the HDR image as it is: the tone-mapping pass would only copy it.
        const bool linear = settings.toneMapper == ToneMapper::None && settings.exposure == 1.0f &&
                            output.format() == settings.hdrFormat;
        ensureTargets(output.width(), output.height(), settings.msaa, settings.hdrFormat, linear);
        const uint64_t uploadedBefore = device.stats().bytesUploaded;
        const CommandStats commandsBefore = cmd.stats();
        refreshScene();
        FrameStats stats;
        stats.lights = writeFrame(view, settings);
        choosePipelines(settings, stats.lights);

        struct Item {
            const DrawRecord* record;
            float depth;
        };
        std::vector<Item> items;
        items.reserve(records.size());
        const std::array<glm::vec4, 6> planes = frustumPlanes(view.projection * view.view);
        for (const DrawRecord& r : records) {
            ++stats.submitted;
            if (settings.frustumCulling && !intersects(planes, r.worldBounds)) {
                ++stats.culled;
                continue;
            }
            items.push_back({&r, -(view.view * glm::vec4(r.worldBounds.center(), 1.0f)).z});
        }
        // Opaque and masked draws by pipeline, then material, then chunk of objects, then front to back
        // (fewer state changes, early depth rejection); blended ones back to front, as compositing needs.
        std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
            const DrawRecord &ra = *a.record, &rb = *b.record;
            if (ra.pass != rb.pass) return ra.pass < rb.pass;
            if (ra.pass == 2) return a.depth > b.depth;
            if (ra.pipelineOrder != rb.pipelineOrder) return ra.pipelineOrder < rb.pipelineOrder;
            if (ra.material != rb.material) return ra.material < rb.material;
            if (ra.objectSlot / kObjectsPerChunk != rb.objectSlot / kObjectsPerChunk)
                return ra.objectSlot < rb.objectSlot;
            return a.depth < b.depth;
        });

        RenderPassDesc pass;
        pass.colors.push_back({.texture = linear && samples == 1 ? &output : &hdr,
                               .store = samples > 1 ? StoreOp::DontCare : StoreOp::Store,
                               .clearColor = {0.02f, 0.02f, 0.025f, 1.0f},
                               .resolveTarget = samples > 1 ? (linear ? &output : &hdrResolved) : nullptr});
        pass.depth = {.texture = &depth, .store = StoreOp::DontCare};
        pass.label = "forward";
        cmd.beginRenderPass(pass);
        static const char* names[5] = {"baseColorMap", "metallicRoughnessMap", "normalMap", "occlusionMap",
                                       "emissiveMap"};
        // Every draw states all it needs; the RHI drops the binds that change nothing (CommandList::stats).
        for (const Item& item : items) {
            const DrawRecord& r = *item.record;
            const GraphicsPipeline& pipeline = *r.pipeline;
            const GpuMaterial& gpu = r.material >= 0 ? materials[size_t(r.material)] : defaultMaterial;
            cmd.bindPipeline(pipeline);
            cmd.bindUniformBuffer("Camera", cameraUniforms.buffer);
            if (pipeline.reflection().findUniformBlock("Lighting"))
                cmd.bindUniformBuffer("Lighting", lightingUniforms.buffer);
            cmd.bindUniformBuffer("MaterialParams", gpu.uniforms);
            for (int i = 0; i < 5; ++i) {
                const int t = gpu.textures[size_t(i)];
                if (t < 0 || !pipeline.reflection().findSampledImage(names[i])) continue;
                const bool srgb = i == 0 || i == 4;
                const SceneTexture& st = scene->textures[size_t(t)];
                while (samplers.size() <= size_t(t)) samplers.emplace_back();
                if (!samplers[size_t(t)]) samplers[size_t(t)] = device.createSampler(st.sampler);
                cmd.bindTexture(names[i], textureFor(t, srgb), samplers[size_t(t)]);
            }
            for (const VertexInput& input : pipeline.reflection().vertexInputs) {
                const Buffer& b = r.prim->streams[input.location];
                if (!b.valid())
                    fail(ErrorCode::InvalidArgument,
                         "a primitive lacks the vertex stream at location " + std::to_string(input.location));
                cmd.bindVertexBuffer(input.location, b);
            }
            cmd.bindIndexBuffer(r.prim->indices, IndexType::UInt32);
            cmd.bindUniformBuffer("Objects", objectChunks[r.objectSlot / kObjectsPerChunk]);
            cmd.drawIndexed(r.prim->indexCount, 1, 0, 0, uint32_t(r.objectSlot % kObjectsPerChunk));
            ++stats.draws;
        }
        cmd.endRenderPass();
        stats.passes = 1;

        if (!linear) {
            RenderPassDesc tonemap;
            tonemap.colors.push_back({.texture = &output, .load = LoadOp::DontCare});
            tonemap.label = "tone mapping";
            cmd.beginRenderPass(tonemap);
            cmd.bindPipeline(tonemapPipeline(settings.toneMapper, output.format()));
            cmd.bindTexture("hdrImage", samples > 1 ? hdrResolved : hdr, nearest);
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
    impl_->upload(scene);
}
FrameStats SceneRenderer::render(CommandList& commands, Texture& output, const View& view,
                                 const RenderSettings& settings) {
    return impl_->render(commands, output, view, settings);
}
const Texture& SceneRenderer::hdrImage() const {
    if (impl_->linearOutput)
        fail(ErrorCode::InvalidUsage,
             "the last frame was rendered with linear output: its HDR image is the output "
             "texture itself");
    return impl_->samples > 1 ? impl_->hdrResolved : impl_->hdr;
}

} // namespace facet::renderer
