// facet-bench: run time against error, the RHI's overhead against the raw APIs, and (with --skip) what
// skipping unneeded work saves. docs/benchmarks.md describes every section and holds a full run.
// `facet-bench --help` lists the options.
#include "bench_options.hpp"
#include "command_line.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    using namespace facet;
    try {
        bench::Options o;
        samples::CommandLine line("facet-bench",
                                  "run time against error, the RHI's overhead against the raw "
                                  "APIs, and what skipping unneeded work saves (docs/benchmarks.md)");
        line.flag("--quick", o.quick, "small sizes and few frames (the tests' run)");
        line.value<std::filesystem::path>(
            "--out", o.out, "DIR", "where the tables, charts and pictures go",
            [](const std::string& v) { return std::filesystem::path(v); }, o.out.string());
        line.value<std::vector<Backend>>(
            "--backend", o.backends, "opengl|vulkan", "one backend only",
            [](const std::string& v) { return std::vector<Backend>{parseBackend(v)}; }, "both");
        line.value<std::filesystem::path>(
            "--assets", o.assets, "DIR", "the shared glTF models",
            [](const std::string& v) { return std::filesystem::path(v); }, "none: the generated scenes only");
        line.flag("--accuracy", o.accuracy, "run time against error, against the CPU reference");
        line.flag("--overhead", o.overhead, "Facet against raw OpenGL and raw Vulkan on draws");
        line.flag("--compute", o.compute, "dispatches and dispatch-to-draw chains against the raw APIs");
        line.flag("--renderer", o.renderer, "the renderer's cost per object beside the RHI's per draw");
        line.flag("--skinning", o.skinning, "a crowd of skinned characters animated, paused and unskinned");
        line.flag("--skip", o.skip, "what skipping unneeded work saves (not run by default)");
        line.flag("--soak", o.soak, "windowed frames for leaks; needs a display (not run by default)");
        line.app()
            .add_option_function<std::vector<std::string>>(
                "--objects",
                [&o](const std::vector<std::string>& counts) {
                    for (const std::string& c : counts)
                        o.objects.push_back(samples::parseCount("--objects", c));
                },
                "object, draw or character counts of the renderer, overhead and skinning sections "
                "(repeatable)")
            ->type_name("N")
            ->allow_extra_args(false);
        line.flag("--nofrag", o.noFragmentsOnly, "the renderer and overhead cases without fragments only");
        bool litOnly = false;
        line.flag("--lit-only", litOnly, "the accuracy section's scenes lit by environments only");
        line.app()
            .add_option("--scene", o.scenes, "the accuracy section's scene NAME only (repeatable)")
            ->type_name("NAME")
            ->allow_extra_args(false);
        line.parse(argc, argv);
        if (litOnly) o.accuracy = o.litOnly = true;
        if (!o.scenes.empty()) o.accuracy = true;
        // No section named: the accuracy, overhead, compute, renderer and skinning sections; --skip and
        // --soak run only when asked for.
        if (!o.accuracy && !o.overhead && !o.skip && !o.compute && !o.renderer && !o.skinning && !o.soak)
            o.accuracy = o.overhead = o.compute = o.renderer = o.skinning = true;
        if (o.accuracy) bench::runAccuracy(o);
        if (o.overhead) bench::runOverhead(o);
        if (o.compute) bench::runCompute(o);
        if (o.skip) bench::runSkip(o);
        if (o.renderer) bench::runRenderer(o);
        if (o.skinning) bench::runSkinning(o);
        if (o.soak) bench::runSoak(o);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "facet-bench: %s\n", e.what());
        return 1;
    }
}
