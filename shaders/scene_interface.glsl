// The per-frame and per-draw data every scene shader reads; mirrored by renderer/src/scene_renderer.cpp.
#pragma once

const int kMaxLights = 8;

struct LightData {
    vec4 positionRange;   // xyz position, w range (0: infinite)
    vec4 directionType;   // xyz direction the light shines along, w: 0 directional, 1 point, 2 spot
    vec4 colorIntensity;  // rgb colour times intensity (lux or candela), a a further scale (the renderer writes 1)
    vec4 cone;            // x angle scale, y angle offset (spot lights)
};

layout(set = 0, binding = 0) uniform Frame {
    mat4 viewProjection;
    vec4 cameraPosition;
    vec4 ambient;  // rgb: uniform ambient radiance standing in for image-based lighting
    ivec4 lightCount;
    LightData lights[kMaxLights];
} frame;

layout(push_constant) uniform Draw {
    mat4 model;
    mat4 normalMatrix;  // inverse transpose of the model matrix's upper 3x3, in a mat4 for alignment
} draw;
