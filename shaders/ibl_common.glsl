// What the image-based-lighting passes share: the cube-map face layout, the panorama mapping, low-discrepancy
// sequences and GGX importance sampling, over the BRDF terms of pbr_brdf.glsl. The panorama mapping is
// mirrored on the CPU by renderer/src/environment.cpp.
#pragma once
#include "pbr_brdf.glsl"

// The direction through texel (x, y) of cube face `face` (+X, -X, +Y, -Y, +Z, -Z) of size `size`, as both APIs
// address cube maps (the major-axis table of the Vulkan and OpenGL specifications, inverted).
vec3 cubeDirection(uvec3 texel, uint size) {
    vec2 st = (vec2(texel.xy) + 0.5) / float(size) * 2.0 - 1.0;
    vec3 d;
    switch (texel.z) {
    case 0u: d = vec3(1.0, -st.y, -st.x); break;
    case 1u: d = vec3(-1.0, -st.y, st.x); break;
    case 2u: d = vec3(st.x, 1.0, st.y); break;
    case 3u: d = vec3(st.x, -1.0, -st.y); break;
    case 4u: d = vec3(st.x, -st.y, 1.0); break;
    default: d = vec3(-st.x, -st.y, -1.0); break;
    }
    return normalize(d);
}

// The Khronos sample renderer's equirectangular mapping: the centre column faces +Z, u = 0.25 faces +X, the
// top row is +Y.
vec2 panoramaUv(vec3 d) {
    return vec2(0.5 + atan(-d.x, d.z) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
}

vec2 hammersley(uint i, uint count) {
    uint bits = bitfieldReverse(i);
    return vec2(float(i) / float(count), float(bits) * 2.3283064365386963e-10);
}

// A frame around n: t, b, n right-handed (Duff et al. 2017, branchless and continuous).
mat3 frameAround(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

// A half vector drawn with density D(h) (n.h) around the tangent-space normal +Z, for GGX of alpha `a`.
vec3 sampleGgxHalfVector(vec2 xi, float a) {
    float phi = 2.0 * kPi * xi.x;
    float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// A direction drawn with density cos(theta) / pi around the tangent-space normal +Z (Malley's method).
vec3 sampleCosineDirection(vec2 xi) {
    float r = sqrt(xi.y), phi = 2.0 * kPi * xi.x;
    return vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - xi.y, 0.0)));
}

// The nine real spherical harmonics of bands 0-2 at the unit direction d, in the order (l, m) = (0, 0), (1, -1),
// (1, 0), (1, 1), (2, -2), (2, -1), (2, 0), (2, 1), (2, 2) (Ramamoorthi and Hanrahan 2001).
void shBasis(vec3 d, out float y[9]) {
    y[0] = 0.282095;
    y[1] = 0.488603 * d.y;
    y[2] = 0.488603 * d.z;
    y[3] = 0.488603 * d.x;
    y[4] = 1.092548 * d.x * d.y;
    y[5] = 1.092548 * d.y * d.z;
    y[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    y[7] = 1.092548 * d.x * d.z;
    y[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

// The mip level of a source cube of `size` texels a side whose texels cover the solid angle one of `count`
// samples drawn with density `pdf` stands for (Krivanek and Colbert's filtered importance sampling): sampling
// that level instead of the top one averages what lies between samples, so a small bright source is spread
// rather than hit by some texels and missed by others.
float filteredSampleLod(float pdf, uint count, uint size) {
    float sampleSolidAngle = 1.0 / (float(count) * max(pdf, 1e-8));
    float texelSolidAngle = 4.0 * kPi / (6.0 * float(size) * float(size));
    return max(0.5 * log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0);
}
