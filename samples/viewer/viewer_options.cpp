#include "viewer_options.hpp"

#include "command_line.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"

#include <cstdio>

namespace viewer {

namespace {

glm::vec3 parseColor(const std::string& flag, const std::string& value) {
    glm::vec3 c;
    char end = 0;
    if (std::sscanf(value.c_str(), "%f,%f,%f%c", &c.r, &c.g, &c.b, &end) != 3 || c.r < 0 || c.g < 0 ||
        c.b < 0)
        facet::fail(facet::ErrorCode::InvalidArgument,
                    flag + " takes three non-negative linear values R,G,B, not '" + value + "'");
    return c;
}

std::string colorText(const glm::vec3& c) {
    char text[64];
    std::snprintf(text, sizeof text, "%g,%g,%g", c.r, c.g, c.b);
    return text;
}

} // namespace

Options parseOptions(int argc, char** argv) {
    Options o;
    namespace r = facet::renderer;
    facet::samples::CommandLine line("facet-viewer", "glTF 2.0 models (or a built-in scene) through Facet's "
                                                     "PBR renderer: a window with a panel when there is "
                                                     "a display, else a PNG whose path it prints");
    line.app()
        .add_option("file", o.file, "a .gltf or .glb file (default: the built-in scene)")
        ->type_name("FILE");
    line.backend(o.backend);
    line.count("--msaa", o.settings.msaa, "MSAA samples (a count the device offers: facet-info lists them)");
    line.size(o.width, o.height, "window or image size");
    line.value<r::ToneMapper>(
        "--tonemap", o.settings.toneMapper, "none|neutral|aces", "tone mapper",
        [](const std::string& v) { return r::parseToneMapper(v); }, r::toString(o.settings.toneMapper));
    line.real("--exposure", o.settings.exposure, "exposure, a factor on the HDR image");
    line.count("--camera", o.camera, "view through the file's camera INDEX (default: an orbit camera)")
        ->default_str("orbit");
    line.flag("--headless", o.headless, "render one frame into a PNG even when there is a display");
    CLI::Option* ui =
        line.app().add_flag("--ui,!--no-ui", o.ui, "draw the panel (default: in a window yes, in a PNG no)");
    line.count("--frames", o.frames, "windowed: draw N frames back to back and quit (0: draw on demand)");
    line.real("--seconds", o.seconds, "windowed: quit after S seconds (0: when the window closes)");
    line.count("--frames-in-flight", o.framesInFlight, "windowed: command lists in flight, 1-4");
    CLI::Option* out =
        line.text("--out", o.out, "FILE.png", "the PNG a headless run writes (implies --headless)");
    line.text("--environment", o.environment, "FILE.hdr|FILE.exr|default|none",
              "the environment lighting the scene (default: the built-in sky)");
    line.real("--env-intensity", o.settings.environmentIntensity, "environment intensity");
    line.real("--env-rotation", o.settings.environmentRotation, "environment rotation about +Y, in degrees");
    line.value<r::Background>(
        "--background", o.settings.background, "environment|blurred|color", "what is behind the scene",
        [](const std::string& v) { return r::parseBackground(v); }, r::toString(o.settings.background));
    line.value<glm::vec3>(
        "--clear-color", o.settings.clearColor, "R,G,B", "the background colour (linear)",
        [](const std::string& v) { return parseColor("--clear-color", v); },
        colorText(o.settings.clearColor));
    std::optional<float> ambient;
    line.value<std::optional<float>>(
        "--ambient", ambient, "K", "flat ambient light (default: 0.08 without an environment, else 0)",
        [](const std::string& v) -> std::optional<float> {
            return static_cast<float>(facet::samples::parseReal("--ambient", v));
        },
        "");
    line.onOff("--shadows", o.settings.shadows, "shadows from the punctual lights");
    line.count("--shadow-size", o.settings.shadow.mapSize, "texels on a side of each shadow map");
    line.count("--cascades", o.settings.shadow.cascades, "the sun's shadow cascades, 1-4");
    line.count("--shadow-filter", o.settings.shadow.filterRadius, "PCF radius, 0-4");
    line.flag("--show-cascades", o.settings.shadow.showCascades, "tint what each cascade covers");
    line.value<r::IblIntegration>(
        "--ibl", o.settings.iblIntegration, "split-sum|brute-force",
        "how the environment's light is integrated",
        [](const std::string& v) { return r::parseIblIntegration(v); },
        r::toString(o.settings.iblIntegration));
    line.count("--ibl-samples", o.settings.bruteForceSamples, "brute-force: direction triples per pixel");
    line.value<r::DiffuseIrradiance>(
        "--irradiance", o.ibl.diffuse, "sh9|cube", "how the diffuse light is made",
        [](const std::string& v) { return r::parseDiffuseIrradiance(v); }, r::toString(o.ibl.diffuse));
    line.text("--animation", o.animation, "N|none|all", "the animation that plays");
    line.value<std::optional<double>>(
        "--time", o.time, "SECONDS", "headless: pose the animation at this time",
        [](const std::string& v) -> std::optional<double> { return facet::samples::parseReal("--time", v); },
        "0");
    line.text("--variant", o.variant, "NAME", "a KHR_materials_variants variant")
        ->default_str("the file's own");
    line.text(
        "--then-load", o.thenLoad, "FILE",
        "windowed: after the first frame, load FILE as if it were dropped onto the window (for scripts)");
    line.parse(argc, argv);

    if (out->count() > 0) o.headless = true;
    if (!o.headless && !facet::Window::displayAvailable()) o.headless = true;
    // In a PNG the panel appears only when asked for.
    if (o.headless && ui->count() == 0) o.ui = false;
    // The flat ambient term stands in for an environment: with one, it is off unless asked for.
    o.ambientGiven = ambient.has_value();
    o.settings.ambient = glm::vec3(ambient.value_or(o.environment == "none" ? 0.08f : 0.0f));
#if !FACET_VIEWER_HAS_UI
    if (ui->count() > 0 && o.ui)
        facet::fail(facet::ErrorCode::Unsupported,
                    "--ui: this facet-viewer was built without Dear ImGui (Debian: libimgui-dev)");
    o.ui = false;
#endif
    return o;
}

} // namespace viewer
