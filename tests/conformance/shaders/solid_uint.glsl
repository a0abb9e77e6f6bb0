// One unsigned integer colour for the draw from push constants, for integer colour targets.
#shader vert
layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = vec4(inPosition, 1.0);
}

#shader frag
layout(push_constant) uniform DrawConstants {
    uvec4 value;
} draw;
layout(location = 0) out uvec4 outValue;

void main() {
    outValue = draw.value;
}
