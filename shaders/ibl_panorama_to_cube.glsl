// Resamples an equirectangular panorama into level 0 of a cube map, one invocation per texel of each face.
#include "ibl_common.glsl"

#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform sampler2D panorama;
layout(set = 0, binding = 1, rgba16f) writeonly uniform imageCube cube;
layout(push_constant) uniform Params {
    uint size; // the cube's face size
} params;

void main() {
    uvec3 texel = gl_GlobalInvocationID;
    if (texel.x >= params.size || texel.y >= params.size) return;
    vec3 d = cubeDirection(texel, params.size);
    // The largest half float: a brighter texel would become an infinity in the cube.
    vec3 radiance = min(textureLod(panorama, panoramaUv(d), 0.0).rgb, vec3(65504.0));
    imageStore(cube, ivec3(texel), vec4(radiance, 1.0));
}
