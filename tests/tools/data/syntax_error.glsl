// A shader with a mistake on line 9, after an include: facet-shaderc must name this file and line.
#include "helper.glsl"
#shader vert
void main() {
    gl_Position = vec4(helper());
}
#shader frag
layout(location = 0) out vec4 color;
void main() { color = vec4(undeclaredValue); }
