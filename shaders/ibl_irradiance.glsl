// The diffuse environment: for each direction n, the cosine-weighted average of the radiance around it, which
// is the irradiance divided by pi (so a Lambertian surface of albedo c reflects c times it). Cosine-weighted
// samples, each read from the source mip its solid angle calls for.
#include "ibl_common.glsl"

#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, rgba16f) writeonly uniform imageCube target;
layout(push_constant) uniform Params {
    uint size;
    uint sampleCount;
    uint sourceSize;
} params;

void main() {
    uvec3 texel = gl_GlobalInvocationID;
    if (texel.x >= params.size || texel.y >= params.size) return;
    mat3 frame = frameAround(cubeDirection(texel, params.size));
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < params.sampleCount; ++i) {
        vec2 xi = hammersley(i, params.sampleCount);
        vec3 l = sampleCosineDirection(xi);
        float lod = filteredSampleLod(l.z / kPi, params.sampleCount, params.sourceSize);
        sum += textureLod(source, frame * l, lod).rgb;
    }
    imageStore(target, ivec3(texel), vec4(sum / float(params.sampleCount), 1.0));
}
