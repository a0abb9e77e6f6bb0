// facet-reference: the CPU ground truth of a scene, as the viewer frames it.
//   facet-reference [FILE.gltf|FILE.glb] [--size WxH] [--spp N] [--tonemap none|neutral|aces] [--exposure E]
//                   [--camera INDEX] [--environment FILE|default|none] [--ambient K] [--shadows on|off]
//                   [--out DIR]
// Lit and backed as the viewer lights them by default: the built-in sky (its shadows included), no ambient,
// shadow rays toward the punctual lights.
// Writes DIR/reference.pfm (linear HDR) and DIR/reference.png (tone mapped), and prints the time it took.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/reference_renderer.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

int main(int argc, char** argv) {
    try {
        std::string file, out = "reference";
        facet::renderer::ReferenceSettings settings;
        settings.width = 320;
        settings.height = 180;
        facet::renderer::ToneMapper mapper = facet::renderer::ToneMapper::KhronosNeutral;
        float exposure = 1.0f;
        int camera = -1;
        std::string environment = "default";
        std::optional<double> ambient;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) facet::fail(facet::ErrorCode::InvalidArgument, arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--size") {
                const std::string v = value();
                const auto x = v.find('x');
                if (x == std::string::npos)
                    facet::fail(facet::ErrorCode::InvalidArgument, "--size wants WIDTHxHEIGHT");
                settings.width = static_cast<uint32_t>(std::stoul(v.substr(0, x)));
                settings.height = static_cast<uint32_t>(std::stoul(v.substr(x + 1)));
            } else if (arg == "--spp")
                settings.samplesPerPixel = static_cast<uint32_t>(std::stoul(value()));
            else if (arg == "--tonemap")
                mapper = facet::renderer::parseToneMapper(value());
            else if (arg == "--exposure")
                exposure = std::stof(value());
            else if (arg == "--camera")
                camera = std::stoi(value());
            else if (arg == "--environment")
                environment = value();
            else if (arg == "--ambient")
                ambient = std::stod(value());
            else if (arg == "--shadows") {
                const std::string v = value();
                if (v != "on" && v != "off")
                    facet::fail(facet::ErrorCode::InvalidArgument,
                                "--shadows takes on or off, not '" + v + "'");
                settings.shadows = v == "on";
            } else if (arg == "--out")
                out = value();
            else if (!arg.empty() && arg[0] == '-')
                facet::fail(facet::ErrorCode::InvalidArgument, "unknown option '" + arg + "'");
            else
                file = arg;
        }
        const facet::renderer::Scene scene =
            file.empty() ? facet::renderer::makeDefaultScene() : facet::renderer::loadGltf(file).scene;
        facet::renderer::Panorama panorama;
        if (environment == "default") {
            panorama = facet::renderer::defaultSky();
        } else if (environment != "none") {
            facet::renderer::PanoramaLoad loaded = facet::renderer::loadPanorama(environment);
            for (const std::string& w : loaded.warnings) facet::log(facet::LogLevel::Warning, w);
            panorama = std::move(loaded.panorama);
        }
        if (environment != "none") {
            settings.environment = &panorama;
            settings.environmentBackground = true;
        }
        settings.ambient = glm::dvec3(ambient.value_or(environment == "none" ? 0.08 : 0.0));
        const float aspect = float(settings.width) / float(settings.height);
        const facet::renderer::View view =
            camera >= 0 ? facet::renderer::sceneCameraView(scene, camera, aspect)
                        : facet::renderer::frameBounds(scene.worldBounds(), aspect, 0.3f, 0.3f, 0.75f);
        const auto start = std::chrono::steady_clock::now();
        const facet::ImageRGBA32F hdr = facet::renderer::renderReference(scene, view, settings);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::filesystem::create_directories(out);
        facet::renderer::writePfm(std::filesystem::path(out) / "reference.pfm", hdr);
        facet::writePng(std::filesystem::path(out) / "reference.png",
                        facet::renderer::toneMap(hdr, mapper, exposure));
        std::printf("facet-reference: %s, %ux%u, %u samples per pixel, %.2f s; wrote %s/reference.pfm and "
                    "%s/reference.png\n",
                    file.empty() ? "default scene" : file.c_str(), settings.width, settings.height,
                    settings.samplesPerPixel, seconds, out.c_str(), out.c_str());
        return 0;
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-reference: %s\n", e.what());
        return 1;
    }
}
