// Skinning and morph targets for the scene renderer (renderer/src/mesh_deformer.cpp): one dispatch per
// primitive, one invocation per vertex (x) and mesh instance of that primitive (y), which morphs the vertex in
// bind space by the instance's active targets, then skins it by its weighted joint matrices (glTF's order), and
// writes position, normal and tangent where the draws read them as vertex streams. The CPU reference
// (reference_renderer.cpp) does the same in double.
#shader comp
layout(local_size_x = 64) in;

struct SourceVertex {
    vec4 position; // w unused
    vec4 normal;   // w unused
    vec4 tangent;  // w: handedness
};
layout(std430, set = 0, binding = 0) readonly buffer SourceVertices {
    SourceVertex vertices[];
} source;

struct SkinVertex {
    uvec4 joints0;
    uvec4 joints1;
    vec4 weights0; // normalised with weights1 by the loader
    vec4 weights1;
};
layout(std430, set = 0, binding = 1) readonly buffer SkinVertices {
    SkinVertex vertices[];
} skin;

// vec3 displacements as floats (std430 would pad a vec3 array to 16): attribute a (position, normal, tangent,
// counting only those the primitive's targets displace) of target t for vertex v starts at float
// 3 * ((t * displacedAttributes + a) * vertexCount + v).
layout(std430, set = 0, binding = 2) readonly buffer Displacements {
    float values[];
} displacements;

// Every deformed instance's joint matrices (world(joint) x inverse bind matrix), each instance's from its
// jointOffset.
layout(std430, set = 0, binding = 3) readonly buffer JointMatrices {
    mat4 matrices[];
} joints;

// The targets whose weight is not zero, each instance's from its targetOffset.
struct ActiveTarget {
    uint target;
    float weight;
};
layout(std430, set = 0, binding = 4) readonly buffer ActiveTargets {
    ActiveTarget targets[];
} activeTargets;

// Every instance's vertex streams, each instance's from its firstFloat, tightly packed one after another:
// vec3 positions, then vec3 normals from 3 * vertexCount, then vec4 tangents from 6 * vertexCount.
layout(std430, set = 0, binding = 5) writeonly buffer DeformedVertices {
    float values[];
} deformed;

struct Instance {
    uint skinned; // 0: morphed only, in the node's space; else skinned into world space
    uint jointOffset;
    uint jointCount;
    uint targetOffset;
    uint targetCount;
    uint firstFloat; // where its streams start in DeformedVertices
};
layout(std430, set = 0, binding = 6) readonly buffer Instances {
    Instance instances[];
} instances;

const uint kSecondJointSet = 2u;
const uint kTangents = 4u;
const uint kMorphPositions = 8u;
const uint kMorphNormals = 16u;
const uint kMorphTangents = 32u;

// The primitive's, shared by its instances.
layout(push_constant) uniform Deformation {
    uint vertexCount;
    uint flags;
    uint displacedAttributes;
    uint firstInstance; // of this primitive's instances in Instances
    uint instanceCount;
} deformation;

mat4 joint(Instance instance, uint index) {
    // The loader rejects indices past the skin's joints; the clamp keeps a read inside this instance's.
    return joints.matrices[instance.jointOffset + min(index, instance.jointCount - 1)];
}

mat4 weightedJoints(Instance instance, uvec4 indices, vec4 weights) {
    return weights.x * joint(instance, indices.x) + weights.y * joint(instance, indices.y) +
           weights.z * joint(instance, indices.z) + weights.w * joint(instance, indices.w);
}

vec3 normalisedOr(vec3 v, vec3 fallback) {
    const float length2 = dot(v, v);
    return length2 > 0.0 ? v * inversesqrt(length2) : fallback;
}

vec3 displacement(uint target, uint slot, uint v) {
    const uint at = 3 * ((target * deformation.displacedAttributes + slot) * deformation.vertexCount + v);
    return vec3(displacements.values[at], displacements.values[at + 1], displacements.values[at + 2]);
}

void main() {
    const uint v = gl_GlobalInvocationID.x;
    if (v >= deformation.vertexCount || gl_GlobalInvocationID.y >= deformation.instanceCount) return;
    const Instance instance = instances.instances[deformation.firstInstance + gl_GlobalInvocationID.y];
    const uint flags = deformation.flags;
    const SourceVertex s = source.vertices[v];
    vec3 position = s.position.xyz, normal = s.normal.xyz;
    vec4 tangent = s.tangent;

    for (uint k = 0; k < instance.targetCount; ++k) {
        const ActiveTarget t = activeTargets.targets[instance.targetOffset + k];
        uint slot = 0; // of the displaced attributes
        if ((flags & kMorphPositions) != 0u) position += t.weight * displacement(t.target, slot++, v);
        if ((flags & kMorphNormals) != 0u) normal += t.weight * displacement(t.target, slot++, v);
        if ((flags & kMorphTangents) != 0u) tangent.xyz += t.weight * displacement(t.target, slot, v);
    }

    if (instance.skinned != 0u) {
        const SkinVertex j = skin.vertices[v];
        mat4 m = weightedJoints(instance, j.joints0, j.weights0);
        if ((flags & kSecondJointSet) != 0u) m += weightedJoints(instance, j.joints1, j.weights1);
        position = (m * vec4(position, 1.0)).xyz;
        // Normals by the inverse transpose, as its cofactor matrix (det x inverse transpose: no division,
        // defined for singular blends) with det's sign, so that a mirroring blend keeps them outward.
        const mat3 l = mat3(m);
        const mat3 cofactor = mat3(cross(l[1], l[2]), cross(l[2], l[0]), cross(l[0], l[1]));
        normal = (dot(l[0], cofactor[0]) < 0.0 ? -1.0 : 1.0) * (cofactor * normal);
        tangent.xyz = l * tangent.xyz;
    }

    const uint n = deformation.vertexCount, first = instance.firstFloat;
    normal = normalisedOr(normal, vec3(0.0, 0.0, 1.0));
    for (uint c = 0; c < 3; ++c) {
        deformed.values[first + 3 * v + c] = position[c];
        deformed.values[first + 3 * (n + v) + c] = normal[c];
    }
    if ((flags & kTangents) != 0u) {
        tangent.xyz = normalisedOr(tangent.xyz, vec3(1.0, 0.0, 0.0));
        for (uint c = 0; c < 4; ++c) deformed.values[first + 6 * n + 4 * v + c] = tangent[c];
    }
}
