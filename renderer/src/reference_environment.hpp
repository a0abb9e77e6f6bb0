// The CPU reference's image-based light: the panorama as a radiance function over directions, drawn from in
// proportion to its power (a piecewise-constant density over texels), and the multiple-scattering lobe the
// GPU's energy compensation stands for (Kulla and Conty 2017), from white-metal albedos the reference
// integrates itself.
#pragma once

#include "facet/renderer/environment.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace facet::renderer::reference {

class EnvironmentLight {
public:
    // `rotationDegrees` about +Y and `intensity` as RenderSettings::environmentRotation /
    // environmentIntensity.
    EnvironmentLight(const Panorama& panorama, double intensity, double rotationDegrees);

    // Bilinear radiance seen along world direction `d` (unit).
    glm::dvec3 radiance(const glm::dvec3& d) const;
    struct Sample {
        glm::dvec3 direction;
        double pdf; // per steradian
    };
    // A direction drawn with density proportional to a texel's radiance times its solid angle; u in [0, 1)^2.
    Sample sample(const glm::dvec2& u) const;
    double pdf(const glm::dvec3& d) const;

private:
    glm::dvec3 toPanorama(const glm::dvec3& world) const;
    glm::dvec3 toWorld(const glm::dvec3& panorama) const;

    const Panorama& panorama_;
    double intensity_, cos_, sin_;
    std::vector<double> rowCdf_;     // height + 1 entries
    std::vector<double> columnCdfs_; // (width + 1) per row
    double total_ = 0;               // the sum of the texel weights
};

// The Kulla-Conty multiple-scattering BRDF times n.l, for a lobe of reflectance f0 and perceptual roughness:
// f_ms = F_ms (1 - E(n.l)) (1 - E(n.v)) / (pi (1 - E_avg)), with E the white metal's single-scattering
// albedo, E_avg its cosine-weighted mean, F_avg = f0 + (1 - f0) / 21 and F_ms = F_avg^2 E_avg / (1 - F_avg (1
// - E_avg)). Its albedo is F_ms (1 - E(n.v)): a white metal's single and multiple scattering together
// return 1.
glm::dvec3 multipleScatteringTimesCosine(double NdotL, double NdotV, const glm::dvec3& f0,
                                         double perceptualRoughness);

// The single-scattering directional albedo E(n.v) of a white metal's GGX lobe: what of the light a
// microfacet lobe scatters once, the rest being scattered again before it leaves.
double whiteLobeAlbedo(double NdotV, double perceptualRoughness);

// The directional albedo of a clear coat's lobe (F0 0.04) at n.v, single scattering integrated and tabulated
// once, plus the multiple-scattering lobe's F_ms (1 - E(n.v)): what the coat takes from the light below it
// under a uniform environment.
double coatAlbedo(double NdotV, double perceptualRoughness);

// The directional albedo of a white sheen's lobe at n.v (sheenTimesCosine integrated, tabulated once).
double sheenAlbedo(double NdotV, double perceptualRoughness);

} // namespace facet::renderer::reference
