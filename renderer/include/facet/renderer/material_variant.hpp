// Which shader variant and pipeline state a material needs: only the features it uses.
#pragma once

#include "facet/renderer/scene.hpp"
#include "facet/shader_types.hpp"

#include <string>
#include <vector>

namespace facet::renderer {

struct MaterialVariant {
    std::vector<ShaderDefine> defines; // sorted; what pbr.glsl compiles in
    bool blend = false;
    bool doubleSided = false;
    std::string key() const; // identifies the variant and its state
};

// `hasTangents` and `hasVertexColors`, `hasUV1` describe the primitive the material is drawn on.
MaterialVariant selectVariant(const Material& material, bool hasTangents, bool hasVertexColors, bool hasUV1);

} // namespace facet::renderer
