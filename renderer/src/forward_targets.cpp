#include "forward_targets.hpp"

#include "facet/error.hpp"

namespace facet::renderer::detail {

bool ForwardTargets::ensure(Device& device, uint32_t w, uint32_t h, uint32_t msaa, Format format,
                            bool linear) {
    if (w == width && h == height && msaa == samples && format == hdrFormat && linear == linearOutput)
        return false;
    if (format != Format::RGBA16_FLOAT && format != Format::RGBA32_FLOAT)
        fail(ErrorCode::InvalidArgument,
             "the HDR target must be RGBA16_FLOAT or RGBA32_FLOAT, not " + std::string(toString(format)));
    const Capabilities& caps = device.capabilities();
    if (!caps.supportsSampleCount(format, msaa) || !caps.supportsSampleCount(kDepthFormat, msaa)) {
        std::string list;
        for (uint32_t s : caps.sampleCounts(format))
            if (caps.supportsSampleCount(kDepthFormat, s))
                list += (list.empty() ? "" : ", ") + std::to_string(s);
        fail(ErrorCode::Unsupported,
             "MSAA " + std::to_string(msaa) + "x is not supported by this device; supported: " + list);
    }
    width = w, height = h, samples = msaa, hdrFormat = format, linearOutput = linear;
    const TextureUsage target = TextureUsage::RenderTarget | TextureUsage::TransferSrc;
    hdr = linear && msaa == 1
              ? Texture()
              : device.createTexture({.format = format,
                                      .width = w,
                                      .height = h,
                                      .samples = msaa,
                                      .usage = msaa > 1 ? target : target | TextureUsage::Sampled,
                                      .name = "hdr colour"});
    depth = device.createTexture({.format = kDepthFormat,
                                  .width = w,
                                  .height = h,
                                  .samples = msaa,
                                  .usage = TextureUsage::RenderTarget,
                                  .name = "depth"});
    hdrResolved = msaa > 1 && !linear ? device.createTexture({.format = format,
                                                              .width = w,
                                                              .height = h,
                                                              .usage = target | TextureUsage::Sampled,
                                                              .name = "hdr resolved"})
                                      : Texture();
    return true;
}

} // namespace facet::renderer::detail
