// facet-viewer's command line.
#pragma once

#include "facet/facet.hpp"
#include "facet/renderer/scene_renderer.hpp"

#include <optional>
#include <string>

namespace viewer {

struct Options {
    std::string file;
    facet::Backend backend = facet::compiledBackends().front(); // OpenGL where it is built in
    facet::renderer::RenderSettings settings;
    facet::renderer::IblSettings ibl;
    uint32_t width = 1280, height = 720;
    int camera = -1;
    bool headless = false;
    bool ui = true; // the panel: in a window unless --no-ui, in a PNG only with --ui
    int frames = 0;
    double seconds = 0;          // windowed: quit after this long (0: when the window closes)
    uint32_t framesInFlight = 2; // windowed: command lists the GPU may still be running when the next records
    std::string out = "facet-viewer.png";
    std::string environment = "default"; // a panorama file, "default" (the built-in sky) or "none"
    std::string animation = "0";         // an index, "none" or "all"; 0 plays nothing in a file without any
    std::optional<double> time;          // headless: the animation's time in seconds (0 when not given)
    std::string variant;                 // a KHR_materials_variants name; empty: the file's own materials
    std::string thenLoad;                // windowed: loaded after the first frame as a dropped file is
    bool ambientGiven = false;           // --ambient set settings.ambient; else it follows the environment
};

// --help prints every option and exits 0; a bad command line prints why and the help and exits 2.
Options parseOptions(int argc, char** argv);

} // namespace viewer
