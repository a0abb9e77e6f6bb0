// A compute shader with a feature and an include-free body: the third stage kind the fuzzer starts from.
#feature INITIALIZE
#shader comp
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Data { uint values[]; } data;
layout(set = 0, binding = 1, r32ui) uniform uimage2D counters;
shared uint scratch[64];
void main() {
#ifdef INITIALIZE
    data.values[gl_GlobalInvocationID.x] = 0u;
#else
    scratch[gl_LocalInvocationIndex] = data.values[gl_GlobalInvocationID.x];
    barrier();
    imageAtomicAdd(counters, ivec2(0), scratch[0]);
#endif
}
