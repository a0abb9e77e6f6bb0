// facet-bench: run time against error, the RHI's overhead against the raw APIs, and (with --skip) what
// skipping unneeded work saves. docs/benchmarks.md describes every section and holds a full run.
//   facet-bench [--quick] [--out DIR] [--backend opengl|vulkan] [--assets DIR] [--accuracy] [--overhead]
//   [--skip] [--compute] [--renderer] [--skinning] [--soak] [--objects N]... [--nofrag] [--lit-only]
//   [--scene NAME]...
#include "bench_options.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    using namespace facet;
    try {
        bench::Options o;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) fail(ErrorCode::InvalidArgument, arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--quick")
                o.quick = true;
            else if (arg == "--out")
                o.out = value();
            else if (arg == "--backend")
                o.backends = {parseBackend(value())};
            else if (arg == "--assets")
                o.assets = value();
            else if (arg == "--accuracy")
                o.accuracy = true;
            else if (arg == "--overhead")
                o.overhead = true;
            else if (arg == "--skip")
                o.skip = true;
            else if (arg == "--compute")
                o.compute = true;
            else if (arg == "--renderer")
                o.renderer = true;
            else if (arg == "--skinning")
                o.skinning = true;
            else if (arg == "--soak")
                o.soak = true;
            else if (arg == "--objects")
                o.objects.push_back(samples::parseCount(arg, value()));
            else if (arg == "--nofrag")
                o.noFragmentsOnly = true;
            else if (arg == "--lit-only")
                o.accuracy = o.litOnly = true;
            else if (arg == "--scene")
                o.accuracy = true, o.scenes.push_back(value());
            else
                fail(ErrorCode::InvalidArgument,
                     "unknown option '" + arg +
                         "' (facet-bench [--quick] [--out DIR] [--backend NAME] [--assets DIR] [--accuracy] "
                         "[--overhead] [--skip] [--compute] [--renderer] [--skinning] [--soak] [--objects "
                         "N]... "
                         "[--nofrag] [--lit-only] [--scene NAME]...)");
        }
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
