// facet-bench's dispatch -> draw chain, the dispatch: the two triangles of cell `cell` of an 8x8 grid over
// NDC, as vec2 positions, which the next draw reads as its vertex buffer.
#shader comp
layout(local_size_x = 6) in;

layout(std430, set = 0, binding = 0) writeonly buffer Quad {
    vec2 positions[6];
} quad;
layout(push_constant) uniform Cell {
    uint cell;
} cell;

void main() {
    const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
    const vec2 origin = vec2(float(cell.cell % 8u), float(cell.cell / 8u)) * 0.25 - 1.0;
    quad.positions[gl_LocalInvocationID.x] = origin + corners[gl_LocalInvocationID.x] * 0.2;
}
