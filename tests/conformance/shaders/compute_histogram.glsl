// A 16-bin histogram of the input words (bin = value & 15) with atomics on a storage buffer, and an inclusive
// prefix sum of each 256-word block through shared memory.
#shader comp
layout(local_size_x = 256) in;

layout(std430, set = 0, binding = 0) readonly buffer Input {
    uint words[];
} inputs;
layout(std430, set = 0, binding = 1) buffer Histogram {
    uint bins[16];
} histogram;
layout(std430, set = 0, binding = 2) writeonly buffer Prefix {
    uint sums[];
} prefix;

shared uint scan[256];

void main() {
    const uint i = gl_GlobalInvocationID.x;
    const uint local = gl_LocalInvocationID.x;
    const uint word = inputs.words[i];
    atomicAdd(histogram.bins[word & 15u], 1u);

    // Hillis-Steele scan of the block.
    scan[local] = word;
    barrier();
    for (uint step = 1u; step < 256u; step *= 2u) {
        const uint add = local >= step ? scan[local - step] : 0u;
        barrier();
        scan[local] += add;
        barrier();
    }
    prefix.sums[i] = scan[local];
}
