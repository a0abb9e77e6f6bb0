// Copies every push-constant member into a storage buffer, so that a test sees what each shape delivered.
// PADDED has a 3-row matrix in place of the 4x4, whose padded columns OpenGL cannot take as plain uniforms: the
// whole block then travels through the storage-buffer emulation instead.
#feature PADDED
#shader comp
layout(local_size_x = 1) in;

layout(push_constant) uniform Shapes {
#ifdef PADDED
    mat3 transform; // 48 bytes: three columns of vec3 padded to 16
#else
    mat4 transform;
#endif
    vec4 colours[2];
    vec2 pair;
    int signed;
    uint count;
    float scale;
} shapes;
layout(std430, set = 0, binding = 0) writeonly buffer Output {
    float values[];
} outputs;

void main() {
#ifdef PADDED
    for (int i = 0; i < 16; ++i) outputs.values[i] = i % 4 < 3 && i < 12 ? shapes.transform[i / 4][i % 4] : 0.0;
#else
    for (int i = 0; i < 16; ++i) outputs.values[i] = shapes.transform[i / 4][i % 4];
#endif
    for (int i = 0; i < 8; ++i) outputs.values[16 + i] = shapes.colours[i / 4][i % 4];
    outputs.values[24] = shapes.pair.x;
    outputs.values[25] = shapes.pair.y;
    outputs.values[26] = float(shapes.signed);
    outputs.values[27] = float(shapes.count);
    outputs.values[28] = shapes.scale;
}
