// Two colour outputs.
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) out vec4 outFirst;
layout(location = 1) out vec4 outSecond;

void main() {
    outFirst = vec4(1.0, 0.0, 0.0, 1.0);
    outSecond = vec4(0.0, 0.0, 1.0, 1.0);
}
