#include "facet/renderer/material_variant.hpp"

#include "facet/error.hpp"
#include "material_slots.hpp"

#include <algorithm>
#include <map>

namespace facet::renderer {
namespace {

bool usesSet1(const Material& m) {
    for (const detail::TextureSlotInfo& slot : detail::kTextureSlots)
        if ((m.*slot.ref).present() && (m.*slot.ref).texCoord == 1) return true;
    return false;
}

std::vector<ShaderDefine> pbrFeatures(const Material& m, const PrimitiveTraits& p) {
    std::vector<ShaderDefine> d;
    if (m.baseColor.present()) d.push_back({"HAS_BASE_COLOR_MAP"});
    if (m.metallicRoughness.present()) d.push_back({"HAS_METALLIC_ROUGHNESS_MAP"});
    const bool coated = m.clearcoatFactor > 0.0f;
    if (m.normal.present()) d.push_back({"HAS_NORMAL_MAP"});
    // A tangent frame only matters under a normal map, the base's or the clear coat's.
    if ((m.normal.present() || (coated && m.clearcoatNormal.present())) && p.tangents)
        d.push_back({"HAS_TANGENTS"});
    if (m.occlusion.present()) d.push_back({"HAS_OCCLUSION_MAP"});
    if (m.emissive.present()) d.push_back({"HAS_EMISSIVE_MAP"});
    // KHR_materials_ior and KHR_materials_specular: a dielectric lobe of its own only where they change it.
    if (m.customDielectric()) {
        d.push_back({"CUSTOM_DIELECTRIC"});
        if (m.specular.present()) d.push_back({"HAS_SPECULAR_MAP"});
        if (m.specularColor.present()) d.push_back({"HAS_SPECULAR_COLOR_MAP"});
        if (m.specularGlossiness) d.push_back({"SPECULAR_GLOSSINESS"});
    }
    // KHR_materials_clearcoat: a second specular lobe over the material, only where the coat is not zero.
    if (coated) {
        d.push_back({"CLEARCOAT"});
        if (m.clearcoat.present()) d.push_back({"HAS_CLEARCOAT_MAP"});
        if (m.clearcoatRoughness.present()) d.push_back({"HAS_CLEARCOAT_ROUGHNESS_MAP"});
        if (m.clearcoatNormal.present()) d.push_back({"HAS_CLEARCOAT_NORMAL_MAP"});
    }
    // KHR_materials_sheen: only where its colour is not black.
    if (m.sheenColorFactor != glm::vec3(0.0f)) {
        d.push_back({"SHEEN"});
        if (m.sheenColor.present()) d.push_back({"HAS_SHEEN_COLOR_MAP"});
        if (m.sheenRoughness.present()) d.push_back({"HAS_SHEEN_ROUGHNESS_MAP"});
    }
    // KHR_materials_transmission, and KHR_materials_volume's medium below it (without transmission a
    // volume has nothing to do).
    if (m.transmissionFactor > 0.0f) {
        d.push_back({"TRANSMISSION"});
        if (m.transmission.present()) d.push_back({"HAS_TRANSMISSION_MAP"});
        if (m.thicknessFactor > 0.0f) {
            d.push_back({"VOLUME"});
            if (m.thickness.present()) d.push_back({"HAS_THICKNESS_MAP"});
        }
    }
    if (p.vertexColors) d.push_back({"HAS_VERTEX_COLOR"});
    if (usesSet1(m) && p.uv1) d.push_back({"HAS_UV1"});
    if (m.alphaMode == AlphaMode::Mask) d.push_back({"ALPHA_MASK"});
    return d;
}

// KHR_materials_unlit: base colour (factor, map, vertex colour) and alpha, nothing else.
std::vector<ShaderDefine> unlitFeatures(const Material& m, const PrimitiveTraits& p) {
    std::vector<ShaderDefine> d;
    if (m.baseColor.present()) d.push_back({"HAS_BASE_COLOR_MAP"});
    if (p.vertexColors) d.push_back({"HAS_VERTEX_COLOR"});
    if (m.baseColor.present() && m.baseColor.texCoord == 1 && p.uv1) d.push_back({"HAS_UV1"});
    if (m.alphaMode == AlphaMode::Mask) d.push_back({"ALPHA_MASK"});
    return d;
}

std::map<std::string, MaterialType>& registry() {
    static std::map<std::string, MaterialType> types = {
        {"pbr",
         {"pbr",
          "pbr.glsl",
          pbrFeatures,
          {"FAST_VISIBILITY", "FRESNEL_POW", "SPECULAR_AA", "HALF_PRECISION", "IMAGE_BASED_LIGHTING",
           "IBL_BRUTE_FORCE", "SHADOWS", "SHOW_SHADOW_CASCADES"},
          true}},
        {"unlit", {"unlit", "unlit.glsl", unlitFeatures}},
    };
    return types;
}

} // namespace

void registerMaterialType(MaterialType type) {
    if (type.name.empty() || type.shader.empty() || !type.features)
        fail(ErrorCode::InvalidArgument, "a material type needs a name, a shader and a feature function");
    const std::string name = type.name;
    registry()[name] = std::move(type);
}

const MaterialType& materialType(const std::string& name) {
    auto it = registry().find(name);
    if (it == registry().end()) fail(ErrorCode::InvalidArgument, "unknown material type '" + name + "'");
    return it->second;
}

std::string MaterialVariant::key() const {
    std::string k = type ? type->name : "?";
    k += blend ? "|blend" : "|opaque";
    k += doubleSided ? "|two-sided" : "|one-sided";
    if (mirrored) k += "|mirrored";
    for (const ShaderDefine& d : defines) k += "|" + d.name + (d.value == "1" ? "" : "=" + d.value);
    return k;
}

MaterialVariant selectVariant(const Material& m, const PrimitiveTraits& primitive,
                              const std::vector<ShaderDefine>& shading, uint32_t lightCount) {
    MaterialVariant v;
    v.type = &materialType(m.type);
    v.defines = v.type->features(m, primitive);
    for (const ShaderDefine& option : shading)
        if (std::find(v.type->shadingOptions.begin(), v.type->shadingOptions.end(), option.name) !=
            v.type->shadingOptions.end())
            v.defines.push_back(option);
    if (v.type->lit) v.defines.push_back({"LIGHT_COUNT", std::to_string(lightCount)});
    v.blend = m.alphaMode == AlphaMode::Blend;
    v.doubleSided = m.doubleSided;
    std::sort(v.defines.begin(), v.defines.end(),
              [](const ShaderDefine& a, const ShaderDefine& b) { return a.name < b.name; });
    return v;
}

} // namespace facet::renderer
