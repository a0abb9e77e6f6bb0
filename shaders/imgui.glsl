// Dear ImGui's triangles: a position in pixels, texture coordinates into the font atlas (or a user texture) and
// a colour. ImGui's colours are sRGB-encoded and it blends them as they are, so into a UNORM target (a
// swapchain image) they are written unchanged; LINEAR_TARGET decodes them for a target that encodes sRGB on
// writing (RGBA8_SRGB) or holds linear values (RGBA16_FLOAT), so that the UI looks the same in all three.
#feature LINEAR_TARGET

layout(push_constant) uniform Frame {
    vec2 scale;     // pixels to NDC: 2 / display size
    vec2 translate; // -1 - display position * scale
} frame;

#shader vert
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor;
layout(location = 0) out vec2 vUv;
layout(location = 1) out vec4 vColor;

void main() {
    vUv = inUv;
    vColor = inColor;
    // ImGui's y grows downwards and Facet's NDC +y is up: row 0 is the top on both backends.
    const vec2 ndc = inPosition * frame.scale + frame.translate;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform sampler2D uiTexture;
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec4 vColor;
layout(location = 0) out vec4 outColor;

vec3 decodeSrgb(vec3 encoded) {
    return mix(encoded / 12.92, pow((encoded + 0.055) / 1.055, vec3(2.4)), step(0.04045, encoded));
}

void main() {
    vec4 color = vColor * texture(uiTexture, vUv);
#ifdef LINEAR_TARGET
    color.rgb = decodeSrgb(color.rgb);
#endif
    outColor = color;
}
