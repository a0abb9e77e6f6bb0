#include "gpu_scene.hpp"

#include "facet/error.hpp"
#include "mip_chain.hpp"

#include <cstring>

namespace facet::renderer::detail {
namespace {

template <class T>
std::span<const std::byte> bytes(const std::vector<T>& v) {
    return std::as_bytes(std::span(v));
}

} // namespace

std::span<const std::byte> streamData(const Primitive& p, Stream stream) {
    switch (stream) {
    case Position:
        return bytes(p.positions);
    case Normal:
        return bytes(p.normals);
    case Tangent:
        return bytes(p.tangents);
    case UV0:
        return bytes(p.uv0);
    case UV1:
        return bytes(p.uv1);
    case Color:
        return bytes(p.colors);
    case StreamCount:
        break;
    }
    return {};
}

MaterialData materialData(const Material& m) {
    MaterialData data{};
    data.baseColorFactor = m.baseColorFactor;
    data.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
    data.factors = {m.metallicFactor, m.specularGlossiness ? m.glossinessFactor : m.roughnessFactor,
                    m.normalScale, m.occlusionStrength};
    data.alpha = {m.alphaCutoff, 0, 0, 0};
    data.dielectric = glm::vec4(m.dielectricF0Factor(), m.specularFactor);
    data.clearcoat = {m.clearcoatFactor, m.clearcoatRoughnessFactor, m.clearcoatNormalScale, 0.0f};
    data.sheen = glm::vec4(m.sheenColorFactor, m.sheenRoughnessFactor);
    data.transmission = {m.transmissionFactor, m.thicknessFactor, m.ior, 0.0f};
    data.absorption = glm::vec4(m.absorption(), 0.0f);
    for (uint32_t slot = 0; slot < TextureSlotCount; ++slot) {
        const TextureRef& ref = m.*kTextureSlots[slot].ref;
        data.uvTransforms[slot] = glm::mat4(ref.transform.matrix());
        const int set = int(ref.texCoord);
        glm::ivec4* sets[] = {&data.texCoordSets, &data.texCoordSets2, &data.texCoordSets3,
                              &data.texCoordSets4};
        (*sets[slot / 4])[int(slot % 4)] = set;
    }
    return data;
}

void GpuScene::upload(const Scene& scene) {
    meshes_.clear();
    materials_.clear();
    materialShadow_.clear();
    textures_.clear();
    samplers_.clear();
    for (const Material& m : scene.materials) {
        materials_.push_back(makeMaterial(scene, m));
        materialShadow_.push_back(materialData(m));
    }
    defaultMaterial_ = makeMaterial(scene, Material{});
    for (const Mesh& mesh : scene.meshes) {
        std::vector<GpuPrimitive> prims;
        for (const Primitive& p : mesh.primitives) {
            GpuPrimitive g;
            for (uint32_t s = 0; s < StreamCount; ++s) {
                const std::span<const std::byte> data = streamData(p, Stream(s));
                if (!data.empty())
                    g.streams[s] = device_.createBuffer(
                        {data.size(), BufferUsage::Vertex, mesh.name + " " + kStreams[s].name}, data.data());
            }
            g.indices = device_.createBuffer(
                {p.indices.size() * 4, BufferUsage::Index, mesh.name + " indices"}, p.indices.data());
            g.indexCount = static_cast<uint32_t>(p.indices.size());
            g.bounds = p.bounds;
            prims.push_back(std::move(g));
        }
        meshes_.push_back(std::move(prims));
    }
}

GpuMaterial GpuScene::makeMaterial(const Scene& scene, const Material& m) {
    const MaterialData data = materialData(m);
    GpuMaterial g;
    for (uint32_t slot = 0; slot < TextureSlotCount; ++slot) {
        const int index = (m.*kTextureSlots[slot].ref).texture;
        if (index < 0) continue;
        g.textures[slot] = &texture(scene, index, kTextureSlots[slot].srgb);
        auto sampler = samplers_.find(index);
        if (sampler == samplers_.end())
            sampler =
                samplers_.emplace(index, device_.createSampler(scene.textures.at(size_t(index)).sampler))
                    .first;
        g.samplers[slot] = &sampler->second;
    }
    g.uniforms = device_.createBuffer(
        {sizeof(MaterialData), BufferUsage::Uniform, "material " + (m.name.empty() ? "default" : m.name)},
        &data);
    return g;
}

const Texture& GpuScene::texture(const Scene& scene, int index, bool srgb) {
    auto it = textures_.find({index, srgb});
    if (it != textures_.end()) return it->second;
    const SceneTexture& t = scene.textures.at(size_t(index));
    const Image& img = scene.images.at(size_t(t.image));
    if (img.width == 0 || img.height == 0 || img.rgba.size() != size_t(img.width) * img.height * 4)
        fail(ErrorCode::InvalidArgument, "image '" + img.name + "' has no decoded pixels");
    Texture tex = device_.createTexture({.format = srgb ? Format::RGBA8_SRGB : Format::RGBA8_UNORM,
                                         .width = img.width,
                                         .height = img.height,
                                         .mipLevels = kAllMips,
                                         .name = img.name + (srgb ? " (sRGB)" : " (linear)")});
    tex.upload(img.rgba.data(), img.rgba.size());
    std::vector<uint8_t> level = img.rgba;
    for (uint32_t mip = 1; mip < tex.desc().mipLevels; ++mip) {
        level = detail::halveRgba8(level, tex.width(mip - 1), tex.height(mip - 1), srgb);
        tex.upload(level.data(), level.size(), mip);
    }
    return textures_.emplace(std::make_pair(index, srgb), std::move(tex)).first->second;
}

void GpuScene::refreshMaterials(const Scene& scene) {
    for (size_t i = 0; i < scene.materials.size() && i < materials_.size(); ++i) {
        const MaterialData data = materialData(scene.materials[i]);
        if (std::memcmp(&data, &materialShadow_[i], sizeof data) == 0) continue;
        materials_[i].uniforms.upload(&data, sizeof data);
        materialShadow_[i] = data;
    }
}

} // namespace facet::renderer::detail
