#include "facet/renderer/environment.hpp"

#include "environment_exr.hpp"
#include "facet/error.hpp"
#include "file_bytes.hpp"
#include "panorama_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/constants.hpp>
#include <memory>
#include <stb/stb_image.h>

namespace facet::renderer {
namespace {

bool startsWith(const std::vector<uint8_t>& bytes, std::string_view prefix) {
    return bytes.size() >= prefix.size() && std::memcmp(bytes.data(), prefix.data(), prefix.size()) == 0;
}

// stb_image reads past the end of a Radiance file as zeros, so a truncated file would decode into a black
// band. This walks the header and every scanline (flat, or run-length encoded per channel) and reports what
// is wrong instead; an empty string when the whole image is there.
std::string radianceProblem(const std::vector<uint8_t>& bytes, int& width, int& height) {
    size_t at = 0;
    auto line = [&] {
        std::string text;
        while (at < bytes.size() && bytes[at] != '\n') text += char(bytes[at++]);
        if (at < bytes.size()) ++at;
        return text;
    };
    for (std::string text = line(); !text.empty(); text = line()) {
        if (at >= bytes.size()) return "ends inside its header";
        if (text.rfind("FORMAT=", 0) == 0 && text != "FORMAT=32-bit_rle_rgbe")
            return "is in Radiance format '" + text.substr(7) + "'; Facet reads 32-bit_rle_rgbe";
    }
    if (at >= bytes.size()) return "ends inside its header";
    if (std::sscanf(line().c_str(), "-Y %d +X %d", &height, &width) != 2)
        return "has no '-Y height +X width' resolution line (other orientations are not read)";
    if (std::string shape = panoramaShapeProblem(width, height); !shape.empty()) return shape;
    for (int y = 0; y < height; ++y) {
        const std::string truncated = "is truncated: scanline " + std::to_string(y) + " of " +
                                      std::to_string(height) + " is incomplete";
        if (at + 4 > bytes.size()) return truncated;
        const bool encoded =
            width >= 8 && width < 32768 && bytes[at] == 2 && bytes[at + 1] == 2 && !(bytes[at + 2] & 0x80);
        if (!encoded) {
            // Flat (or old-style run-length) scanlines: four bytes a texel, at most.
            at += size_t(width) * 4;
            if (at > bytes.size()) return truncated;
            continue;
        }
        if ((bytes[at + 2] << 8 | bytes[at + 3]) != width)
            return "scanline " + std::to_string(y) + " declares a width other than the image's";
        at += 4;
        for (int channel = 0; channel < 4; ++channel) {
            for (int x = 0; x < width;) {
                if (at >= bytes.size()) return truncated;
                int count = bytes[at++];
                const bool run = count > 128;
                if (run) count -= 128;
                if (count == 0 || x + count > width)
                    return "scanline " + std::to_string(y) + " has a run reaching beyond its width";
                at += run ? 1 : size_t(count);
                if (at > bytes.size()) return truncated;
                x += count;
            }
        }
    }
    return {};
}

PanoramaLoad readRadiance(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
    int width = 0, height = 0;
    if (const std::string problem = radianceProblem(bytes, width, height); !problem.empty())
        fail(ErrorCode::InvalidArgument, file.string() + ": " + problem);
    int w = 0, h = 0, channels = 0;
    const std::unique_ptr<float, void (*)(void*)> pixels(
        stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 3), stbi_image_free);
    if (!pixels)
        fail(ErrorCode::InvalidArgument, file.string() + ": cannot be decoded: " + stbi_failure_reason());
    PanoramaLoad load;
    load.panorama.width = uint32_t(w);
    load.panorama.height = uint32_t(h);
    load.panorama.texels.resize(size_t(w) * size_t(h));
    const float* p = pixels.get();
    for (glm::vec4& t : load.panorama.texels) t = glm::vec4(p[0], p[1], p[2], 1.0f), p += 3;
    return load;
}

constexpr float kRingingTolerance = 0.01f;

void sanitise(const std::filesystem::path& file, PanoramaLoad& load) {
    size_t notFinite = 0, negative = 0, tooLarge = 0;
    for (glm::vec4& t : load.panorama.texels)
        for (int c = 0; c < 3; ++c) {
            float& v = t[c];
            if (std::isnan(v)) {
                v = 0.0f, ++notFinite;
            } else if (std::isinf(v)) {
                v = v > 0 ? kMaxRadiance : 0.0f, ++notFinite;
            } else if (v < 0.0f) {
                // Lossy OpenEXR compression (DWAA, DWAB) rings a little below zero around dark texels: the
                // shared environments reach -0.0013. That is zeroed quietly; more negative values are not
                // ringing, and are reported.
                if (v < -kRingingTolerance) ++negative;
                v = 0.0f;
            } else if (v > kMaxRadiance) {
                v = kMaxRadiance, ++tooLarge;
            }
        }
    auto report = [&](size_t count, const std::string& what) {
        if (count)
            load.warnings.push_back(file.string() + ": " + std::to_string(count) + " texel channel(s) " +
                                    what);
    };
    report(notFinite, "not finite (NaN replaced by 0, infinities by the largest half float)");
    report(negative, "below -0.01, replaced by 0");
    report(tooLarge, "above 65504, the largest half float, clamped to it");
}

} // namespace

