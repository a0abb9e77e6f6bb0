// The compute section of facet-bench (--compute): dispatch overhead and the cost of automatic barriers on a
// dispatch -> draw chain, Facet against raw OpenGL and raw Vulkan in one run.
#include "compute_bench.hpp"

#include "bench_options.hpp"
#include "drawstress.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace facet::bench {

ComputeResult runComputeFacet(Backend backend, const ComputeWorkload& w, uint32_t warmup, uint32_t frames,
                              const std::filesystem::path& shaderDir) {
    DeviceDesc desc;
    desc.backend = backend;
    desc.validation = false; // timed like the raw baselines, which have none
    Device device = Device::create(desc);
    CommandList commands = device.createCommandList("compute bench");
    ComputeResult result;
    FrameClock clock(warmup, frames);
    if (w.kind == ComputeWorkload::Kind::Dispatch) {
        const Shader shader = device.loadShader(shaderDir / "bench_dispatch.glsl");
        const ComputePipeline pipeline = device.createComputePipeline({&shader, "empty dispatch"});
        while (clock.nextFrame()) {
            commands.reset();
            commands.bindComputePipeline(pipeline);
            for (uint32_t i = 0; i < w.count; ++i) commands.dispatch(1);
            device.submit(commands);
        }
        commands.reset(); // waits for the last frame
        result.times = clock.times();
        return result;
    }
    const Shader compute = device.loadShader(shaderDir / "bench_chain.glsl");
    const Shader draw = device.loadShader(shaderDir / "bench_chain_draw.glsl");
    const ComputePipeline write = device.createComputePipeline({&compute, "chain: write a quad"});
    GraphicsPipelineDesc drawDesc;
    drawDesc.shader = &draw;
    drawDesc.vertexLayout = {{{8, false}}, {{0, 0, VertexFormat::Float2, 0}}};
    drawDesc.colorFormats = {Format::RGBA8_UNORM};
    drawDesc.name = "chain: draw the quad";
    const GraphicsPipeline drawPipeline = device.createGraphicsPipeline(drawDesc);
    std::vector<Buffer> quads;
    for (uint32_t k = 0; k < w.count; ++k)
        quads.push_back(device.createBuffer({48, BufferUsage::Storage | BufferUsage::Vertex, "chain quad"}));
    const uint32_t size = ComputeWorkload::kChainTarget;
    Texture target = device.createTexture({.width = size,
                                           .height = size,
                                           .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                           .name = "chain target"});
    while (clock.nextFrame()) {
        commands.reset();
        for (uint32_t k = 0; k < w.count; ++k) {
            commands.bindComputePipeline(write);
            commands.bindStorageBuffer("quad", quads[k]);
            commands.pushConstants(k);
            commands.dispatch(1);
            RenderPassDesc pass;
            pass.colors.push_back({.texture = &target,
                                   .load = k == 0 ? LoadOp::Clear : LoadOp::Load,
                                   .clearColor = {0, 0, 0, 1}});
            commands.beginRenderPass(pass);
            commands.bindPipeline(drawPipeline);
            commands.bindVertexBuffer(0, quads[k]);
            commands.draw(6);
            commands.endRenderPass();
        }
        device.submit(commands);
        result.barriers = commands.stats().barriers;
    }
    result.times = clock.times();
    const TextureData image = target.read();
    result.image.resize(image.bytes.size());
    std::memcpy(result.image.data(), image.bytes.data(), image.bytes.size());
    return result;
}

