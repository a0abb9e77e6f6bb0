// facet-bench's dispatch -> draw chain, the draw: the quad the dispatch wrote, in one colour.
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(0.9, 0.6, 0.2, 1.0);
}
