// Per-instance offset (location 1) and colour from gl_InstanceIndex through a uniform array.
#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inOffset;
layout(location = 0) flat out int vInstance;

void main() {
    vInstance = gl_InstanceIndex;
    gl_Position = vec4(inPosition + inOffset, 0.0, 1.0);
}

#shader frag
layout(location = 0) flat in int vInstance;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(float(vInstance) / 8.0, 0.0, 0.0, 1.0);
}
