// Physically based forward shading of glTF metallic-roughness materials into an HDR target.
#feature HAS_BASE_COLOR_MAP
#feature HAS_METALLIC_ROUGHNESS_MAP
#feature HAS_NORMAL_MAP
#feature HAS_TANGENTS
#feature HAS_OCCLUSION_MAP
#feature HAS_EMISSIVE_MAP
#feature HAS_VERTEX_COLOR
#feature HAS_UV1
#feature ALPHA_MASK
#feature SPECULAR_AA
// KHR_materials_ior and KHR_materials_specular: the dielectric lobe's F0 and strength from the material.
#feature CUSTOM_DIELECTRIC
#feature HAS_SPECULAR_MAP
#feature HAS_SPECULAR_COLOR_MAP
// KHR_materials_pbrSpecularGlossiness (with CUSTOM_DIELECTRIC): roughness from glossiness, the diffuse colour
// less the specular's largest channel.
#feature SPECULAR_GLOSSINESS
// KHR_materials_clearcoat: a coat of ior 1.5 with its own roughness and normal over the material.
#feature CLEARCOAT
#feature HAS_CLEARCOAT_MAP
#feature HAS_CLEARCOAT_ROUGHNESS_MAP
#feature HAS_CLEARCOAT_NORMAL_MAP
// KHR_materials_sheen: a cloth-like lobe over the material, scaled down by its albedo.
#feature SHEEN
#feature HAS_SHEEN_COLOR_MAP
#feature HAS_SHEEN_ROUGHNESS_MAP
// KHR_materials_transmission: light let through a thin wall, from the opaque pass's image behind it.
#feature TRANSMISSION
#feature HAS_TRANSMISSION_MAP
// KHR_materials_volume: a medium of some thickness below the transmitting surface, which refracts and absorbs.
#feature VOLUME
#feature HAS_THICKNESS_MAP

// [[dont_unroll]] on the light loop: see there.
#extension GL_EXT_control_flow_attributes : require
#include "pbr_brdf.glsl"

#if defined(HAS_BASE_COLOR_MAP) || defined(HAS_METALLIC_ROUGHNESS_MAP) || defined(HAS_NORMAL_MAP) || \
    defined(HAS_OCCLUSION_MAP) || defined(HAS_EMISSIVE_MAP) || defined(HAS_SPECULAR_MAP) ||                 \
    defined(HAS_SPECULAR_COLOR_MAP) || defined(HAS_CLEARCOAT_MAP) || defined(HAS_CLEARCOAT_ROUGHNESS_MAP) ||    \
    defined(HAS_CLEARCOAT_NORMAL_MAP) || defined(HAS_SHEEN_COLOR_MAP) || defined(HAS_SHEEN_ROUGHNESS_MAP) ||      \
    defined(HAS_TRANSMISSION_MAP) || defined(HAS_THICKNESS_MAP)
#define HAS_TEXTURES 1
#endif
#if defined(HAS_NORMAL_MAP) || defined(HAS_CLEARCOAT_NORMAL_MAP)
#define HAS_TANGENT_FRAME 1
#endif

#include "scene_lighting.glsl"

#shader vert
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
#ifdef HAS_TANGENTS
layout(location = 2) in vec4 inTangent;
#endif
#ifdef HAS_TEXTURES
layout(location = 3) in vec2 inUV0;
#endif
#ifdef HAS_UV1
layout(location = 4) in vec2 inUV1;
#endif
#ifdef HAS_VERTEX_COLOR
layout(location = 5) in vec4 inColor;
#endif

layout(location = 0) out vec3 vWorldPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec4 vTangent;
layout(location = 3) out vec4 vUV;
layout(location = 4) out vec4 vColor;
#ifdef VOLUME
layout(location = 5) flat out vec3 vModelScale; // what a unit of the mesh's thickness is in world units, per axis
#endif

