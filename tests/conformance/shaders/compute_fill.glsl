// Writes value[i] = i * scale + base into a runtime-sized storage array; scale and base come from push
// constants and a uniform block, so that a dispatch reads both kinds of input.
#shader comp
layout(local_size_x = 64) in;

layout(push_constant) uniform Push {
    uint count;
} push;
layout(set = 0, binding = 0) uniform Params {
    uint scale;
    uint base;
} params;
layout(std430, set = 0, binding = 1) writeonly buffer Output {
    uint values[];
} outputs;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i < push.count) outputs.values[i] = i * params.scale + params.base;
}
