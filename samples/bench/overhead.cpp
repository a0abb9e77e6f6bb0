// The RHI-overhead section of facet-bench: the drawstress workload through Facet and through the same work
// written directly against each API, in this one process, so that the ratio compares like with like.
#include "bench_options.hpp"
#include "drawstress.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace facet::bench {

void runOverhead(const Options& o) {
    struct Case {
        uint32_t draws;
        bool noFragments; // isolates the CPU and driver cost per draw
    };
    const std::vector<Case> cases =
        o.quick ? std::vector<Case>{{1000, false}}
                : std::vector<Case>{{1000, false}, {10000, false}, {50000, false}, {10000, true}};
    // The workload's own counts (30 + 300) in a full run; the quick run only proves the tool works.
    const uint32_t warmup = o.quick ? 3 : 30, measured = o.quick ? 5 : 300;
    ShaderCompiler compiler;
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "overhead.csv");
    csv << "backend,draws,facet_ms,raw_ms,ratio\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const Case& c : cases) {
        const DrawstressWorkload workload = makeDrawstress(c.draws, c.noFragments);
        const std::vector<ShaderDefine> defines =
            c.noFragments ? std::vector<ShaderDefine>{{"NO_FRAGMENTS"}} : std::vector<ShaderDefine>{};
        for (Backend backend : o.backends) {
            const std::filesystem::path source = samples::shaderDir() / "drawstress.glsl";
            const CompiledShader shader = compiler.compile(
                source, defines, backend == Backend::OpenGL ? ShaderTarget::OpenGL : ShaderTarget::Vulkan);
            auto runFacet = [&] {
                return runDrawstressFacet(backend, workload, warmup, measured, samples::shaderDir());
            };
            auto runRaw = [&] {
                return backend == Backend::OpenGL
                           ? runDrawstressRawGl(workload, warmup, measured, shader)
                           : runDrawstressRawVulkan(workload, warmup, measured, shader);
            };
            // Facet, raw, raw, Facet: a drift of the shared machine over the four runs falls on both sides
            // alike. The figures are the means of each side's two medians (and spreads). The first run of a
            // case was measured slower whichever side took it, so an untimed one comes before.
            runDrawstressFacet(backend, workload, warmup, measured / 10, samples::shaderDir());
            DrawstressResult facet = runFacet();
            DrawstressResult raw = runRaw();
            const DrawstressResult raw2 = runRaw(), facet2 = runFacet();
            auto combine = [](FrameTimes& a, const FrameTimes& b) {
                a = {(a.median + b.median) / 2, (a.p10 + b.p10) / 2, (a.p90 + b.p90) / 2};
            };
            const double facetFirst = facet.times.median, facetSecond = facet2.times.median,
                         rawFirst = raw.times.median, rawSecond = raw2.times.median;
            combine(facet.times, facet2.times);
            combine(raw.times, raw2.times);
            // A baseline that drew something else would make the ratio meaningless.
            const double mismatch = imageMismatch(facet.image, raw.image);
            if (mismatch > 1e-3)
                fail(ErrorCode::DeviceFailure, std::string("drawstress: Facet and raw ") + toString(backend) +
                                                   " drew different images (" +
                                                   std::to_string(mismatch * 100) +
                                                   "% of the pixels differ)");
            const double ratio = facet.times.median / raw.times.median;
            std::printf(
                "facet-bench: drawstress %6u draws%s  %-6s  facet %8.2f ms  raw %8.2f ms  ratio %.3f  "
                "(images differ at %.3f%% of pixels)\n",
                c.draws, c.noFragments ? " nofrag" : "       ", toString(backend), facet.times.median,
                raw.times.median, ratio, mismatch * 100);
            if (!c.noFragments) {
                char line[160];
                std::snprintf(line, sizeof line, "%s,%u,%.3f,%.3f,%.3f\n", toString(backend), c.draws,
                              facet.times.median, raw.times.median, ratio);
                csv << line;
            }
            rows.push_back({{"backend", toString(backend)},
                            {"draws", c.draws},
                            {"nofrag", c.noFragments},
                            {"warmup_frames", warmup},
                            {"frames", measured},
                            {"facet_ms", facet.times.median},
                            {"facet_p10", facet.times.p10},
                            {"facet_p90", facet.times.p90},
                            {"raw_ms", raw.times.median},
                            {"raw_p10", raw.times.p10},
                            {"raw_p90", raw.times.p90},
                            {"ratio", ratio},
                            {"facet_first_run_ms", facetFirst},
                            {"facet_second_run_ms", facetSecond},
                            {"raw_first_run_ms", rawFirst},
                            {"raw_second_run_ms", rawSecond},
                            {"image_mismatch", mismatch}});
        }
    }
    std::ofstream(o.out / "overhead.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/overhead.csv and overhead.json\n", o.out.c_str());
}

} // namespace facet::bench
