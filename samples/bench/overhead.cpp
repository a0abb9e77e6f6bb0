// The RHI-overhead section of facet-bench: the drawstress workload through Facet and through the same work
// written directly against each API, in this one process, so that the ratio compares like with like.
#include "bench_options.hpp"
#include "drawstress.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

namespace facet::bench {

void runOverhead(const Options& o) {
    struct Case {
        uint32_t draws;
        bool noFragments; // isolates the CPU and driver cost per draw
    };
    std::vector<Case> cases =
        o.quick
            ? std::vector<Case>{{1000, false}}
            : std::vector<Case>{{1000, false}, {10000, false}, {50000, false}, {1000, true}, {10000, true}};
    if (!o.objects.empty()) {
        cases.clear();
        for (uint32_t draws : o.objects)
            for (bool noFragments : {false, true})
                if (noFragments || !o.noFragmentsOnly) cases.push_back({draws, noFragments});
    }
    // The workload's own counts (30 + 300) in a full run; the quick run only proves the tool works.
    const uint32_t warmup = o.quick ? 3 : 30, measured = o.quick ? 5 : 300;
    ShaderCompiler compiler;
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "overhead.csv");
    csv << "backend,draws,nofrag,variant,facet_ms,raw_ms,ratio\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const Case& c : cases) {
        const DrawstressWorkload workload = makeDrawstress(c.draws, c.noFragments);
        std::vector<ShaderDefine> defines;
        if (c.noFragments) defines.push_back({"NO_FRAGMENTS"});
        for (Backend backend : o.backends) {
            const std::filesystem::path source = executableDir() / "shaders" / "drawstress.glsl";
            // Each way the raw API can feed a draw its data, with the shader variant it needs.
            struct Baseline {
                std::string name;
                std::function<DrawstressResult()> run;
            };
            std::vector<Baseline> baselines;
            if (backend == Backend::OpenGL) {
                for (const RawGlPerDraw variant : {RawGlPerDraw::Uniform, RawGlPerDraw::BufferRange}) {
                    std::vector<ShaderDefine> variantDefines = defines;
                    if (variant == RawGlPerDraw::BufferRange) variantDefines.push_back({"PER_DRAW_BLOCK"});
                    const CompiledShader shader =
                        compiler.compile(source, variantDefines, ShaderTarget::OpenGL);
                    baselines.push_back({toString(variant), [&workload, warmup, measured, shader, variant] {
                                             return runDrawstressRawGl(workload, warmup, measured, shader,
                                                                       variant);
                                         }});
                }
            } else {
                const CompiledShader shader = compiler.compile(source, defines, ShaderTarget::Vulkan);
                baselines.push_back({"vk-push-constants", [&workload, warmup, measured, shader] {
                                         return runDrawstressRawVulkan(workload, warmup, measured, shader);
                                     }});
            }
            auto runFacet = [&] {
                return runDrawstressFacet(backend, workload, warmup, measured, executableDir() / "shaders");
            };
            // Facet, each baseline, each baseline again in reverse, Facet: a drift of the shared machine over
            // the runs falls on every side alike. The figures are the means of each side's two medians (and
            // spreads). The first run of a case was measured slower whichever side took it, so an untimed one
            // comes before.
            runDrawstressFacet(backend, workload, warmup, measured / 10, executableDir() / "shaders");
            DrawstressResult facet = runFacet();
            std::vector<DrawstressResult> raw, raw2(baselines.size());
            for (const Baseline& b : baselines) raw.push_back(b.run());
            for (size_t i = baselines.size(); i-- > 0;) raw2[i] = baselines[i].run();
            const DrawstressResult facet2 = runFacet();
            auto combine = [](FrameTimes& a, const FrameTimes& b) {
                a = {(a.median + b.median) / 2, (a.p10 + b.p10) / 2, (a.p90 + b.p90) / 2};
            };
            const double facetFirst = facet.times.median, facetSecond = facet2.times.median;
            combine(facet.times, facet2.times);
            double fastest = 0;
            std::string fastestName;
            for (size_t i = 0; i < baselines.size(); ++i) {
                const double rawFirst = raw[i].times.median, rawSecond = raw2[i].times.median;
                combine(raw[i].times, raw2[i].times);
                // A baseline that drew something else would make the ratio meaningless.
                const double mismatch = imageMismatch(facet.image, raw[i].image);
                if (mismatch > 1e-3)
                    fail(ErrorCode::DeviceFailure,
                         "drawstress: Facet and raw " + baselines[i].name + " drew different images (" +
                             std::to_string(mismatch * 100) + "% of the pixels differ)");
                const double ratio = facet.times.median / raw[i].times.median;
                if (fastestName.empty() || raw[i].times.median < fastest)
                    fastest = raw[i].times.median, fastestName = baselines[i].name;
                std::printf(
                    "facet-bench: drawstress %6u draws%s  %-6s  facet %8.2f ms  raw %-18s %8.2f ms  ratio "
                    "%.3f  (images differ at %.3f%% of pixels)\n",
                    c.draws, c.noFragments ? " nofrag" : "       ", toString(backend), facet.times.median,
                    baselines[i].name.c_str(), raw[i].times.median, ratio, mismatch * 100);
                char line[200];
                std::snprintf(line, sizeof line, "%s,%u,%d,%s,%.3f,%.3f,%.3f\n", toString(backend), c.draws,
                              int(c.noFragments), baselines[i].name.c_str(), facet.times.median,
                              raw[i].times.median, ratio);
                csv << line;
                rows.push_back({{"backend", toString(backend)},
                                {"draws", c.draws},
                                {"nofrag", c.noFragments},
                                {"variant", baselines[i].name},
                                {"warmup_frames", warmup},
                                {"frames", measured},
                                {"facet_ms", facet.times.median},
                                {"facet_p10", facet.times.p10},
                                {"facet_p90", facet.times.p90},
                                {"raw_ms", raw[i].times.median},
                                {"raw_p10", raw[i].times.p10},
                                {"raw_p90", raw[i].times.p90},
                                {"ratio", ratio},
                                {"facet_first_run_ms", facetFirst},
                                {"facet_second_run_ms", facetSecond},
                                {"raw_first_run_ms", rawFirst},
                                {"raw_second_run_ms", rawSecond},
                                {"image_mismatch", mismatch}});
            }
            std::printf("facet-bench: drawstress %6u draws%s  %-6s  facet / fastest raw (%s): %.3f\n",
                        c.draws, c.noFragments ? " nofrag" : "       ", toString(backend),
                        fastestName.c_str(), facet.times.median / fastest);
        }
    }
    std::ofstream(o.out / "overhead.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/overhead.csv and overhead.json\n", o.out.c_str());
}

} // namespace facet::bench
