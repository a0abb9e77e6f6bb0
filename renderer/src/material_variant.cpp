#include "facet/renderer/material_variant.hpp"

#include <algorithm>

namespace facet::renderer {

std::string MaterialVariant::key() const {
    std::string k = blend ? "blend" : "opaque";
    k += doubleSided ? "|two-sided" : "|one-sided";
    for (const ShaderDefine& d : defines) k += "|" + d.name;
    return k;
}

MaterialVariant selectVariant(const Material& m, bool hasTangents, bool hasVertexColors, bool hasUV1) {
    MaterialVariant v;
    auto add = [&](const char* name) { v.defines.push_back({name}); };
    if (m.baseColor.present()) add("HAS_BASE_COLOR_MAP");
    if (m.metallicRoughness.present()) add("HAS_METALLIC_ROUGHNESS_MAP");
    if (m.normal.present()) {
        add("HAS_NORMAL_MAP");
        if (hasTangents) add("HAS_TANGENTS"); // a tangent frame is only needed under a normal map
    }
    if (m.occlusion.present()) add("HAS_OCCLUSION_MAP");
    if (m.emissive.present()) add("HAS_EMISSIVE_MAP");
    if (hasVertexColors) add("HAS_VERTEX_COLOR");
    const bool usesUV1 = (m.baseColor.present() && m.baseColor.texCoord == 1) ||
                         (m.metallicRoughness.present() && m.metallicRoughness.texCoord == 1) ||
                         (m.normal.present() && m.normal.texCoord == 1) ||
                         (m.occlusion.present() && m.occlusion.texCoord == 1) ||
                         (m.emissive.present() && m.emissive.texCoord == 1);
    if (usesUV1 && hasUV1) add("HAS_UV1");
    if (m.alphaMode == AlphaMode::Mask) add("ALPHA_MASK");
    v.blend = m.alphaMode == AlphaMode::Blend;
    v.doubleSided = m.doubleSided;
    std::sort(v.defines.begin(), v.defines.end(),
              [](const ShaderDefine& a, const ShaderDefine& b) { return a.name < b.name; });
    return v;
}

} // namespace facet::renderer
