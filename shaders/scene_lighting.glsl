// The lights of the frame, for the shaders that are lit; mirrored by renderer/src/scene_renderer.cpp. The
// renderer compiles each lit variant for the number of lights the scene has (LIGHT_COUNT), so the loop over
// them has a fixed trip count and a scene without lights runs none.
#pragma once
#include "scene_interface.glsl"
#feature LIGHT_COUNT

const int kMaxLights = 8;

struct LightData {
    vec4 positionRange;   // xyz position, w range (0: infinite)
    vec4 directionType;   // xyz direction the light shines along, w: 0 directional, 1 point, 2 spot
    vec4 colorIntensity;  // rgb colour times intensity (lux or candela), a a further scale (the renderer writes 1)
    vec4 cone;            // x angle scale, y angle offset (spot lights)
};

layout(set = 0, binding = 1) uniform Lighting {
    vec4 ambient;  // rgb: uniform ambient radiance standing in for image-based lighting
    LightData lights[kMaxLights];
} lighting;

#ifndef LIGHT_COUNT
#define LIGHT_COUNT 0
#endif
