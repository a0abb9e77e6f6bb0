// Positions in NDC (z from the vertex, default 0), one colour for the draw from push constants.
#shader vert
layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = vec4(inPosition, 1.0);
    gl_PointSize = 1.0;
}

#shader frag
layout(push_constant) uniform DrawConstants {
    vec4 color;
} draw;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = draw.color;
}
