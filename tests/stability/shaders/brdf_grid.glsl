// Evaluates the renderer's BRDF (shaders/pbr_brdf.glsl, included as is) over a parameter grid, one set per pixel:
// x = n.v index * 8 + roughness index, y = (n.l index * 4 + azimuth index) * 2 + metallic.
#include "pbr_brdf.glsl"

#shader vert
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}

#shader frag
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float NdotV = (float(pixel.x / 8) + 0.5) / 16.0;
    float roughness = float(pixel.x % 8) / 7.0;
    int row = pixel.y / 2;
    float NdotL = (float(row / 4) + 0.5) / 16.0;
    float azimuth = float(row % 4) * 0.785398;
    float metallic = float(pixel.y % 2);
    vec3 N = vec3(0.0, 0.0, 1.0);
    vec3 V = vec3(sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    float s = sqrt(1.0 - NdotL * NdotL);
    vec3 L = vec3(s * cos(azimuth), s * sin(azimuth), NdotL);
    outColor = vec4(brdfTimesCosine(N, V, L, coreSurface(vec3(0.9, 0.5, 0.1), metallic, roughness)), 1.0);
}
