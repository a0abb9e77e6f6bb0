// One level of the specular environment: the source cube convolved with the GGX lobe of the level's
// roughness, assuming n = v = r (the split-sum approximation), by importance sampling the lobe and reading
// each sample from the source mip whose texels cover the sample's solid angle (filtered importance sampling).
// With CHARLIE, the lobe is KHR_materials_sheen's instead (the sheen environment).
#include "ibl_common.glsl"
#feature CHARLIE

#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, rgba16f) writeonly uniform imageCube target;
layout(push_constant) uniform Params {
    uint size;        // the target level's face size
    uint sampleCount; // per texel
    uint sourceSize;  // the source's level-0 face size
    float roughness;  // perceptual
} params;

void main() {
    uvec3 texel = gl_GlobalInvocationID;
    if (texel.x >= params.size || texel.y >= params.size) return;
    vec3 n = cubeDirection(texel, params.size);
    if (params.roughness == 0.0) {
        imageStore(target, ivec3(texel), vec4(textureLod(source, n, 0.0).rgb, 1.0));
        return;
    }
    float alpha = params.roughness * params.roughness;
    mat3 frame = frameAround(n);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
#ifdef CHARLIE
    // The sheen lobe f (n.l) for v = n, over cosine-distributed directions, normalised by its own integral.
    // With n.v = 1 Neubelt and Pettineo's visibility is 1/4 whatever l, and f (n.l) / pdf = D(h) pi / 4:
    // each sample weighs D(h), h = normalize(l + n), which lies within 45 degrees of n (drawing h from
    // Charlie's D, which peaks at 90 degrees for smooth sheen, would reject nearly every sample). D is taken
    // relative to its largest value there, sin^2 = 1/2, so that smooth sheen's power 1/alpha cannot underflow.
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec3 l = sampleCosineDirection(hammersley(i, params.sampleCount));
        vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
        float D = pow(clamp(2.0 * (1.0 - h.z * h.z), 0.0, 1.0), 0.5 / alpha);
        float lod = filteredSampleLod(l.z / kPi, params.sampleCount, params.sourceSize);
        sum += textureLod(source, frame * l, lod).rgb * D;
        weight += D;
    }
#else
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec3 h = sampleGgxHalfVector(hammersley(i, params.sampleCount), alpha);
        vec3 l = 2.0 * h.z * h - vec3(0.0, 0.0, 1.0); // reflect v = n about h, in the frame of n
        if (l.z <= 0.0) continue;
        // With v = n the density of l is D(h) (n.h) / (4 v.h) = D(h) / 4.
        float pdf = float(distributionGgx(real3(0.0, 0.0, 1.0), real3(h), real(alpha))) * 0.25;
        float lod = filteredSampleLod(pdf, params.sampleCount, params.sourceSize);
        sum += textureLod(source, frame * l, lod).rgb * l.z;
        weight += l.z;
    }
#endif
    imageStore(target, ivec3(texel), vec4(sum / max(weight, 1e-8), 1.0));
}
