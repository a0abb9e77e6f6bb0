// facet-info: what each backend finds on this machine — device, API version, driver, sample counts, limits.
//   facet-info [--backend opengl|vulkan]
// A requested backend that cannot start is an error (exit 1); without --backend every built-in backend is
// listed and the exit status is 1 only when none starts.
#include "command_line.hpp"
#include "facet/facet.hpp"

#include <cstdio>
#include <optional>
#include <string>

namespace {

bool describe(facet::Backend backend) {
    facet::DeviceDesc desc;
    desc.backend = backend;
    desc.validation = false;
    desc.shaderCompiler.cacheDir.clear();
    try {
        facet::Device device = facet::Device::create(desc);
        const facet::Capabilities& c = device.capabilities();
        std::printf("%s\n  device:      %s\n  API:         %s %s\n  driver:      %s\n  timestamps:  %s\n"
                    "  fp16 shaders: %s\n",
                    facet::toString(backend), c.deviceName.c_str(), c.apiName.c_str(), c.apiVersion.c_str(),
                    c.driver.c_str(), c.timestamps ? "yes" : "no", c.shaderFloat16 ? "yes" : "no");
        std::printf("  formats:            sampled linear render blend storage  samples\n");
        for (facet::Format f : facet::kAllFormats) {
            const facet::FormatCapabilities& caps = c.format(f);
            std::string counts;
            for (uint32_t s : c.sampleCounts(f)) counts += (counts.empty() ? "" : ", ") + std::to_string(s);
            auto yes = [](bool b) { return b ? "yes" : "-"; };
            std::printf("    %-18s %-7s %-6s %-6s %-5s %-7s  %s\n", std::string(facet::toString(f)).c_str(),
                        yes(caps.sampled), yes(caps.linearFilter), yes(caps.renderTarget), yes(caps.blend),
                        yes(caps.storage), counts.empty() ? "-" : counts.c_str());
        }
        std::printf("  vertex step rate:   %s (up to %u)\n", c.vertexStepRate ? "yes" : "no",
                    c.maxVertexStepRate);
        const facet::Limits& l = c.limits;
        std::printf(
            "  limits:\n    max texture size %u, array layers %u, colour attachments %u, vertex attributes "
            "%u\n"
            "    uniform buffer range %llu, offset alignment %u, push constants %u bytes, anisotropy %.0f\n",
            l.maxTextureSize2D, l.maxTextureArrayLayers, l.maxColorAttachments, l.maxVertexAttributes,
            static_cast<unsigned long long>(l.maxUniformBufferRange), l.uniformBufferOffsetAlignment,
            l.maxPushConstantBytes, double(l.maxSamplerAnisotropy));
        std::printf(
            "    3D textures %u, cube maps %u, storage buffer range %llu, offset alignment %u\n"
            "    compute: workgroups %u x %u x %u, workgroup size %u x %u x %u, %u invocations, %u bytes "
            "shared\n",
            l.maxTextureSize3D, l.maxTextureSizeCube,
            static_cast<unsigned long long>(l.maxStorageBufferRange), l.storageBufferOffsetAlignment,
            l.maxComputeWorkGroupCount[0], l.maxComputeWorkGroupCount[1], l.maxComputeWorkGroupCount[2],
            l.maxComputeWorkGroupSize[0], l.maxComputeWorkGroupSize[1], l.maxComputeWorkGroupSize[2],
            l.maxComputeWorkGroupInvocations, l.maxComputeSharedMemoryBytes);
        std::printf(
            "  features: multi-draw indirect %s (up to %u draws), draw counts from buffers %s, indirect "
            "first instance %s, cube arrays %s, depth clamp %s, depth bias clamp %s\n",
            c.multiDrawIndirect ? "yes" : "no", l.maxDrawIndirectCount, c.drawIndirectCount ? "yes" : "no",
            c.indirectFirstInstance ? "yes" : "no", c.cubeArrays ? "yes" : "no", c.depthClamp ? "yes" : "no",
            c.depthBiasClamp ? "yes" : "no");
        return true;
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "%s: unavailable: %s\n", facet::toString(backend), e.what());
        return false;
    }
}

} // namespace

int main(int argc, char** argv) {
    try {
        std::optional<facet::Backend> only;
        facet::samples::CommandLine line("facet-info",
                                         "what each backend of this Facet finds: device, API "
                                         "version, driver, sample counts per format, key limits");
        line.value<std::optional<facet::Backend>>(
            "--backend", only, "opengl|vulkan", "describe this backend only; exit 1 when it cannot start",
            [](const std::string& v) -> std::optional<facet::Backend> { return facet::parseBackend(v); },
            "every backend built in");
        line.parse(argc, argv);
        if (only) return describe(*only) ? 0 : 1;
        bool any = false;
        for (facet::Backend b : facet::compiledBackends()) any = describe(b) || any;
        return any ? 0 : 1;
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-info: %s\n", e.what());
        return 2;
    }
}
