// facet-particles' drawing: one camera-facing quad per living particle, read from the storage buffers by
// gl_InstanceIndex (the draw list) and gl_VertexIndex (the corner), blended additively.
#shader vert
struct Particle {
    vec4 positionLife;
    vec4 velocity;
};
layout(std430, set = 0, binding = 0) readonly buffer Particles {
    Particle particles[];
} state;
layout(std430, set = 0, binding = 2) readonly buffer Visible {
    uint indices[];
} visible;
layout(push_constant) uniform Camera {
    mat4 viewProjection;
    vec2 pixelSize; // 2 / target size: a quad's half extent in NDC is a few pixels
} camera;
layout(location = 0) out vec2 vCorner;
layout(location = 1) out vec3 vColor;

void main() {
    const Particle p = state.particles[visible.indices[gl_InstanceIndex]];
    const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    vCorner = corners[gl_VertexIndex];
    const vec4 centre = camera.viewProjection * vec4(p.positionLife.xyz, 1.0);
    gl_Position = centre + vec4(vCorner * camera.pixelSize * 2.5 * centre.w, 0.0, 0.0);
    const float speed = length(p.velocity.xyz);
    vColor = mix(vec3(1.0, 0.35, 0.1), vec3(0.3, 0.6, 1.0), clamp(speed / 5.0, 0.0, 1.0)) *
             clamp(p.positionLife.w, 0.0, 1.0);
}

#shader frag
layout(location = 0) in vec2 vCorner;
layout(location = 1) in vec3 vColor;
layout(location = 0) out vec4 outColor;

void main() {
    const float fade = max(1.0 - dot(vCorner, vCorner), 0.0);
    outColor = vec4(vColor * fade * 0.3, 1.0);
}