void main() {
    ObjectData object = drawnObject();
    vec4 world = object.model * vec4(inPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = mat3(object.normalMatrix) * inNormal;
#ifdef HAS_TANGENTS
    vTangent = vec4(mat3(object.model) * inTangent.xyz, inTangent.w);
#else
    vTangent = vec4(0.0);
#endif
    vUV = vec4(0.0);
#ifdef HAS_TEXTURES
    vUV.xy = inUV0;
#endif
#ifdef HAS_UV1
    vUV.zw = inUV1;
#endif
#ifdef HAS_VERTEX_COLOR
    vColor = inColor;
#else
    vColor = vec4(1.0);
#endif
#ifdef VOLUME
    vModelScale = vec3(length(object.model[0].xyz), length(object.model[1].xyz), length(object.model[2].xyz));
#endif
    gl_Position = camera.viewProjection * world;
}

#shader frag
#include "material_params.glsl"

#ifdef HAS_BASE_COLOR_MAP
layout(set = 1, binding = 1) uniform sampler2D baseColorMap;
#endif
#ifdef HAS_METALLIC_ROUGHNESS_MAP
layout(set = 1, binding = 2) uniform sampler2D metallicRoughnessMap;
#endif
#ifdef HAS_NORMAL_MAP
layout(set = 1, binding = 3) uniform sampler2D normalMap;
#endif
#ifdef HAS_OCCLUSION_MAP
layout(set = 1, binding = 4) uniform sampler2D occlusionMap;
#endif
#ifdef HAS_EMISSIVE_MAP
layout(set = 1, binding = 5) uniform sampler2D emissiveMap;
#endif
#ifdef HAS_SPECULAR_MAP
layout(set = 1, binding = 6) uniform sampler2D specularMap;
#endif
#ifdef HAS_SPECULAR_COLOR_MAP
layout(set = 1, binding = 7) uniform sampler2D specularColorMap;
#endif
#ifdef HAS_CLEARCOAT_MAP
layout(set = 1, binding = 8) uniform sampler2D clearcoatMap;
#endif
#ifdef HAS_CLEARCOAT_ROUGHNESS_MAP
layout(set = 1, binding = 9) uniform sampler2D clearcoatRoughnessMap;
#endif
#ifdef HAS_CLEARCOAT_NORMAL_MAP
layout(set = 1, binding = 10) uniform sampler2D clearcoatNormalMap;
#endif
#ifdef HAS_SHEEN_COLOR_MAP
layout(set = 1, binding = 11) uniform sampler2D sheenColorMap;
#endif
#ifdef HAS_SHEEN_ROUGHNESS_MAP
layout(set = 1, binding = 12) uniform sampler2D sheenRoughnessMap;
#endif
#ifdef HAS_TRANSMISSION_MAP
layout(set = 1, binding = 13) uniform sampler2D transmissionMap;
#endif
#ifdef HAS_THICKNESS_MAP
layout(set = 1, binding = 14) uniform sampler2D thicknessMap;
#endif
#ifdef TRANSMISSION
// The forward pass's opaque and masked surfaces and background, resolved, its mip levels ever blurrier.
layout(set = 0, binding = 10) uniform sampler2D transmissionImage;
#endif
#if defined(SHEEN) && defined(IMAGE_BASED_LIGHTING)
// The environment convolved with the sheen's Charlie lobe, a level per roughness as the specular cube.
layout(set = 0, binding = 11) uniform samplerCube sheenEnvironment;
#endif
#ifdef SHEEN
// The sheen lobe's directional albedo E(n.v, roughness) for a white sheen (renderer/src/sheen_albedo.cpp).
layout(set = 0, binding = 9) uniform sampler2D sheenAlbedoLut;
float sheenAlbedo(float NdotV, float roughness) {
    return textureLod(sheenAlbedoLut, vec2(clamp(NdotV, 0.0, 1.0), clamp(roughness, 0.0, 1.0)), 0.0).r;
}
#endif

layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vTangent;
layout(location = 3) in vec4 vUV;
layout(location = 4) in vec4 vColor;
#ifdef VOLUME
layout(location = 5) flat in vec3 vModelScale;
#endif
layout(location = 0) out vec4 outColor;

vec2 uvFor(int map, int set) {
    vec2 uv = set == 1 ? vUV.zw : vUV.xy;
    return (mat3(material.uvTransforms[map]) * vec3(uv, 1.0)).xy;
}

vec3 safeNormalize(vec3 v, vec3 fallback) {
    float l2 = dot(v, v);
    return l2 > 1e-20 ? v * inversesqrt(l2) : fallback;
}

#ifdef HAS_TANGENT_FRAME
// A normal map's texel (unsigned, +Y up) as a normal about N in the frame (T, B, N), its xy scaled by `scale`;
// N itself where the frame is degenerate (T = 0).
vec3 mappedNormal(vec3 texel, float scale, vec3 T, vec3 B, vec3 N) {
    vec3 tangentNormal = texel * 2.0 - 1.0;
    tangentNormal.xy *= scale;
    return dot(T, T) > 0.0 ? safeNormalize(mat3(T, B, N) * tangentNormal, N) : N;
}
#endif

void main() {
    vec4 baseColor = material.baseColorFactor * vColor;
#ifdef HAS_BASE_COLOR_MAP
    baseColor *= texture(baseColorMap, uvFor(0, material.texCoordSets.x));
#endif
#ifdef ALPHA_MASK
    if (baseColor.a < material.alpha.x) discard;
    baseColor.a = 1.0;
#endif
    float metallic = material.factors.x;
    float roughness = material.factors.y;
#ifdef HAS_METALLIC_ROUGHNESS_MAP
    vec4 mr = texture(metallicRoughnessMap, uvFor(1, material.texCoordSets.y));
    roughness *= mr.g;
    metallic *= mr.b;
#endif
#ifdef HAS_SPECULAR_COLOR_MAP
    vec4 specularColorTexel = texture(specularColorMap, uvFor(6, material.texCoordSets2.z));
#endif
#ifdef SPECULAR_GLOSSINESS
    // factors.y is the glossiness; the specular-glossiness map keeps it in alpha.
#ifdef HAS_SPECULAR_COLOR_MAP
    roughness *= specularColorTexel.a;
#endif
    roughness = 1.0 - roughness;
#endif
    metallic = clamp(metallic, 0.0, 1.0);

    vec3 V = safeNormalize(camera.cameraPosition.xyz - vWorldPosition, vec3(0.0, 0.0, 1.0));
    vec3 N = safeNormalize(vNormal, V);
    if (!gl_FrontFacing) N = -N;  // double-sided materials light their back faces with the flipped normal
    vec3 surfaceNormal = N;       // before normal mapping: shadow lookups move off the surface along it
#ifdef HAS_TANGENT_FRAME
#ifdef HAS_NORMAL_MAP
    vec2 frameUV = uvFor(2, material.texCoordSets.z);
#else
    vec2 frameUV = uvFor(9, material.texCoordSets3.y);
#endif
#ifdef HAS_TANGENTS
    vec3 T = safeNormalize(vTangent.xyz - N * dot(N, vTangent.xyz), vec3(0.0));
    vec3 B = cross(N, T) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    if (!gl_FrontFacing) {
        T = -T;
        B = -B;
    }
#else
    // No tangents: a frame from screen-space derivatives of position and UV. Constant UVs have no derivative;
    // a fixed one stands in (the Khronos sample renderer does the same) so the frame stays finite.
    vec3 dp1 = dFdx(vWorldPosition), dp2 = dFdy(vWorldPosition);
    vec2 duv1 = dFdx(frameUV), duv2 = dFdy(frameUV);
    if (length(duv1) <= 1e-2) duv1 = vec2(1.0, 0.0);
    if (length(duv2) <= 1e-2) duv2 = vec2(0.0, 1.0);
    vec3 T = safeNormalize((duv2.y * dp1 - duv1.y * dp2) * sign(duv1.x * duv2.y - duv2.x * duv1.y), vec3(0.0));
    T = safeNormalize(T - N * dot(N, T), vec3(0.0));
    vec3 B = cross(N, T);
#endif
#endif
#ifdef HAS_NORMAL_MAP
    N = mappedNormal(texture(normalMap, frameUV).xyz, material.factors.z, T, B, N);
#endif
#ifdef SPECULAR_AA
    // Kaplanyan and Tokuyoshi: widen alpha^2 by the screen-space variance of the normal, clamped, so that
    // highlights narrower than a pixel stop sparkling.
    vec3 dndu = dFdx(N), dndv = dFdy(N);
    float variance = 0.25 * (dot(dndu, dndu) + dot(dndv, dndv));
    float r = clamp(roughness, float(kMinRoughness), 1.0);
    roughness = sqrt(sqrt(clamp(r * r * r * r + min(2.0 * variance, 0.18), 0.0, 1.0)));
#endif
    Surface surface = coreSurface(baseColor.rgb, metallic, roughness);
#ifdef CUSTOM_DIELECTRIC
    vec3 specularColor = material.dielectric.rgb;
#ifdef HAS_SPECULAR_COLOR_MAP
    specularColor *= specularColorTexel.rgb;
#endif
    surface.dielectricF0 = min(specularColor, vec3(1.0));
#ifdef SPECULAR_GLOSSINESS
    // The extension's c_diff = diffuse (1 - max(specular)), the ambient term's too.
    float diffuseShare = 1.0 - max(surface.dielectricF0.r, max(surface.dielectricF0.g, surface.dielectricF0.b));
    surface.baseColor *= diffuseShare;
    baseColor.rgb *= diffuseShare;
#endif
    surface.specularWeight = material.dielectric.a;
#ifdef HAS_SPECULAR_MAP
    surface.specularWeight *= texture(specularMap, uvFor(5, material.texCoordSets2.y)).a;
#endif
#endif
#ifdef CLEARCOAT
    float coat = material.clearcoat.x;
#ifdef HAS_CLEARCOAT_MAP
    coat *= texture(clearcoatMap, uvFor(7, material.texCoordSets2.w)).r;
#endif
    float coatRoughness = material.clearcoat.y;
#ifdef HAS_CLEARCOAT_ROUGHNESS_MAP
    coatRoughness *= texture(clearcoatRoughnessMap, uvFor(8, material.texCoordSets3.x)).g;
#endif
    // The coat's normal: the geometry's, or its own map's in the same frame; never the base's normal map.
    vec3 coatNormal = surfaceNormal;
#ifdef HAS_CLEARCOAT_NORMAL_MAP
    coatNormal = mappedNormal(texture(clearcoatNormalMap, uvFor(9, material.texCoordSets3.y)).xyz,
                              material.clearcoat.z, T, B, surfaceNormal);
#endif
    // The coat's lobe: a dielectric of ior 1.5 (F0 0.04) without diffuse; what it reflects the material
    // below does not receive, scaled by the coat's Fresnel at the view (the Khronos sample renderer's
    // layering).
    Surface coatLobe = Surface(vec3(0.0), 0.0, coatRoughness, vec3(0.04), 1.0, 0.0);
    float coatAttenuation = 1.0 - coat * float(fresnelSchlick(real3(0.04), real(clamp(dot(coatNormal, V), 0.0, 1.0))).x);
    vec3 coatColor = vec3(0.0);
#endif
#ifdef SHEEN
    vec3 sheenColor = material.sheen.rgb;
#ifdef HAS_SHEEN_COLOR_MAP
    sheenColor *= texture(sheenColorMap, uvFor(10, material.texCoordSets3.z)).rgb;
#endif
    float sheenRoughness = material.sheen.a;
#ifdef HAS_SHEEN_ROUGHNESS_MAP
    sheenRoughness *= texture(sheenRoughnessMap, uvFor(11, material.texCoordSets3.w)).a;
#endif
    // What the sheen reflects the material below does not receive: its albedo at the view for a white sheen,
    // times the sheen colour's largest channel (the extension's albedo scaling).
    float sheenStrength = max(sheenColor.r, max(sheenColor.g, sheenColor.b));
    float sheenScaling = 1.0 - sheenStrength * sheenAlbedo(dot(N, V), sheenRoughness);
#endif
#ifdef TRANSMISSION
    float transmission = material.transmission.x;
#ifdef HAS_TRANSMISSION_MAP
    transmission *= texture(transmissionMap, uvFor(12, material.texCoordSets4.x)).r;
#endif
    surface.transmission = transmission;
    float transmissionIor = max(material.transmission.z, 1.0);
    // As the Khronos sample renderer: toward an ior of 1 there is no interface left to scatter the light.
    float transmissionRoughness = roughness * clamp(2.0 * transmissionIor - 2.0, 0.0, 1.0);
    // Where the view ray leaves the material (a thin wall: where it enters), and what the medium lets through.
    vec3 transmissionRay = vec3(0.0);
    vec3 transmittance = vec3(1.0);
#ifdef VOLUME
    float thickness = material.transmission.y;
#ifdef HAS_THICKNESS_MAP
    thickness *= texture(thicknessMap, uvFor(13, material.texCoordSets4.y)).g;
#endif
    transmissionRay = safeNormalize(refract(-V, N, 1.0 / transmissionIor), -N) * thickness * vModelScale;
    transmittance = exp(-material.absorption.rgb * length(transmissionRay));
#endif
    vec3 transmitted = vec3(0.0);
#endif
    vec3 color = vec3(0.0);
    // A fixed trip count, but not unrolled: unrolled, every light's fields become constant-offset uniform reads,
    // which lavapipe specialises the shader on (a JIT compile per draw, 15x slower on the default scene).
    [[dont_unroll]] for (int i = 0; i < LIGHT_COUNT; ++i) {
        LightData light = lighting.lights[i];
        int type = int(light.directionType.w);
        vec3 L;
        float attenuation = 1.0;
        if (type == 0) {
            L = -light.directionType.xyz;
        } else {
            vec3 toLight = light.positionRange.xyz - vWorldPosition;
            // A light at the shaded point has no direction or finite intensity: floor the distance.
            float d2 = max(dot(toLight, toLight), 1e-8);
            L = toLight * inversesqrt(d2);
            float range = light.positionRange.w;
            float rangeFactor = 1.0;
            if (range > 0.0) {
                float r = d2 * d2 / (range * range * range * range);
                rangeFactor = clamp(1.0 - r, 0.0, 1.0);
            }
            attenuation = rangeFactor / d2;
            if (type == 2) {
                float cd = dot(light.directionType.xyz, -L);
                float a = clamp(cd * light.cone.x + light.cone.y, 0.0, 1.0);
                attenuation *= a * a;
            }
        }
        vec3 radiance = light.colorIntensity.rgb * light.colorIntensity.a * attenuation;
#ifdef SHADOWS
        if (light.cone.z >= 0.0 && dot(N, L) > 0.0) radiance *= shadowVisibility(light, vWorldPosition, surfaceNormal);
#ifdef TRANSMISSION
        // Light from behind is looked up from the other side of the surface.
        if (light.cone.z >= 0.0 && dot(N, L) <= 0.0 && transmission > 0.0)
            radiance *= shadowVisibility(light, vWorldPosition, -surfaceNormal);
#endif
#endif
#ifdef TRANSMISSION
        transmitted += transmissionTimesCosine(N, V, L, surface, transmissionRoughness) * radiance;
#endif
#ifdef SHEEN
        // The scaling at both ends of the path: the light's and the view's.
        float lightScaling = 1.0 - sheenStrength * sheenAlbedo(dot(N, L), sheenRoughness);
        color += (brdfTimesCosine(N, V, L, surface) * min(sheenScaling, lightScaling) +
                  sheenTimesCosine(N, V, L, sheenColor, sheenRoughness)) *
                 radiance;
#else
        color += brdfTimesCosine(N, V, L, surface) * radiance;
#endif
#ifdef CLEARCOAT
        coatColor += coat * brdfTimesCosine(coatNormal, V, L, coatLobe) * radiance;
#endif
    }

    float occlusion = 1.0;
#ifdef HAS_OCCLUSION_MAP
    occlusion = 1.0 + material.factors.w * (texture(occlusionMap, uvFor(3, material.texCoordSets.w)).r - 1.0);
#endif
    // Occlusion applies to indirect light only: the environment's and the uniform ambient term.
    vec3 ambient = lighting.ambient.rgb * baseColor.rgb * occlusion * (1.0 - surface.transmission);
#ifdef SHEEN
    ambient *= sheenScaling;
#endif
    color += ambient;
    vec3 environment = vec3(0.0);
#ifdef IMAGE_BASED_LIGHTING
#ifdef IBL_BRUTE_FORCE
    environment = environmentLightBruteForce(N, V, surface, occlusion);
#else
    environment = environmentLight(N, V, surface, occlusion);
#endif
#endif
#ifdef SHEEN
    // Under the environment the sheen reflects its albedo's share of the radiance its lobe gathers (the
    // Charlie-filtered cube at the sheen's roughness, about the normal: the lobe is a ring toward the horizon,
    // not a peak about the reflection) and scales what lies below.
    environment *= sheenScaling;
#ifdef IMAGE_BASED_LIGHTING
    {
        float r = clamp(sheenRoughness, float(kMinRoughness), 1.0);
        vec3 sheenRadiance = textureLod(sheenEnvironment, environmentDirection(N), r * lighting.environment.y).rgb;
        environment += sheenColor * sheenAlbedo(dot(N, V), sheenRoughness) * sheenRadiance * occlusion *
                       lighting.environment.x;
    }
#endif
#endif
#ifdef TRANSMISSION
    {
        // The opaque image where the ray leaves, at the mip level whose texels span the lobe's width (the
        // Khronos sample renderer's choice), through what the dielectric's specular lobe does not reflect:
        // under the environment its albedo there (so that reflected and let through add up to what arrives),
        // else Schlick's Fresnel at the view.
        vec4 clip = camera.viewProjection * vec4(vWorldPosition + transmissionRay, 1.0);
        vec2 uv = vec2(0.5 + 0.5 * clip.x / clip.w, 0.5 - 0.5 * clip.y / clip.w);
        vec2 size = vec2(textureSize(transmissionImage, 0));
        float lod = log2(max(size.x, size.y)) * transmissionRoughness;
        vec3 behind = textureLod(transmissionImage, uv, lod).rgb;
#ifdef IMAGE_BASED_LIGHTING
        vec3 reflected = environmentAlbedo(surface.dielectricF0, N, V, roughness);
#else
        vec3 reflected = vec3(fresnelSchlick(real3(surface.dielectricF0), real(clamp(dot(N, V), 0.0, 1.0))));
#endif
        vec3 passed = vec3(1.0) - reflected * surface.specularWeight;
        transmitted += passed * baseColor.rgb * behind;
        transmitted *= transmission * (1.0 - metallic) * transmittance;
#ifdef SHEEN
        transmitted *= sheenScaling;
#endif
        color += transmitted;
    }
#endif
    vec3 emissive = material.emissive.rgb;
#ifdef HAS_EMISSIVE_MAP
    emissive *= texture(emissiveMap, uvFor(4, material.texCoordSets2.x)).rgb;
#endif
    color += emissive;
#ifdef CLEARCOAT
    // Everything below the coat, emission included, loses what the coat reflects: from a light, the coat's
    // Fresnel at the view; from the environment, the coat's albedo under it (the same split-sum albedo that
    // weighs its reflection), so that under uniform light coat and base together return no more than the
    // base alone would.
    color = color * coatAttenuation + coatColor;
#ifdef IMAGE_BASED_LIGHTING
    float coatAlbedo = coat * environmentAlbedo(vec3(0.04), coatNormal, V, coatRoughness).x;
    environment = environment * (1.0 - coatAlbedo) + coat * environmentLight(coatNormal, V, coatLobe, occlusion);
#endif
#endif
    color += environment;
#if defined(SHADOWS) && defined(SHOW_SHADOW_CASCADES)
    // Each cascade of the directional light tinted: red, green, blue, yellow.
    const vec3 kCascadeTints[4] = vec3[4](vec3(1.0, 0.3, 0.3), vec3(0.3, 1.0, 0.3), vec3(0.3, 0.3, 1.0), vec3(1.0, 1.0, 0.3));
    int cascade = shadowCascade(vWorldPosition);
    if (cascade >= 0) color *= kCascadeTints[cascade];
#endif
    // The largest half float: HDR targets of either precision never hold an infinity, whatever the lights.
    outColor = vec4(min(color, vec3(65504.0)), baseColor.a);
}
