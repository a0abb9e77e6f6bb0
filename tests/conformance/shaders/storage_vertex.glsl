// Draws positions from a vertex buffer with a colour per instance from gl_InstanceIndex (base instance
// included): the indirect draw tests' shader.
#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 0) flat out uint vInstance;

void main() {
    vInstance = uint(gl_InstanceIndex);
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) flat in uint vInstance;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(0.25 * float(vInstance + 1u), 1.0, 0.0, 1.0);
}