PanoramaLoad loadPanorama(const std::filesystem::path& file) {
    const std::vector<uint8_t> bytes = detail::readFileBytes(file);
    PanoramaLoad load;
    if (startsWith(bytes, "#?RADIANCE") || startsWith(bytes, "#?RGBE")) {
        load = readRadiance(file, bytes);
    } else if (startsWith(bytes, "\x76\x2f\x31\x01")) {
        load = readOpenExr(file, bytes);
    } else {
        int w = 0, h = 0, channels = 0;
        const bool image = stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels) != 0;
        fail(ErrorCode::InvalidArgument,
             file.string() + (image ? ": is a low-dynamic-range image" : ": is not an image") +
                 "; environments are HDR panoramas (Radiance .hdr or OpenEXR .exr)");
    }
    load.panorama.name = file.filename().string();
    sanitise(file, load);
    return load;
}

bool openExrSupported() {
    return kOpenExrBuiltIn;
}

glm::vec2 panoramaUv(const glm::vec3& d) {
    return {0.5f + std::atan2(-d.x, d.z) / glm::two_pi<float>(),
            std::acos(std::clamp(d.y, -1.0f, 1.0f)) / glm::pi<float>()};
}

glm::vec3 panoramaDirection(const glm::vec2& uv) {
    const float phi = (uv.x - 0.5f) * glm::two_pi<float>(); // atan2(-x, z)
    const float theta = uv.y * glm::pi<float>();
    const float s = std::sin(theta);
    return {-std::sin(phi) * s, std::cos(theta), std::cos(phi) * s};
}

Panorama defaultSky(uint32_t width) {
    Panorama p;
    p.name = "default sky";
    p.width = std::max(width, 2u);
    p.height = p.width / 2;
    p.texels.resize(size_t(p.width) * p.height);
    const glm::vec3 zenith{0.18f, 0.32f, 0.62f}, horizon{0.85f, 0.88f, 0.92f};
    const glm::vec3 ground{0.16f, 0.14f, 0.12f}, groundHorizon{0.35f, 0.33f, 0.30f};
    const glm::vec3 sun = glm::normalize(glm::vec3(0.45f, 0.55f, 0.70f));
    const glm::vec3 sunColor{28.0f, 25.0f, 21.0f};
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x) {
            const glm::vec3 d =
                panoramaDirection({(float(x) + 0.5f) / float(p.width), (float(y) + 0.5f) / float(p.height)});
            glm::vec3 c;
            if (d.y >= 0.0f) {
                c = glm::mix(horizon, zenith, std::pow(d.y, 0.45f));
                // A glow of about 6 degrees: bright enough to give a direction, wide enough that the
                // prefiltered mips need no sample on a small source.
                const float angle = std::acos(std::clamp(glm::dot(d, sun), -1.0f, 1.0f));
                c += sunColor * std::exp(-angle * angle / (2.0f * 0.1f * 0.1f));
            } else {
                c = glm::mix(groundHorizon, ground, std::pow(-d.y, 0.35f));
            }
            p.texels[size_t(y) * p.width + x] = glm::vec4(c, 1.0f);
        }
    return p;
}

Panorama uniformPanorama(const glm::vec3& radiance) {
    Panorama p;
    p.name = "uniform";
    p.width = 2;
    p.height = 1;
    p.texels.assign(2, glm::vec4(radiance, 1.0f));
    return p;
}

} // namespace facet::renderer
