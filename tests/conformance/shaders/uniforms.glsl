// Uniform blocks in two sets; members at std140 offsets that the test writes from reflection.
#include "common.glsl"
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform Material {
    float scale;      // offset 0
    vec3 tint;        // offset 16
    vec2 bias;        // offset 32
    mat2 unused;      // offset 48 (std140: two vec4 columns)
    vec4 extra;       // offset 80
} material;
layout(set = 1, binding = 2) uniform Frame {
    vec4 add;
} frame;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(material.tint * material.scale + vec3(material.bias, material.extra.w) + frame.add.xyz, 1.0);
}
