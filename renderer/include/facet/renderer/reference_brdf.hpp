// The glTF 2.0 metallic-roughness BRDF in C++, written from the formulas (docs/pbr.md) independently of the
// GLSL, for the numerical-stability suite and as the CPU ground truth. Templated so that the same code runs
// in double (the reference) and in float (the precision shaders have).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace facet::renderer::reference {

template <class T>
struct BrdfConstants {
    static constexpr T pi = T(3.14159265358979323846);
    static constexpr T minRoughness = T(0.045); // the same floors as the shaders, for the same reasons
    static constexpr T minNdotV = T(1e-4);
};

// GGX with the denominator's (n.h)^2 (a^2 - 1) + 1 written as (n.h)^2 a^2 + |n x h|^2 (Lagrange's identity):
// near the highlight 1 - (n.h)^2 cancels catastrophically in fp32, |n x h|^2 does not.
template <class T>
T distributionGgx(const glm::vec<3, T>& n, const glm::vec<3, T>& h, T alpha) {
    const T a2 = alpha * alpha;
    const T NdotH = std::clamp(glm::dot(n, h), T(0), T(1));
    const glm::vec<3, T> cross = glm::cross(n, h);
    const T d = NdotH * NdotH * a2 + glm::dot(cross, cross);
    return d > T(0) ? a2 / (BrdfConstants<T>::pi * d * d) : T(0);
}

template <class T>
T visibilitySmithGgxCorrelated(T NdotL, T NdotV, T alpha) {
    const T a2 = alpha * alpha;
    const T denominator = NdotL * std::sqrt(NdotV * NdotV * (T(1) - a2) + a2) +
                          NdotV * std::sqrt(NdotL * NdotL * (T(1) - a2) + a2);
    return denominator > T(0) ? T(0.5) / denominator : T(0);
}

template <class T>
glm::vec<3, T> fresnelSchlick(const glm::vec<3, T>& f0, T VdotH) {
    const T m = std::clamp(T(1) - VdotH, T(0), T(1));
    const T m5 = m * m * m * m * m;
    return f0 + (glm::vec<3, T>(T(1)) - f0) * m5;
}

// The GGX specular lobe D V for unit n, v, l above the horizon (n.l > 0, the caller's check), with v.h for
// its Fresnel: n.v and the perceptual roughness floored as the shaders floor them, n standing in for the half
// vector where l = -v leaves none.
template <class T>
struct GgxLobe {
    T value, VdotH;
};
template <class T>
GgxLobe<T> ggxLobe(const glm::vec<3, T>& n, const glm::vec<3, T>& v, const glm::vec<3, T>& l, T NdotL,
                   T perceptualRoughness) {
    const T NdotV = std::max(glm::dot(n, v), BrdfConstants<T>::minNdotV);
    const glm::vec<3, T> sum = l + v;
    const T length = glm::length(sum);
    const glm::vec<3, T> h = length > T(1e-6) ? sum / length : n;
    const T roughness = std::clamp(perceptualRoughness, BrdfConstants<T>::minRoughness, T(1));
    const T alpha = roughness * roughness;
    return {distributionGgx(n, h, alpha) * visibilitySmithGgxCorrelated(NdotL, NdotV, alpha),
            std::clamp(glm::dot(v, h), T(0), T(1))};
}

// f(l, v) (n.l) for unit vectors n, v, l; zero below the horizon. glTF's material = mix(dielectric, metal,
// metallic): the dielectric's specular lobe weighed by Schlick's Fresnel from `dielectricF0` (0.04 for
// ior 1.5; KHR_materials_ior and _specular change it) times `specularWeight`, its diffuse lobe by one minus
// that; the metal's specular lobe by Schlick's Fresnel from the base colour. KHR_materials_transmission
// takes `transmission` of the diffuse lobe (transmissionTimesCosine has it).
template <class T>
glm::vec<3, T> brdfTimesCosine(const glm::vec<3, T>& n, const glm::vec<3, T>& v, const glm::vec<3, T>& l,
                               const glm::vec<3, T>& baseColor, T metallic, T perceptualRoughness,
                               const glm::vec<3, T>& dielectricF0 = glm::vec<3, T>(T(0.04)),
                               T specularWeight = T(1), T transmission = T(0)) {
    using V3 = glm::vec<3, T>;
    const T NdotL = glm::dot(n, l);
    if (!(NdotL > T(0))) return V3(T(0));
    const auto [lobe, VdotH] = ggxLobe(n, v, l, NdotL, perceptualRoughness);
    const V3 dielectricFresnel = fresnelSchlick(dielectricF0, VdotH) * specularWeight;
    const V3 dielectric =
        (V3(T(1)) - dielectricFresnel) * baseColor * ((T(1) - transmission) / BrdfConstants<T>::pi) +
        dielectricFresnel * lobe;
    const V3 metal = fresnelSchlick(baseColor, VdotH) * lobe;
    return glm::mix(dielectric, metal, metallic) * NdotL;
}