void runCompute(const Options& o) {
    using Kind = ComputeWorkload::Kind;
    const std::vector<ComputeWorkload> cases =
        o.quick ? std::vector<ComputeWorkload>{{Kind::Dispatch, 200}, {Kind::Chain, 8}}
                : std::vector<ComputeWorkload>{
                      {Kind::Dispatch, 1000}, {Kind::Dispatch, 5000}, {Kind::Chain, 16}, {Kind::Chain, 64}};
    // Fewer frames than drawstress's 300: 5000 dispatches take a quarter of a second a frame here.
    const uint32_t warmup = o.quick ? 3 : 10, measured = o.quick ? 5 : 100;
    ShaderCompiler compiler;
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out / "compute.csv");
    csv << "case,backend,count,facet_ms,raw_ms,ratio,facet_per_second,raw_per_second,facet_barriers\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const ComputeWorkload& c : cases) {
        const char* name = c.kind == Kind::Dispatch ? "dispatch" : "chain";
        for (Backend backend : o.backends) {
            const ShaderTarget target =
                backend == Backend::OpenGL ? ShaderTarget::OpenGL : ShaderTarget::Vulkan;
            std::vector<CompiledShader> shaders;
            if (c.kind == Kind::Dispatch) {
                shaders.push_back(
                    compiler.compile(executableDir() / "shaders" / "bench_dispatch.glsl", {}, target));
            } else {
                shaders.push_back(
                    compiler.compile(executableDir() / "shaders" / "bench_chain.glsl", {}, target));
                shaders.push_back(
                    compiler.compile(executableDir() / "shaders" / "bench_chain_draw.glsl", {}, target));
            }
            auto runFacet = [&] {
                return runComputeFacet(backend, c, warmup, measured, executableDir() / "shaders");
            };
            auto runRaw = [&] {
                return backend == Backend::OpenGL ? runComputeRawGl(c, warmup, measured, shaders)
                                                  : runComputeRawVulkan(c, warmup, measured, shaders);
            };
            // As the drawstress overhead: an untimed run, then Facet, raw, raw, Facet; the means of each
            // side's two medians.
            runComputeFacet(backend, c, warmup, measured / 10, executableDir() / "shaders");
            ComputeResult facet = runFacet();
            ComputeResult raw = runRaw();
            const ComputeResult raw2 = runRaw(), facet2 = runFacet();
            const double facetFirst = facet.times.median, rawFirst = raw.times.median;
            facet.times.median = (facetFirst + facet2.times.median) / 2;
            raw.times.median = (rawFirst + raw2.times.median) / 2;
            const double mismatch = facet.image.empty() ? 0.0 : imageMismatch(facet.image, raw.image);
            if (mismatch > 1e-3)
                fail(ErrorCode::DeviceFailure, std::string("compute bench: Facet and raw ") +
                                                   toString(backend) + " drew different chain images (" +
                                                   std::to_string(mismatch * 100) +
                                                   "% of the pixels differ)");
            const double ratio = facet.times.median / raw.times.median;
            const double facetRate = c.count / (facet.times.median / 1000),
                         rawRate = c.count / (raw.times.median / 1000);
            std::printf("facet-bench: compute %-8s %6u  %-6s  facet %8.3f ms  raw %8.3f ms  ratio %.3f  "
                        "(%.0f vs %.0f per second, %u Facet barriers a frame)\n",
                        name, c.count, toString(backend), facet.times.median, raw.times.median, ratio,
                        facetRate, rawRate, facet.barriers);
            char line[200];
            std::snprintf(line, sizeof line, "%s,%s,%u,%.4f,%.4f,%.3f,%.0f,%.0f,%u\n", name,
                          toString(backend), c.count, facet.times.median, raw.times.median, ratio, facetRate,
                          rawRate, facet.barriers);
            csv << line;
            rows.push_back({{"case", name},
                            {"backend", toString(backend)},
                            {"count", c.count},
                            {"warmup_frames", warmup},
                            {"frames", measured},
                            {"facet_ms", facet.times.median},
                            {"raw_ms", raw.times.median},
                            {"facet_first_run_ms", facetFirst},
                            {"facet_second_run_ms", facet2.times.median},
                            {"raw_first_run_ms", rawFirst},
                            {"raw_second_run_ms", raw2.times.median},
                            {"ratio", ratio},
                            {"facet_barriers", facet.barriers},
                            {"image_mismatch", mismatch}});
        }
    }
    std::ofstream(o.out / "compute.json") << rows.dump(2) << "\n";
    std::printf("facet-bench: wrote %s/compute.csv and compute.json\n", o.out.c_str());
}

} // namespace facet::bench
