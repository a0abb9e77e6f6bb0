// Exposure, tone mapping and output encoding of the resolved HDR image (a full-screen triangle).
#feature TONEMAP_NEUTRAL
#feature TONEMAP_ACES
#feature MANUAL_SRGB

#shader vert
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}

#shader frag
layout(set = 0, binding = 0) uniform sampler2D hdrImage;
// A uniform block rather than a push constant: uploaded only when the exposure changes.
layout(set = 0, binding = 1) uniform Display {
    vec4 exposure; // x
} display;
layout(location = 0) out vec4 outColor;

// Khronos PBR Neutral tone mapping.
vec3 neutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

// Narkowicz's fit of the ACES filmic curve.
vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The exact piecewise sRGB encoding (IEC 61966-2-1), not a 2.2 power.
vec3 encodeSrgb(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
    vec3 hdr = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb * display.exposure.x;
#if defined(TONEMAP_NEUTRAL)
    vec3 mapped = neutral(hdr);
#elif defined(TONEMAP_ACES)
    vec3 mapped = aces(hdr);
#else
    vec3 mapped = clamp(hdr, 0.0, 1.0);
#endif
#ifdef MANUAL_SRGB
    mapped = encodeSrgb(mapped);
#endif
    outColor = vec4(mapped, 1.0);
}
