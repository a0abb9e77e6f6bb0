#include "reference_environment.hpp"

#include "facet/renderer/reference_brdf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <vector>

namespace facet::renderer::reference {
namespace {

constexpr double kPi = glm::pi<double>();

size_t findInterval(const double* cdf, size_t count, double value) {
    const double* it = std::upper_bound(cdf, cdf + count + 1, value);
    return size_t(std::clamp<std::ptrdiff_t>(it - cdf - 1, 0, std::ptrdiff_t(count) - 1));
}

// E(mu, roughness) of a specular lobe of reflectance f0 (1: a white metal) on a grid (mu at cell centres,
// roughness from 0 to 1 inclusive, so that roughness 1 is a grid point), and E_avg per roughness, integrated
// once.
struct AlbedoTable {
    static constexpr int kSize = 32;
    std::array<std::array<double, kSize>, kSize> e{}; // [roughness][mu]
    std::array<double, kSize> average{};

    explicit AlbedoTable(double f0) {
        for (int r = 0; r < kSize; ++r) {
            double sum = 0;
            for (int m = 0; m < kSize; ++m) {
                const double mu = (m + 0.5) / kSize, roughness = double(r) / (kSize - 1);
                e[size_t(r)][size_t(m)] =
                    directionalAlbedo(mu, roughness, glm::dvec3(0.0), 0.0, 48, glm::dvec3(f0), 1.0).specular;
                sum += e[size_t(r)][size_t(m)] * mu;
            }
            average[size_t(r)] = 2.0 * sum / kSize; // 2 * integral of E(mu) mu dmu
        }
    }
    // Linear interpolation of a table over cell centres (`centred`) or over 0..1 inclusive.
    static double lerp(const double* values, double x, bool centred) {
        const double t = std::clamp(centred ? x * kSize - 0.5 : x * (kSize - 1), 0.0, double(kSize - 1));
        const int i = std::min(int(t), kSize - 2);
        return values[i] + (values[i + 1] - values[i]) * (t - i);
    }
    double albedo(double mu, double roughness) const {
        // Between the two roughness rows around `roughness`, each interpolated at mu.
        const double t = std::clamp(roughness, 0.0, 1.0) * (kSize - 1);
        const int r = std::min(int(t), kSize - 2);
        const double below = lerp(e[size_t(r)].data(), mu, true),
                     above = lerp(e[size_t(r + 1)].data(), mu, true);
        return below + (above - below) * (t - r);
    }
    double averageAlbedo(double roughness) const { return lerp(average.data(), roughness, false); }
};

const AlbedoTable& albedoTable() {
    static const AlbedoTable table(1.0);
    return table;
}

// A clear coat's lobe: KHR_materials_clearcoat's F0 of 0.04.
const AlbedoTable& coatAlbedoTable() {
    static const AlbedoTable table(0.04);
    return table;
}

} // namespace

EnvironmentLight::EnvironmentLight(const Panorama& panorama, double intensity, double rotationDegrees)
    : panorama_(panorama), intensity_(intensity), cos_(std::cos(glm::radians(rotationDegrees))),
      sin_(std::sin(glm::radians(rotationDegrees))) {
    const uint32_t w = panorama.width, h = panorama.height;
    rowCdf_.assign(h + 1, 0.0);
    columnCdfs_.assign(size_t(w + 1) * h, 0.0);
    auto luminance = [&](uint32_t x, uint32_t y) {
        const glm::dvec3 c = panorama.at(x, y);
        return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    };
    for (uint32_t y = 0; y < h; ++y) {
        // A texel's solid angle is proportional to sin(theta) at its row.
        const double sinTheta = std::sin(kPi * (y + 0.5) / h);
        double* column = &columnCdfs_[size_t(y) * (w + 1)];
        for (uint32_t x = 0; x < w; ++x) {
            // The brightest of the texel and its neighbours: radiance() filters bilinearly, so a bright
            // texel's light reaches into its neighbours, and their density must follow it there (else rare
            // hits on them become fireflies). A floor keeps every direction reachable.
            double brightest = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int ny = std::clamp(int(y) + dy, 0, int(h) - 1);
                    brightest = std::max(brightest,
                                         luminance(uint32_t((int(x) + dx + int(w)) % int(w)), uint32_t(ny)));
                }
            const double weight = (brightest + 1e-6) * sinTheta;
            column[x + 1] = column[x] + weight;
        }
        rowCdf_[y + 1] = rowCdf_[y] + column[w];
    }
    total_ = rowCdf_[h];
}

