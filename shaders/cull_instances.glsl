// GPU frustum culling for the scene renderer (renderer/src/gpu_culling.cpp): one invocation per record (mesh
// instance x primitive) tests its world bounds against the view's six planes and appends the visible ones to
// their batch's range of the instance list, counting them in the batch's indirect draw.
#shader comp
layout(local_size_x = 64) in;

struct CullRecord {
    vec3 boundsMin;
    uint objectId;
    vec3 boundsMax;
    uint batch; // index of the batch's indirect draw
};
layout(std430, set = 0, binding = 0) readonly buffer Records {
    CullRecord records[];
} cull;

struct DrawArguments {
    uint indexCount;
    uint instanceCount; // zeroed before the dispatch
    uint firstIndex;
    int vertexOffset;
    uint firstInstance; // the batch's first slot in the instance list
};
layout(std430, set = 0, binding = 1) buffer Draws {
    DrawArguments draws[];
} draws;

layout(std430, set = 0, binding = 2) writeonly buffer Instances {
    uint objectIds[];
} instances;

// (n, d) per plane, n.p + d >= 0 inside: the same test as the CPU's (visible_set.cpp).
layout(push_constant) uniform Frustum {
    vec4 planes[6];
    uint recordCount;
} frustum;

void main() {
    const uint index = gl_GlobalInvocationID.x;
    if (index >= frustum.recordCount) return;
    const CullRecord r = cull.records[index];
    for (int i = 0; i < 6; ++i) {
        const vec4 p = frustum.planes[i];
        const vec3 far = mix(r.boundsMin, r.boundsMax, greaterThanEqual(p.xyz, vec3(0.0)));
        if (dot(p.xyz, far) + p.w < 0.0) return;
    }
    const uint slot = atomicAdd(draws.draws[r.batch].instanceCount, 1u);
    instances.objectIds[draws.draws[r.batch].firstInstance + slot] = r.objectId;
}
