// An integer vertex attribute at location 1; the fragment writes it as float (targets are RGBA32F).
#feature SIGNED
#shader vert
layout(location = 0) in vec2 inPosition;
#ifdef SIGNED
layout(location = 1) in ivec4 inValue;
#else
layout(location = 1) in uvec4 inValue;
#endif
layout(location = 0) flat out vec4 vValue;

void main() {
    vValue = vec4(inValue);
    gl_Position = vec4(inPosition, 0.0, 1.0);
    gl_PointSize = 1.0;
}

#shader frag
layout(location = 0) flat in vec4 vValue;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vValue;
}
