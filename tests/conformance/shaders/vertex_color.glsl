// A float vertex attribute of any width at location 1, passed straight to the output.
#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec4 inValue;
layout(location = 0) out vec4 vValue;

void main() {
    vValue = inValue;
    gl_Position = vec4(inPosition, 0.0, 1.0);
    gl_PointSize = 1.0;
}

#shader frag
layout(location = 0) in vec4 vValue;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vValue;
}