glm::dvec3 EnvironmentLight::toPanorama(const glm::dvec3& d) const {
    return {cos_ * d.x - sin_ * d.z, d.y, sin_ * d.x + cos_ * d.z};
}
glm::dvec3 EnvironmentLight::toWorld(const glm::dvec3& p) const {
    return {cos_ * p.x + sin_ * p.z, p.y, -sin_ * p.x + cos_ * p.z};
}

glm::dvec3 EnvironmentLight::radiance(const glm::dvec3& d) const {
    const glm::dvec3 p = toPanorama(d);
    const double u = 0.5 + std::atan2(-p.x, p.z) / (2 * kPi), v = std::acos(std::clamp(p.y, -1.0, 1.0)) / kPi;
    const int w = int(panorama_.width), h = int(panorama_.height);
    const double x = u * w - 0.5, y = std::clamp(v * h - 0.5, 0.0, double(h - 1));
    const int x0 = int(std::floor(x)), y0 = std::min(int(y), h - 1), y1 = std::min(y0 + 1, h - 1);
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int xi, int yi) {
        return glm::dvec3(panorama_.at(uint32_t(((xi % w) + w) % w), uint32_t(yi)));
    };
    const glm::dvec3 top = glm::mix(at(x0, y0), at(x0 + 1, y0), fx);
    const glm::dvec3 bottom = glm::mix(at(x0, y1), at(x0 + 1, y1), fx);
    return glm::min(glm::mix(top, bottom, fy), glm::dvec3(kMaxRadiance)) * intensity_;
}

EnvironmentLight::Sample EnvironmentLight::sample(const glm::dvec2& u) const {
    const uint32_t w = panorama_.width, h = panorama_.height;
    const size_t y = findInterval(rowCdf_.data(), h, u.y * total_);
    const double* column = &columnCdfs_[y * (w + 1)];
    const double rowTotal = column[w];
    const size_t x = findInterval(column, w, u.x * rowTotal);
    // Uniform within the texel, in (u, v).
    const double withinX =
        rowTotal > 0 ? (u.x * rowTotal - column[x]) / std::max(column[x + 1] - column[x], 1e-300) : 0.5;
    const double withinY = (u.y * total_ - rowCdf_[y]) / std::max(rowCdf_[y + 1] - rowCdf_[y], 1e-300);
    const double pu = (double(x) + std::clamp(withinX, 0.0, 1.0)) / w;
    const double pv = (double(y) + std::clamp(withinY, 0.0, 1.0)) / h;
    const double phi = (pu - 0.5) * 2 * kPi, theta = pv * kPi;
    const glm::dvec3 p{-std::sin(phi) * std::sin(theta), std::cos(theta), std::cos(phi) * std::sin(theta)};
    const glm::dvec3 d = toWorld(p);
    return {d, pdf(d)};
}

double EnvironmentLight::pdf(const glm::dvec3& d) const {
    const glm::dvec3 p = toPanorama(d);
    const double u = 0.5 + std::atan2(-p.x, p.z) / (2 * kPi), v = std::acos(std::clamp(p.y, -1.0, 1.0)) / kPi;
    const uint32_t w = panorama_.width, h = panorama_.height;
    const uint32_t x = std::min(uint32_t(std::max(u, 0.0) * w), w - 1), y = std::min(uint32_t(v * h), h - 1);
    const double* column = &columnCdfs_[size_t(y) * (w + 1)];
    const double texelProbability = (column[x + 1] - column[x]) / total_;
    // Uniform in (u, v) within the texel, which spans (2 pi / w) (pi / h) in (phi, theta): per steradian the
    // density divides by sin(theta) of the direction itself (of the row's centre would be wrong for tall
    // texels).
    const double sinTheta = std::max(std::sqrt(std::max(0.0, 1.0 - p.y * p.y)), 1e-12);
    return texelProbability * double(w) * double(h) / (2 * kPi * kPi * sinTheta);
}

