// Writes dispatch arguments for a later dispatchIndirect, and the per-draw arguments of a multi-draw with a
// count: `count` quads (one per draw, 4 vertices apart) and the number of draws.
#shader comp
layout(local_size_x = 1) in;

struct DrawArguments {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
};
layout(std430, set = 0, binding = 0) writeonly buffer Dispatch {
    uvec3 groups;
} dispatch;
layout(std430, set = 0, binding = 1) writeonly buffer Draws {
    uint count;
    uint padding[3];
    DrawArguments draws[];
} draws;
layout(push_constant) uniform Push {
    uint groups;
    uint drawCount;
} push;

void main() {
    dispatch.groups = uvec3(push.groups, 1u, 1u);
    draws.count = push.drawCount;
    for (uint d = 0u; d < push.drawCount; ++d) draws.draws[d] = DrawArguments(6u, 1u, 6u * d, d);
}
