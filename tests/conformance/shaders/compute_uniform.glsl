// Writes a colour from push constants into a buffer that a later draw reads as a uniform block.
#shader comp
layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) writeonly buffer Colour {
    vec4 value;
} colour;
layout(push_constant) uniform Push {
    vec4 value;
} push;

void main() {
    colour.value = push.value;
}
