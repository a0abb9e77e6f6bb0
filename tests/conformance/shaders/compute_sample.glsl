// A compute shader that samples a texture (combined sampler) and writes what it read to a buffer: the texel
// centres of a 4x4 texture, one invocation each.
#shader comp
layout(local_size_x = 4, local_size_y = 4) in;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(std430, set = 0, binding = 1) writeonly buffer Texels {
    vec4 texels[16];
} result;

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    result.texels[p.y * 4u + p.x] = textureLod(source, (vec2(p) + 0.5) / 4.0, 0.0);
}
