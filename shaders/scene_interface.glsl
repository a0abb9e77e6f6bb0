// The per-frame and per-object data every scene shader reads; mirrored by renderer/src/gpu_layouts.hpp.
#pragma once

// Set 0 changes per frame, set 1 per material, set 2 per scene: each is uploaded only when its contents change,
// and a draw rebinds only the sets that differ from the previous draw's.
layout(set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec4 cameraPosition;
} camera;

struct ObjectData {
    mat4 model;
    mat4 normalMatrix;  // inverse transpose of the model matrix's upper 3x3, in a mat4 for alignment
};

#ifdef FACET_STAGE_VERTEX
// Every mesh instance of the scene, by object id.
layout(set = 2, binding = 0, std430) readonly buffer Objects {
    ObjectData objects[];
} objectData;

// The frame's visible instances, grouped by draw: a draw of N instances starting at its first instance F
// reads ids F..F+N-1 here, so that one draw of a mesh covers every visible instance of it.
layout(set = 2, binding = 1, std430) readonly buffer Instances {
    uint objectIds[];
} instances;

ObjectData drawnObject() {
    return objectData.objects[instances.objectIds[gl_InstanceIndex]];
}
#endif
