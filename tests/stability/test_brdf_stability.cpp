// Numerical stability of the shading functions on the CPU: sweeps over edge values, and the white furnace.
#include "facet/renderer/reference_brdf.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

using namespace facet::renderer::reference;

namespace {

// Directions at a given cosine to +Z and azimuth.
glm::vec3 direction(float cosine, float azimuth) {
    const float s = std::sqrt(std::max(0.0f, 1.0f - cosine * cosine));
    return {s * std::cos(azimuth), s * std::sin(azimuth), cosine};
}

std::vector<float> withGrid(std::vector<float> edges, int steps) {
    for (int i = 1; i < steps; ++i) edges.push_back(float(i) / float(steps));
    return edges;
}

} // namespace

TEST_CASE("the BRDF is finite and non-negative over a million edge combinations", "[stability]") {
    const float denormal = std::numeric_limits<float>::denorm_min() * 64;
    const std::vector<float> cosines = withGrid({0.0f, denormal, 1e-7f, 1e-4f, 0.5f, 1.0f}, 10);
    const std::vector<float> roughness =
        withGrid({0.0f, 1e-4f, BrdfConstants<float>::minRoughness, 1.0f}, 20);
    const float intensities[] = {0.0f, 1e-30f, 1e30f};
    const glm::vec3 n(0, 0, 1);
    uint64_t evaluations = 0, failures = 0;
    float largest = 0;
    auto check = [&](const glm::vec3& nn, const glm::vec3& v, const glm::vec3& l, const glm::vec3& base,
                     float metal, float rough) {
        const glm::vec3 f = brdfTimesCosine(nn, v, l, base, metal, rough);
        for (float intensity : intensities) {
            const glm::vec3 radiance = f * intensity;
            ++evaluations;
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(radiance[c]) || radiance[c] < 0.0f) {
                    if (failures++ < 5)
                        UNSCOPED_INFO("n.v " << glm::dot(nn, v) << " n.l " << glm::dot(nn, l) << " roughness "
                                             << rough << " metallic " << metal << " intensity " << intensity
                                             << " gives " << radiance[c]);
                }
                largest = std::max(largest, radiance[c]);
            }
        }
    };
    for (float cv : cosines)
        for (float cl : cosines)
            for (int azimuth = 0; azimuth < 24; ++azimuth)
                for (float r : roughness)
                    for (float metal : {0.0f, 1.0f})
                        for (float base : {0.0f, 1.0f}) {
                            const glm::vec3 v = direction(cv, 0.0f);
                            const glm::vec3 l = direction(cl, float(azimuth) * 0.2617994f);
                            check(n, v, l, glm::vec3(base), metal, r);
                        }
    // The degenerate geometries: light along the view, light opposite the view, zero vectors.
    for (float cv : cosines)
        for (float r : roughness)
            for (float metal : {0.0f, 1.0f}) {
                const glm::vec3 v = direction(cv, 0.3f);
                check(n, v, v, glm::vec3(1), metal, r);
                check(n, v, -v, glm::vec3(1), metal, r);
                check(glm::vec3(0), v, v, glm::vec3(1), metal, r);
                check(n, glm::vec3(0), v, glm::vec3(1), metal, r);
                check(n, v, glm::vec3(0), glm::vec3(1), metal, r);
            }
    std::printf("BRDF sweep: %llu evaluations in fp32, %llu non-finite or negative; largest radiance %g\n",
                static_cast<unsigned long long>(evaluations), static_cast<unsigned long long>(failures),
                double(largest));
    CHECK(evaluations >= 1000000);
    CHECK(failures == 0);
}

TEST_CASE("white furnace: the specular lobe's albedo stays within 1 for every roughness and F0",
          "[stability][furnace]") {
    double worstMetal = 0, worstDielectric = 0;
    std::string worstMetalAt, worstDielectricAt;
    for (double f0 : {0.0, 0.04, 0.25, 0.5, 0.75, 1.0})
        for (double r : {0.0, 0.045, 0.1, 0.25, 0.5, 0.75, 1.0})
            for (double nv : {1.0, 0.75, 0.5, 0.25, 0.1, 0.02}) {
                // A metal with base colour F0 has the specular lobe alone, with that reflectance at normal
                // incidence.
                const Albedo metal = directionalAlbedo(nv, r, glm::dvec3(f0), 1.0);
                if (metal.total() > worstMetal) {
                    worstMetal = metal.total();
                    worstMetalAt = "F0 " + std::to_string(f0) + ", roughness " + std::to_string(r) +
                                   ", n.v " + std::to_string(nv);
                }
                // A white dielectric: the diffuse lobe under (1 - F) plus the F0 = 0.04 specular lobe.
                const Albedo dielectric = directionalAlbedo(nv, r, glm::dvec3(f0), 0.0);
                if (dielectric.total() > worstDielectric) {
                    worstDielectric = dielectric.total();
                    worstDielectricAt = "base " + std::to_string(f0) + ", roughness " + std::to_string(r) +
                                        ", n.v " + std::to_string(nv);
                }
            }
    std::printf("white furnace: worst metal albedo %.6f (%s)\n", worstMetal, worstMetalAt.c_str());
    // glTF's dielectric mix, (1 - F) Lambert + F specular with F taken per half vector, is not
    // energy-conserving (the specification says so): at grazing views of smooth surfaces the two lobes
    // together reflect more than arrives. The figure is printed for the record; docs/pbr.md discusses it.
    std::printf("white furnace: worst dielectric albedo %.6f (%s), the glTF mix's known excess\n",
                worstDielectric, worstDielectricAt.c_str());
    CHECK(worstMetal <= 1.0 + 1e-3);
}

TEST_CASE("fp32 shading agrees with the double-precision reference", "[stability][precision]") {
    double worst = 0;
    const glm::dvec3 n(0, 0, 1);
    for (double cv : {1.0, 0.8, 0.5, 0.2, 0.05})
        for (double cl : {1.0, 0.8, 0.5, 0.2, 0.05})
            for (double r : {0.045, 0.1, 0.3, 0.6, 1.0})
                for (double metal : {0.0, 1.0})
                    for (int azimuth = 0; azimuth < 8; ++azimuth) {
                        const double s = std::sqrt(1 - cl * cl);
                        const glm::dvec3 v(std::sqrt(1 - cv * cv), 0, cv);
                        const glm::dvec3 l(s * std::cos(azimuth * 0.785), s * std::sin(azimuth * 0.785), cl);
                        const glm::dvec3 base(0.9, 0.5, 0.1);
                        const glm::dvec3 exact = brdfTimesCosine(n, v, l, base, metal, r);
                        const glm::vec3 single = brdfTimesCosine(glm::vec3(n), glm::vec3(v), glm::vec3(l),
                                                                 glm::vec3(base), float(metal), float(r));
                        for (int c = 0; c < 3; ++c)
                            if (exact[c] > 1e-6)
                                worst = std::max(worst, std::abs(double(single[c]) - exact[c]) / exact[c]);
                    }
    std::printf("fp32 against fp64: largest relative difference %.3g\n", worst);
    CHECK(worst <= 1e-4);
}