// KHR_materials_transmission's thin-walled specular BTDF times |n.l|, for l below the surface (zero above
// it), from the extension's definition: the GGX lobe of the direction l mirrored through the surface's plane,
// weighed by 1 minus the dielectric's Fresnel and tinted by the base colour. Only the dielectric transmits:
// the caller weighs it by transmission x (1 - metallic).
template <class T>
glm::vec<3, T> transmissionTimesCosine(const glm::vec<3, T>& n, const glm::vec<3, T>& v,
                                       const glm::vec<3, T>& l, const glm::vec<3, T>& baseColor,
                                       T perceptualRoughness, const glm::vec<3, T>& dielectricF0,
                                       T specularWeight) {
    using V3 = glm::vec<3, T>;
    const V3 mirrored = l - T(2) * glm::dot(n, l) * n;
    const T NdotL = glm::dot(n, mirrored);
    if (!(NdotL > T(0))) return V3(T(0));
    const auto [lobe, VdotH] = ggxLobe(n, v, mirrored, NdotL, perceptualRoughness);
    const V3 passed = V3(T(1)) - fresnelSchlick(dielectricF0, VdotH) * specularWeight;
    return passed * baseColor * (lobe * NdotL);
}

// KHR_materials_sheen's lobe times n.l: the Charlie distribution D = (2 + 1/a) sin(n, h)^(1/a) / (2 pi), a =
// roughness^2 with the shaders' floor, and the Neubelt-Pettineo visibility 1 / (4 (n.l + n.v - n.l n.v)).
template <class T>
glm::vec<3, T> sheenTimesCosine(const glm::vec<3, T>& n, const glm::vec<3, T>& v, const glm::vec<3, T>& l,
                                const glm::vec<3, T>& sheenColor, T perceptualRoughness) {
    const T NdotL = glm::dot(n, l);
    if (!(NdotL > T(0))) return glm::vec<3, T>(T(0));
    const T NdotV = std::max(glm::dot(n, v), BrdfConstants<T>::minNdotV);
    const glm::vec<3, T> sum = l + v;
    const T length = glm::length(sum);
    const glm::vec<3, T> h = length > T(1e-6) ? sum / length : n;
    const T roughness = std::clamp(perceptualRoughness, BrdfConstants<T>::minRoughness, T(1));
    const T inverseAlpha = T(1) / (roughness * roughness);
    const glm::vec<3, T> cross = glm::cross(n, h);
    const T D = (T(2) + inverseAlpha) *
                std::pow(std::min(glm::dot(cross, cross), T(1)), inverseAlpha / T(2)) /
                (T(2) * BrdfConstants<T>::pi);
    return sheenColor * (D / (T(4) * (NdotL + NdotV - NdotL * NdotV)) * NdotL);
}

// Directional albedo: the integral of f (n.l) over the hemisphere for a view at `NdotV`, by stratified
// importance sampling (GGX half vectors for the specular lobe, cosine-weighted directions for the diffuse
// one), in double.
struct Albedo {
    double specular = 0, diffuse = 0;
    double total() const { return specular + diffuse; }
};
Albedo directionalAlbedo(double NdotV, double perceptualRoughness, const glm::dvec3& baseColor,
                         double metallic, int samplesPerAxis = 256,
                         const glm::dvec3& dielectricF0 = glm::dvec3(0.04), double specularWeight = 1.0);

} // namespace facet::renderer::reference
