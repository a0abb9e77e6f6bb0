// Positions in NDC and one colour for the whole draw from a uniform block.
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform Colour {
    vec4 value;
} colour;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = colour.value;
}
