// The depth of shadow casters as a light sees them: one layer of the shadow map per pass. Alpha-masked
// materials cut their holes here too, so that a leaf's shadow has the leaf's shape.
#feature ALPHA_MASK
#feature HAS_BASE_COLOR_MAP
#feature HAS_VERTEX_COLOR
#feature HAS_UV1

#include "scene_interface.glsl"

#if defined(ALPHA_MASK) && defined(HAS_BASE_COLOR_MAP)
#define MASK_TEXTURED 1
#endif

layout(push_constant) uniform ShadowView {
    mat4 viewProjection; // world -> the layer's clip space
} shadowView;

#shader vert
layout(location = 0) in vec3 inPosition;
#ifdef MASK_TEXTURED
layout(location = 3) in vec2 inUV0;
#ifdef HAS_UV1
layout(location = 4) in vec2 inUV1;
#endif
#endif
#if defined(ALPHA_MASK) && defined(HAS_VERTEX_COLOR)
layout(location = 5) in vec4 inColor;
#endif

layout(location = 0) out vec4 vUV;
layout(location = 1) out float vAlpha;

void main() {
    ObjectData object = drawnObject();
    gl_Position = shadowView.viewProjection * (object.model * vec4(inPosition, 1.0));
    vUV = vec4(0.0);
#ifdef MASK_TEXTURED
    vUV.xy = inUV0;
#ifdef HAS_UV1
    vUV.zw = inUV1;
#endif
#endif
    vAlpha = 1.0;
#if defined(ALPHA_MASK) && defined(HAS_VERTEX_COLOR)
    vAlpha = inColor.a;
#endif
}

#shader frag
layout(location = 0) in vec4 vUV;
layout(location = 1) in float vAlpha;

#ifdef ALPHA_MASK
#include "material_params.glsl"
#ifdef MASK_TEXTURED
layout(set = 1, binding = 1) uniform sampler2D baseColorMap;
#endif
#endif

void main() {
#ifdef ALPHA_MASK
    float alpha = material.baseColorFactor.a * vAlpha;
#ifdef MASK_TEXTURED
    vec2 uv = material.texCoordSets.x == 1 ? vUV.zw : vUV.xy;
    alpha *= texture(baseColorMap, (mat3(material.uvTransforms[0]) * vec3(uv, 1.0)).xy).a;
#endif
    if (alpha < material.alpha.x) discard;
#endif
}
