// Copies a block of one member group (block_members.glsl) into a storage buffer from the vertex shader
// (IN_VERTEX: its first vertex) or the fragment shader (the one fragment of a 1x1 target). No vertex buffer: the
// triangle that covers the target comes from gl_VertexIndex.
#feature PUSH
#feature UNIFORM
#feature GROUP
#feature IN_VERTEX
#shader vert
#include "block_members.glsl"

void main() {
    const vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(corners[gl_VertexIndex], 0.0, 1.0);
#ifdef IN_VERTEX
    if (gl_VertexIndex == 0) copyMembers();
#endif
}

#shader frag
#include "block_members.glsl"
layout(location = 0) out vec4 outColor;

void main() {
#ifndef IN_VERTEX
    copyMembers();
#endif
    outColor = vec4(1.0);
}
