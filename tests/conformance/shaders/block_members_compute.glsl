// Copies a block of one member group (block_members.glsl) into a storage buffer from a compute shader.
#feature PUSH
#feature UNIFORM
#feature GROUP
#shader comp
#include "block_members.glsl"
layout(local_size_x = 1) in;

void main() {
    copyMembers();
}
