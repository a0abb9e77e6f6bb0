// facet-reference: the CPU ground truth of a scene, as the viewer frames it.
// `facet-reference --help` lists the options.
// Lit and backed as the viewer lights them by default: the built-in sky (its shadows included), no ambient,
// shadow rays toward the punctual lights.
// Writes DIR/reference.pfm (linear HDR) and DIR/reference.png (tone mapped), and prints the time it took.
#include "command_line.hpp"
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "sample_support.hpp"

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
        facet::samples::CommandLine line(
            "facet-reference", "the CPU ground truth: a glTF file or the built-in scene ray traced in double "
                               "precision, lit as the viewer lights by default; writes PFM and PNG");
        line.app()
            .add_option("file", file, "a .gltf or .glb file (default: the built-in scene)")
            ->type_name("FILE");
        line.size(settings.width, settings.height, "image size");
        line.count("--spp", settings.samplesPerPixel, "samples per pixel");
        line.value<facet::renderer::ToneMapper>(
            "--tonemap", mapper, "none|neutral|aces", "tone mapper of the PNG",
            [](const std::string& v) { return facet::renderer::parseToneMapper(v); },
            facet::renderer::toString(mapper));
        line.real("--exposure", exposure, "exposure of the PNG");
        line.count("--camera", camera, "view through the file's camera INDEX (default: the viewer's framing)")
            ->default_str("orbit");
        line.text("--environment", environment, "FILE.hdr|FILE.exr|default|none",
                  "the environment lighting the scene");
        line.value<std::optional<double>>(
            "--ambient", ambient, "K", "flat ambient light (default: 0.08 without an environment, else 0)",
            [](const std::string& v) -> std::optional<double> {
                return facet::samples::parseReal("--ambient", v);
            },
            "");
        line.onOff("--shadows", settings.shadows, "shadow rays toward the punctual lights");
        line.text("--out", out, "DIR", "the folder reference.pfm and reference.png go to");
        line.parse(argc, argv);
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
                        : facet::renderer::fitBounds(scene.worldBounds(), aspect, 0.3f, 0.3f);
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
