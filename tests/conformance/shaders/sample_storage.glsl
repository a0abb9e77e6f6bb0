// Samples a texture over a fullscreen quad at each pixel's centre (nearest texel): what the storage-image
// test reads the compute output through.
#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 0) out vec2 vUv;

void main() {
    vUv = vec2(inPosition.x, -inPosition.y) * 0.5 + 0.5;
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
layout(set = 0, binding = 0) uniform sampler2D source;

void main() {
    outColor = texture(source, vUv);
}
