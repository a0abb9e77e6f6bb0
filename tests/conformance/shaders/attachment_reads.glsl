// Reads, at each fragment's own pixel, a texture that may be an attachment of the open pass: the depth
// attachment of a read-only pass (a depth fade, as soft particles do: red is the scene's depth, green how far
// behind this fragment it lies), or, as misuse, a colour attachment sampled or loaded as a storage image.
#feature STORAGE
#shader vert
layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = vec4(inPosition, 1.0);
}

#shader frag
layout(location = 0) out vec4 outColor;
#ifdef STORAGE
layout(set = 0, binding = 0, rgba8) uniform readonly image2D image;

void main() {
    outColor = imageLoad(image, ivec2(gl_FragCoord.xy));
}
#else
layout(set = 0, binding = 0) uniform sampler2D image;

void main() {
    const float scene = texelFetch(image, ivec2(gl_FragCoord.xy), 0).r;
    outColor = vec4(scene, scene - gl_FragCoord.z, 0.0, 1.0);
}
#endif
