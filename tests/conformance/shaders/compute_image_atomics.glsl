// Counts, in an R32UI image, how many invocations land on each texel: texel (x, y) gets x + 1 hits.
#shader comp
layout(local_size_x = 16) in;

layout(set = 0, binding = 0, r32ui) uniform uimage2D counters;

void main() {
    const uint x = gl_GlobalInvocationID.x; // 0..15: each row's texel x receives x + 1 invocations
    const uint y = gl_GlobalInvocationID.y;
    for (uint t = 0u; t <= x; ++t) imageAtomicAdd(counters, ivec2(int(t), int(y)), 1u);
}
