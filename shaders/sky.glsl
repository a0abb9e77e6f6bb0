// The environment behind the scene: a full-screen triangle at the far plane, drawn before the geometry with
// the depth test on and depth writes off, looking up each pixel's view direction in the environment cube
// (level 0, or a blurred level of the specular cube).
#shader vert
layout(location = 0) out vec2 vNdc;
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    vNdc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform samplerCube environment;
layout(set = 0, binding = 1) uniform Sky {
    mat4 inverseViewProjection; // of the view's rotation only: directions, not positions
    vec4 params;                // x intensity, y level, z and w cos and sin of the environment's rotation
} sky;
layout(location = 0) in vec2 vNdc;
layout(location = 0) out vec4 outColor;

void main() {
    // The ray through the pixel, from its point on the near plane to one further on: right for orthographic
    // views too, whose rays do not meet at the eye.
    vec4 nearPoint = sky.inverseViewProjection * vec4(vNdc, 0.0, 1.0);
    vec4 farPoint = sky.inverseViewProjection * vec4(vNdc, 0.5, 1.0);
    vec3 d = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
    // The environment turned by its rotation about +Y: the world direction d sees the panorama at R^-1 d.
    float c = sky.params.z, s = sky.params.w;
    d = vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
    vec3 radiance = textureLod(environment, d, sky.params.y).rgb * sky.params.x;
    outColor = vec4(min(radiance, vec3(65504.0)), 1.0);
}
