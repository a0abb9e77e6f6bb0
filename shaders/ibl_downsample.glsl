// Level n + 1 of a cube map from level n, face by face: each texel the average of the 2x2 texels it covers.
// At the power-of-two sizes the environment cube has, that is what a blit's bilinear filter gives, without the
// shader compilation a first blit costs on llvmpipe and lavapipe (70 ms a process).
#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0, rgba16f) readonly uniform imageCube source;
layout(set = 0, binding = 1, rgba16f) writeonly uniform imageCube target;
layout(push_constant) uniform Params {
    uint size; // the target level's face size
} params;

void main() {
    uvec3 texel = gl_GlobalInvocationID;
    if (texel.x >= params.size || texel.y >= params.size) return;
    ivec3 s = ivec3(2u * texel.xy, texel.z);
    vec4 sum = imageLoad(source, s) + imageLoad(source, s + ivec3(1, 0, 0)) + imageLoad(source, s + ivec3(0, 1, 0)) +
               imageLoad(source, s + ivec3(1, 1, 0));
    imageStore(target, ivec3(texel), sum * 0.25);
}
