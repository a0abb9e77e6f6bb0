// Writes the two triangles of an axis-aligned rectangle (vec2 positions) and the indirect arguments that
// draw it: what a draw then reads as vertices and as its arguments.
#shader comp
layout(local_size_x = 6) in;

struct DrawArguments {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
};
layout(std430, set = 0, binding = 0) writeonly buffer Vertices {
    vec2 positions[];
} vertices;
layout(std430, set = 0, binding = 1) writeonly buffer Arguments {
    DrawArguments draws[];
} arguments;
layout(push_constant) uniform Rect {
    vec4 bounds; // x0, y0, x1, y1 in NDC
} rect;

void main() {
    const uint i = gl_LocalInvocationID.x;
    const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
    vertices.positions[i] = mix(rect.bounds.xy, rect.bounds.zw, corners[i]);
    if (i == 0u) arguments.draws[0] = DrawArguments(6u, 1u, 0u, 0u);
}
