// The tutorial's cube: a texture lit by one directional light, with a little ambient light.
// ENCODE_SRGB: the target stores what it is given (a UNORM swapchain image), so the shader encodes the linear
// colour to sRGB itself; an sRGB target encodes on writing.
#feature ENCODE_SRGB
#shader vert
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec4 lightDirection; // towards the light, world space
} camera;

layout(push_constant) uniform Object {
    mat4 model; // a rotation: it turns normals as it turns positions
} object;

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;

void main() {
    vNormal = mat3(object.model) * inNormal;
    vUv = inUv;
    gl_Position = camera.viewProjection * object.model * vec4(inPosition, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec4 lightDirection;
} camera;
layout(set = 0, binding = 1) uniform sampler2D albedo;

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec2 vUv;
layout(location = 0) out vec4 outColor;

vec3 encodeSrgb(vec3 linear) {
    return mix(12.92 * linear, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, linear));
}

void main() {
    const float lambert = max(dot(normalize(vNormal), camera.lightDirection.xyz), 0.0);
    const vec3 color = texture(albedo, vUv).rgb * (0.15 + 0.85 * lambert);
#ifdef ENCODE_SRGB
    outColor = vec4(encodeSrgb(color), 1.0);
#else
    outColor = vec4(color, 1.0);
#endif
}
