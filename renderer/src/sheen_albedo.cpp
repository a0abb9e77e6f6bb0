#include "sheen_albedo.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/packing.hpp>

namespace facet::renderer::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinRoughness = 0.045; // the shaders' floor
constexpr int kSamples = 48;            // per axis of (cos theta, phi)

// The lobe as pbr_brdf.glsl's sheenTimesCosine writes it, for a white sheen.
double sheenTimesCosine(double NdotV, double NdotL, double NdotH, double roughness) {
    const double r = std::clamp(roughness, kMinRoughness, 1.0), inverseAlpha = 1.0 / (r * r);
    const double sin2 = std::max(1.0 - NdotH * NdotH, 0.0);
    const double D = (2.0 + inverseAlpha) * std::pow(sin2, 0.5 * inverseAlpha) / (2.0 * kPi);
    return D / (4.0 * (NdotL + NdotV - NdotL * NdotV)) * NdotL;
}

} // namespace

std::vector<float> sheenAlbedoTable() {
    std::vector<float> table(size_t(kSheenAlbedoSize) * kSheenAlbedoSize);
    for (uint32_t y = 0; y < kSheenAlbedoSize; ++y)
        for (uint32_t x = 0; x < kSheenAlbedoSize; ++x) {
            const double NdotV = (x + 0.5) / kSheenAlbedoSize, roughness = (y + 0.5) / kSheenAlbedoSize;
            const double sinV = std::sqrt(1.0 - NdotV * NdotV);
            double sum = 0;
            // Directions uniform over the hemisphere: cos theta uniform in (0, 1), phi in (0, 2 pi).
            for (int i = 0; i < kSamples; ++i)
                for (int j = 0; j < kSamples; ++j) {
                    const double NdotL = (i + 0.5) / kSamples, phi = 2.0 * kPi * (j + 0.5) / kSamples;
                    const double sinL = std::sqrt(1.0 - NdotL * NdotL);
                    // v = (sinV, 0, NdotV), l = (sinL cos phi, sinL sin phi, NdotL); h = (v + l) / |v + l|.
                    const double hx = sinV + sinL * std::cos(phi), hy = sinL * std::sin(phi),
                                 hz = NdotV + NdotL;
                    const double length = std::sqrt(hx * hx + hy * hy + hz * hz);
                    sum += sheenTimesCosine(NdotV, NdotL, length > 0 ? hz / length : 1.0, roughness);
                }
            table[size_t(y) * kSheenAlbedoSize + x] = float(sum * 2.0 * kPi / (kSamples * kSamples));
        }
    return table;
}

Texture makeSheenAlbedoTexture(Device& device) {
    const std::vector<float> table = sheenAlbedoTable();
    std::vector<uint16_t> texels(table.size() * 4, 0);
    for (size_t i = 0; i < table.size(); ++i) texels[i * 4] = glm::packHalf1x16(table[i]);
    Texture texture = device.createTexture({.format = Format::RGBA16_FLOAT,
                                            .width = kSheenAlbedoSize,
                                            .height = kSheenAlbedoSize,
                                            .name = "sheen albedo table"});
    texture.upload(texels.data(), texels.size() * sizeof(uint16_t));
    return texture;
}

} // namespace facet::renderer::detail
