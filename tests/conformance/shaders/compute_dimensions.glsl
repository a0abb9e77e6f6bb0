// Writes texel (x, y) of layer, face or slice z with (x, y, z, 1) / 255 into a storage image of the shape the
// feature names: image2DArray (default), image3D (VOLUME) or imageCube (CUBE).
#feature VOLUME
#feature CUBE
#shader comp
layout(local_size_x = 4, local_size_y = 4, local_size_z = 1) in;
#if defined(VOLUME)
layout(set = 0, binding = 0, rgba8) writeonly uniform image3D target;
#elif defined(CUBE)
layout(set = 0, binding = 0, rgba8) writeonly uniform imageCube target;
#else
layout(set = 0, binding = 0, rgba8) writeonly uniform image2DArray target;
#endif

void main() {
    const ivec3 p = ivec3(gl_GlobalInvocationID);
    imageStore(target, p, vec4(vec3(p), 255.0) / 255.0);
}
