// Samples a 2D texture (or a layer of an array) at the interpolated UV; EXPLICIT_LOD picks the level.
#feature ARRAY
#feature EXPLICIT_LOD
#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUV;
layout(location = 0) out vec2 vUV;

void main() {
    vUV = inUV;
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) in vec2 vUV;
layout(location = 0) out vec4 outColor;
layout(push_constant) uniform Sampling {
    float lod;
    float layer;
} sampling;
#ifdef ARRAY
layout(set = 0, binding = 0) uniform sampler2DArray image;
#else
layout(set = 0, binding = 0) uniform sampler2D image;
#endif

void main() {
#ifdef ARRAY
    vec3 coord = vec3(vUV, sampling.layer);
#else
    vec2 coord = vUV;
#endif
#ifdef EXPLICIT_LOD
    outColor = textureLod(image, coord, sampling.lod);
#else
    outColor = texture(image, coord);
#endif
}
