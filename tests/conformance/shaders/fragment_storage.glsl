// A fragment shader that counts its invocations in a storage buffer: storage writes from a graphics stage.
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(std430, set = 0, binding = 0) buffer Counter {
    uint fragments;
} counter;
layout(location = 0) out vec4 outColor;

void main() {
    atomicAdd(counter.fragments, 1u);
    outColor = vec4(1.0);
}