glm::dvec3 multipleScatteringTimesCosine(double NdotL, double NdotV, const glm::dvec3& f0,
                                         double perceptualRoughness) {
    if (NdotL <= 0) return glm::dvec3(0.0);
    const AlbedoTable& table = albedoTable();
    const double r = std::clamp(perceptualRoughness, BrdfConstants<double>::minRoughness, 1.0);
    const double eAverage = table.averageAlbedo(r);
    if (eAverage >= 1.0) return glm::dvec3(0.0);
    const glm::dvec3 fAverage = f0 + (glm::dvec3(1.0) - f0) / 21.0;
    const glm::dvec3 fMs = fAverage * fAverage * eAverage / (glm::dvec3(1.0) - fAverage * (1.0 - eAverage));
    const double lobe = (1.0 - table.albedo(NdotL, r)) * (1.0 - table.albedo(std::max(NdotV, 1e-4), r)) /
                        (kPi * (1.0 - eAverage));
    return fMs * lobe * NdotL;
}

double whiteLobeAlbedo(double NdotV, double perceptualRoughness) {
    return albedoTable().albedo(std::max(NdotV, 1e-4),
                                std::clamp(perceptualRoughness, BrdfConstants<double>::minRoughness, 1.0));
}

double coatAlbedo(double NdotV, double perceptualRoughness) {
    const double r = std::clamp(perceptualRoughness, BrdfConstants<double>::minRoughness, 1.0);
    const double mu = std::max(NdotV, 1e-4);
    const AlbedoTable& white = albedoTable();
    const double eAverage = white.averageAlbedo(r);
    const double fAverage = 0.04 + 0.96 / 21.0;
    const double fMs =
        eAverage >= 1.0 ? 0.0 : fAverage * fAverage * eAverage / (1.0 - fAverage * (1.0 - eAverage));
    return coatAlbedoTable().albedo(mu, r) + fMs * (1.0 - white.albedo(mu, r));
}

double sheenAlbedo(double NdotV, double perceptualRoughness) {
    // Integrated with cosine-weighted directions (the lobe is broad), 64 x 64 per entry of a 32 x 32 table
    // over n.v at cell centres and roughness from 0 to 1 inclusive.
    static const std::vector<double> table = [] {
        constexpr int kSize = 32, kSamples = 64;
        std::vector<double> t(size_t(kSize) * kSize);
        for (int r = 0; r < kSize; ++r)
            for (int m = 0; m < kSize; ++m) {
                const double mu = (m + 0.5) / kSize, roughness = double(r) / (kSize - 1);
                const glm::dvec3 n(0, 0, 1), v(std::sqrt(1 - mu * mu), 0, mu);
                double sum = 0;
                for (int i = 0; i < kSamples; ++i)
                    for (int j = 0; j < kSamples; ++j) {
                        const double u1 = (i + 0.5) / kSamples, phi = 2 * kPi * (j + 0.5) / kSamples;
                        const double cosL = std::sqrt(u1), sinL = std::sqrt(1 - u1);
                        const glm::dvec3 l(sinL * std::cos(phi), sinL * std::sin(phi), cosL);
                        // pdf cos / pi: f (n.l) / pdf = f pi.
                        sum += sheenTimesCosine(n, v, l, glm::dvec3(1.0), roughness).x * kPi / cosL;
                    }
                t[size_t(r) * kSize + size_t(m)] = sum / (kSamples * kSamples);
            }
        return t;
    }();
    constexpr int kSize = 32;
    const double x = std::clamp(NdotV * kSize - 0.5, 0.0, double(kSize - 1)),
                 y = std::clamp(perceptualRoughness, 0.0, 1.0) * (kSize - 1);
    const int i = std::min(int(x), kSize - 2), j = std::min(int(y), kSize - 2);
    const double fx = x - i, fy = y - j;
    auto at = [&](int r, int m) { return table[size_t(r) * kSize + size_t(m)]; };
    return (at(j, i) * (1 - fx) + at(j, i + 1) * fx) * (1 - fy) +
           (at(j + 1, i) * (1 - fx) + at(j + 1, i + 1) * fx) * fy;
}

} // namespace facet::renderer::reference
