// The per-frame and per-object data every scene shader reads; mirrored by renderer/src/scene_renderer.cpp.
#pragma once

// Set 0 changes per frame, set 1 per material, set 2 per chunk of objects: each is uploaded only when its contents
// change, and a draw rebinds only the sets that differ from the previous draw's.
layout(set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec4 cameraPosition;
} camera;

struct ObjectData {
    mat4 model;
    mat4 normalMatrix;  // inverse transpose of the model matrix's upper 3x3, in a mat4 for alignment
};

// Objects come in chunks of 128 (16 KiB, the smallest uniform block every device allows); a draw names its
// object by its first instance, so that consecutive draws of one chunk bind nothing new.
const int kObjectsPerChunk = 128;
layout(set = 2, binding = 0) uniform Objects {
    ObjectData objects[kObjectsPerChunk];
} objectChunk;
