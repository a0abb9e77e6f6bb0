// What facet-bench was asked to do, shared by its sections.
#pragma once

#include "facet/facet.hpp"

#include <filesystem>
#include <vector>

namespace facet::bench {

struct Options {
    bool quick = false;
    std::filesystem::path out = "bench";
    std::vector<Backend> backends{Backend::OpenGL, Backend::Vulkan};
    std::filesystem::path assets;
    std::vector<uint32_t> objects;   // the renderer section's object counts, the overhead section's draw
                                     // counts, the skinning section's characters
    bool noFragmentsOnly = false;    // the renderer and overhead sections' cases without fragments alone
    bool litOnly = false;            // the accuracy section's scenes lit by environments alone
    std::vector<std::string> scenes; // the accuracy section's scenes by name (none: every one)
    // The sections to run; none named on the command line runs every one.
    bool accuracy = false, overhead = false, skip = false, compute = false, renderer = false, soak = false,
         skinning = false;
};

// Run time against error: DIR/results.csv, results-linear.csv, results.json and images/ (scripts/plot-bench
// charts results.csv).
void runAccuracy(const Options& options);
// Facet against the raw APIs on the drawstress workload: DIR/overhead.csv and overhead.json.
void runOverhead(const Options& options);
// Dispatch overhead and automatic barriers against the raw APIs: DIR/compute.csv and compute.json.
void runCompute(const Options& options);
// What skipping unneeded work saves (culling, lean variants, unchanged data): DIR/skip.csv and skip.json.
void runSkip(const Options& options);
// SceneRenderer's cost per object beside the RHI's per draw: DIR/renderer.csv and renderer.json.
void runRenderer(const Options& options);
// A crowd of skinned characters animated, paused and unskinned: DIR/skinning.csv and skinning.json.
void runSkinning(const Options& options);
// Windowed frames with frames in flight, resizes and scene reloads; fails when live objects or memory grow:
// DIR/soak.csv. Needs a display (Xvfb).
void runSoak(const Options& options);

} // namespace facet::bench
