// Material types and the shader variant a material needs: only the features it uses.
//
// A material type is a shader source plus a function that picks that shader's `#feature` defines for a
// material and the primitive it is drawn on. Adding one is a new .glsl file and a MaterialType registered by
// name (docs/materials.md walks through the built-in "unlit" type).
#pragma once

#include "facet/renderer/scene.hpp"
#include "facet/shader_types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace facet::renderer {

// What a primitive offers a shader besides positions and normals.
struct PrimitiveTraits {
    bool tangents = false;
    bool vertexColors = false;
    bool uv1 = false;
};

struct MaterialType {
    std::string name;   // what Material::type names
    std::string shader; // file in the shader folder
    std::function<std::vector<ShaderDefine>(const Material&, const PrimitiveTraits&)> features;
    // Renderer-wide shading options (RenderSettings::shading) this type's shader accepts.
    std::vector<std::string> shadingOptions;
    // Lit shaders include scene_lighting.glsl: their variants are compiled for the scene's light count.
    bool lit = false;
};

// The built-in types: "pbr" (shaders/pbr.glsl, glTF metallic-roughness) and "unlit" (shaders/unlit.glsl,
// KHR_materials_unlit). Registering a name again replaces it.
void registerMaterialType(MaterialType type);
const MaterialType& materialType(const std::string& name); // throws Error(InvalidArgument) for unknown names

struct MaterialVariant {
    const MaterialType* type = nullptr;
    std::vector<ShaderDefine> defines; // sorted
    bool blend = false;
    bool doubleSided = false;
    // Drawn by a node whose transform mirrors (a negative determinant): glTF makes its clockwise triangles the
    // front ones. Set by the renderer per draw, not by selectVariant.
    bool mirrored = false;
    std::string key() const; // identifies the shader variant and its pipeline state
};

// `shading` are renderer-wide options; the ones the material's type accepts join its defines. Lit types get
// LIGHT_COUNT = lightCount.
MaterialVariant selectVariant(const Material& material, const PrimitiveTraits& primitive,
                              const std::vector<ShaderDefine>& shading = {}, uint32_t lightCount = 0);

} // namespace facet::renderer
