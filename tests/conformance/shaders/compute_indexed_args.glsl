// Writes `drawCount` indexed draw records (quad d: six indices from vertex 6d, instance d) and their count for
// drawIndexedIndirectCount.
#shader comp
layout(local_size_x = 1) in;

struct IndexedArguments {
    uint indexCount;
    uint instanceCount;
    uint firstIndex;
    int vertexOffset;
    uint firstInstance;
};
layout(std430, set = 0, binding = 0) writeonly buffer Draws {
    uint count;
    IndexedArguments draws[];
} draws;
layout(push_constant) uniform Push {
    uint drawCount;
} push;

void main() {
    draws.count = push.drawCount;
    for (uint d = 0u; d < push.drawCount; ++d) draws.draws[d] = IndexedArguments(6u, 1u, 0u, int(6u * d), d);
}
