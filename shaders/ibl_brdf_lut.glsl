// The split-sum BRDF table: for n.v (x) and perceptual roughness (y), the scale A and bias B with which
// F0 * A + B is the specular lobe's directional albedo (Karis 2013), under the BRDF of pbr_brdf.glsl. A + B is
// the single-scattering albedo E(v) of a white metal, from which the shader compensates for multiple
// scattering (Fdez-Aguera 2019).
#include "ibl_common.glsl"

#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0, rgba16f) writeonly uniform image2D lut;
layout(push_constant) uniform Params {
    uint size;
    uint sampleCount;
} params;

void main() {
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= params.size || texel.y >= params.size) return;
    float nv = (float(texel.x) + 0.5) / float(params.size);
    float roughness = (float(texel.y) + 0.5) / float(params.size);
    float alpha = roughness * roughness;
    vec3 v = vec3(sqrt(1.0 - nv * nv), 0.0, nv);
    vec2 ab = vec2(0.0);
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec3 h = sampleGgxHalfVector(hammersley(i, params.sampleCount), alpha);
        float vh = dot(v, h);
        vec3 l = 2.0 * vh * h - v;
        if (l.z <= 0.0 || vh <= 0.0) continue;
        // D V (n.l) over the density D (n.h) / (4 v.h) of l.
        float visibility = float(visibilitySmithGgxCorrelated(real(l.z), real(nv), real(alpha)));
        float weight = visibility * 4.0 * l.z * vh / h.z;
        float fc = pow(1.0 - vh, 5.0);
        ab += vec2(1.0 - fc, fc) * weight;
    }
    imageStore(lut, ivec2(texel), vec4(ab / float(params.sampleCount), 0.0, 1.0));
}
