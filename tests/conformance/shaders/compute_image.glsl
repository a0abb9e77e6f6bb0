// Writes a gradient into one mip level of a storage image: red = x / width, green = y / height.
#shader comp
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba16f) writeonly uniform image2D target;

void main() {
    const ivec2 size = imageSize(target);
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(target, p, vec4((float(p.x) + 0.5) / float(size.x), (float(p.y) + 0.5) / float(size.y), 0.25, 1.0));
}
