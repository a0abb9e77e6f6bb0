// The environment projected onto the nine spherical harmonics of bands 0-2: each coefficient is the integral of
// radiance times the basis function over the sphere, summed over the texels of one cube mip, each weighed by
// the solid angle it covers. One workgroup: its threads split the texels, then each coefficient's partial sums
// are added up in shared memory.
#include "ibl_common.glsl"

#shader comp
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(std430, set = 0, binding = 1) writeonly buffer Harmonics {
    vec4 coefficients[9];  // rgb per basis function; a unused
} sh;
layout(push_constant) uniform Params {
    uint size;  // the face of the mip read
    float lod;  // and its level
} params;

const uint kThreads = 64u;
shared vec4 partial[kThreads][10];  // nine coefficients, then the solid angle summed

void main() {
    uint thread = gl_LocalInvocationIndex;
    vec3 sums[9];
    for (int k = 0; k < 9; ++k) sums[k] = vec3(0.0);
    float solidAngle = 0.0;
    uint faceTexels = params.size * params.size;
    for (uint t = thread; t < 6u * faceTexels; t += kThreads) {
        uvec3 texel = uvec3(t % params.size, (t % faceTexels) / params.size, t / faceTexels);
        vec2 st = (vec2(texel.xy) + 0.5) / float(params.size) * 2.0 - 1.0;
        // The solid angle of a texel at (s, t) on a face at distance 1, up to the constant (2 / size)^2 that
        // the normalisation by the total below cancels.
        float weight = pow(1.0 + dot(st, st), -1.5);
        vec3 d = cubeDirection(texel, params.size);
        vec3 radiance = textureLod(source, d, params.lod).rgb;
        float y[9];
        shBasis(d, y);
        for (int k = 0; k < 9; ++k) sums[k] += radiance * (y[k] * weight);
        solidAngle += weight;
    }
    for (int k = 0; k < 9; ++k) partial[thread][k] = vec4(sums[k], 0.0);
    partial[thread][9] = vec4(solidAngle);
    barrier();
    if (thread < 9u) {
        vec3 sum = vec3(0.0);
        float total = 0.0;
        for (uint i = 0u; i < kThreads; ++i) {
            sum += partial[i][thread].rgb;
            total += partial[i][9].x;
        }
        sh.coefficients[thread] = vec4(sum * (4.0 * kPi / total), 0.0);
    }
}
