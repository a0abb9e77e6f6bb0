// The diffuse environment from its spherical-harmonic projection: the cosine lobe's convolution scales band l
// by A_l / pi = 1, 2/3, 1/4 (Ramamoorthi and Hanrahan 2001), giving the irradiance divided by pi, as the Lambert
// cube of ibl_irradiance.glsl holds. Nine bands cannot hold a small bright source: its ringing can go below
// zero, which is clamped.
#include "ibl_common.glsl"

#shader comp
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(std430, set = 0, binding = 0) readonly buffer Harmonics {
    vec4 coefficients[9];
} sh;
layout(set = 0, binding = 1, rgba16f) writeonly uniform imageCube target;
layout(push_constant) uniform Params {
    uint size;
} params;

void main() {
    uvec3 texel = gl_GlobalInvocationID;
    if (texel.x >= params.size || texel.y >= params.size) return;
    float y[9];
    shBasis(cubeDirection(texel, params.size), y);
    const float kBand[9] = float[9](1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25);
    vec3 irradiance = vec3(0.0);
    for (int k = 0; k < 9; ++k) irradiance += sh.coefficients[k].rgb * (kBand[k] * y[k]);
    imageStore(target, ivec3(texel), vec4(max(irradiance, vec3(0.0)), 1.0));
}
