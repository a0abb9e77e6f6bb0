// KHR_materials_unlit: the base colour (factor, map, vertex colour) as radiance, with alpha; no lighting.
// The worked example of docs/materials.md.
#feature HAS_BASE_COLOR_MAP
#feature HAS_VERTEX_COLOR
#feature HAS_UV1
#feature ALPHA_MASK

#include "scene_interface.glsl"

#shader vert
layout(location = 0) in vec3 inPosition;
#ifdef HAS_BASE_COLOR_MAP
layout(location = 3) in vec2 inUV0;
#endif
#ifdef HAS_UV1
layout(location = 4) in vec2 inUV1;
#endif
#ifdef HAS_VERTEX_COLOR
layout(location = 5) in vec4 inColor;
#endif

layout(location = 0) out vec4 vUV;
layout(location = 1) out vec4 vColor;

void main() {
    vUV = vec4(0.0);
#ifdef HAS_BASE_COLOR_MAP
    vUV.xy = inUV0;
#endif
#ifdef HAS_UV1
    vUV.zw = inUV1;
#endif
#ifdef HAS_VERTEX_COLOR
    vColor = inColor;
#else
    vColor = vec4(1.0);
#endif
    ObjectData object = drawnObject();
    gl_Position = camera.viewProjection * (object.model * vec4(inPosition, 1.0));
}

#shader frag
#include "material_params.glsl"
#ifdef HAS_BASE_COLOR_MAP
layout(set = 1, binding = 1) uniform sampler2D baseColorMap;
#endif

layout(location = 0) in vec4 vUV;
layout(location = 1) in vec4 vColor;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 color = material.baseColorFactor * vColor;
#ifdef HAS_BASE_COLOR_MAP
    vec2 uv = material.texCoordSets.x == 1 ? vUV.zw : vUV.xy;
    color *= texture(baseColorMap, (mat3(material.uvTransforms[0]) * vec3(uv, 1.0)).xy);
#endif
#ifdef ALPHA_MASK
    if (color.a < material.alpha.x) discard;
    color.a = 1.0;
#endif
    outColor = color;
}
