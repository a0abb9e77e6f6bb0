// The drawstress workload of shared/notes/bench-workloads.md: cubes with a per-draw offset and brightness, a
// nearest-sampled 8x8 texture. NO_FRAGMENTS collapses every vertex to the origin, so nothing is rasterised.
#feature NO_FRAGMENTS
// The per-draw data from a uniform block bound at a new range per draw, instead of push constants: one of the
// raw OpenGL baselines (facet-bench --overhead).
#feature PER_DRAW_BLOCK

#shader vert
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec2 inUV;
layout(location = 2) in float inBrightness;
layout(set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
} camera;
#ifdef PER_DRAW_BLOCK
layout(set = 0, binding = 2) uniform PerDraw {
    vec4 offsetBrightness;
} perDraw;
#else
layout(push_constant) uniform PerDraw {
    vec4 offsetBrightness;
} perDraw;
#endif
layout(location = 0) out vec2 vUV;
layout(location = 1) out float vBrightness;

void main() {
    vUV = inUV;
    vBrightness = inBrightness * perDraw.offsetBrightness.w;
#ifdef NO_FRAGMENTS
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
#else
    gl_Position = camera.viewProjection * vec4(inPosition + perDraw.offsetBrightness.xyz, 1.0);
#endif
}

#shader frag
layout(set = 0, binding = 1) uniform sampler2D image;
layout(location = 0) in vec2 vUV;
layout(location = 1) in float vBrightness;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = texture(image, vUV) * vBrightness;
}
