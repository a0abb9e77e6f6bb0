#include "facet/renderer/reference_brdf.hpp"

namespace facet::renderer::reference {

Albedo directionalAlbedo(double NdotV, double perceptualRoughness, const glm::dvec3& baseColor,
                         double metallic, int samplesPerAxis, const glm::dvec3& dielectricF0,
                         double specularWeight) {
    const double pi = BrdfConstants<double>::pi;
    const double roughness = std::clamp(perceptualRoughness, BrdfConstants<double>::minRoughness, 1.0);
    const double alpha = roughness * roughness;
    const glm::dvec3 n(0, 0, 1), v(std::sqrt(std::max(0.0, 1 - NdotV * NdotV)), 0, NdotV);
    const glm::dvec3 diffuseColor = baseColor * (1 - metallic);
    // The specular lobe's Fresnel, glTF's mix of the dielectric's and the metal's.
    auto fresnel = [&](double VdotH) {
        return glm::mix(fresnelSchlick(dielectricF0, VdotH) * specularWeight,
                        fresnelSchlick(baseColor, VdotH), metallic);
    };
    Albedo a;
    const double count = double(samplesPerAxis) * samplesPerAxis;
    for (int i = 0; i < samplesPerAxis; ++i)
        for (int j = 0; j < samplesPerAxis; ++j) {
            const double u1 = (i + 0.5) / samplesPerAxis, u2 = (j + 0.5) / samplesPerAxis, phi = 2 * pi * u2;
            // Specular: h from the GGX distribution (pdf D (n.h)), l = reflect(-v, h); the estimator's weight
            // f (n.l) / pdf(l) reduces to 4 F V (n.l)(v.h) / (n.h), with V the visibility term.
            const double cosH = std::sqrt((1 - u1) / (1 + (alpha * alpha - 1) * u1)),
                         sinH = std::sqrt(1 - cosH * cosH);
            const glm::dvec3 h(sinH * std::cos(phi), sinH * std::sin(phi), cosH);
            const double VdotH = glm::dot(v, h);
            const glm::dvec3 l = 2 * VdotH * h - v;
            if (l.z > 0 && VdotH > 0) {
                const glm::dvec3 F = fresnel(VdotH);
                const double weight = 4 *
                                      visibilitySmithGgxCorrelated(
                                          l.z, std::max(NdotV, BrdfConstants<double>::minNdotV), alpha) *
                                      l.z * VdotH / cosH;
                a.specular += F.x * weight / count;
            }
            // Diffuse: cosine-weighted l, whose weight f (n.l) / pdf reduces to (1 - F) c_diff.
            const double cosL = std::sqrt(u1), sinL = std::sqrt(1 - u1);
            const glm::dvec3 ld(sinL * std::cos(phi), sinL * std::sin(phi), cosL);
            const glm::dvec3 sum = ld + v;
            const double length = glm::length(sum);
            const glm::dvec3 hd = length > 1e-12 ? sum / length : n;
            const glm::dvec3 F =
                fresnelSchlick(dielectricF0, std::clamp(glm::dot(v, hd), 0.0, 1.0)) * specularWeight;
            a.diffuse += (1 - F.x) * diffuseColor.x / count;
        }
    return a;
}

} // namespace facet::renderer::reference
