// Pixel x of the target samples the texture at coordinate probes.at[x] (at most 8 pixels wide): a direction
// for cube maps (w: the cube of an array), a UVW for 3D textures, a UV (z: the array layer) otherwise; with
// SHADOW, the last coordinate component is the depth reference (ARRAY: a 2D array of depths).
#feature CUBE
#feature CUBE_ARRAY
#feature VOLUME
#feature SHADOW
#feature ARRAY
#shader vert
layout(location = 0) in vec2 inPosition;

void main() {
    gl_Position = vec4(inPosition, 0.0, 1.0);
}

#shader frag
layout(location = 0) out vec4 outColor;
layout(push_constant) uniform Probes {
    vec4 at[8];
} probes;
#if defined(CUBE) && defined(SHADOW)
layout(set = 0, binding = 0) uniform samplerCubeShadow image;
#elif defined(CUBE)
layout(set = 0, binding = 0) uniform samplerCube image;
#elif defined(CUBE_ARRAY)
layout(set = 0, binding = 0) uniform samplerCubeArray image;
#elif defined(VOLUME)
layout(set = 0, binding = 0) uniform sampler3D image;
#elif defined(SHADOW) && defined(ARRAY)
layout(set = 0, binding = 0) uniform sampler2DArrayShadow image;
#elif defined(SHADOW)
layout(set = 0, binding = 0) uniform sampler2DShadow image;
#else
layout(set = 0, binding = 0) uniform sampler2D image;
#endif

void main() {
    const vec4 p = probes.at[int(gl_FragCoord.x)];
#if defined(CUBE) && defined(SHADOW)
    outColor = vec4(texture(image, p));
#elif defined(CUBE)
    outColor = texture(image, p.xyz);
#elif defined(CUBE_ARRAY)
    outColor = texture(image, p);
#elif defined(VOLUME)
    outColor = texture(image, p.xyz);
#elif defined(SHADOW) && defined(ARRAY)
    outColor = vec4(texture(image, p));
#elif defined(SHADOW)
    outColor = vec4(texture(image, p.xyz));
#else
    outColor = texture(image, p.xy);
#endif
}
