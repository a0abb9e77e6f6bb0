// Samples a 2D texture at one coordinate from push constants, into every pixel of the target.
#shader vert
layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = vec4(inPosition, 1.0);
}

#shader frag
layout(push_constant) uniform Sampling {
    vec2 uv;
} sampling;
layout(set = 0, binding = 0) uniform sampler2D image;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = texture(image, sampling.uv);
}
