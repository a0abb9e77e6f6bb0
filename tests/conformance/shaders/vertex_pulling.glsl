// Positions read by the vertex shader from a storage buffer by gl_VertexIndex (no vertex buffer), and a
// texture sampled in a compute-written buffer's place: what GPU-driven renderers do.
#shader vert
layout(std430, set = 0, binding = 0) readonly buffer Positions {
    vec2 positions[];
} positions;

void main() {
    gl_Position = vec4(positions.positions[gl_VertexIndex], 0.0, 1.0);
}

#shader frag
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(1.0, 0.5, 0.0, 1.0);
}
