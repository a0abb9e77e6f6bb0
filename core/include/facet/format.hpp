// Texture formats and the facts about them that both backends and users need.
#pragma once

#include <cstdint>
#include <string_view>

namespace facet {

enum class Format : uint8_t {
    Undefined,
    R8_UNORM,
    RG8_UNORM,
    RGBA8_UNORM,
    RGBA8_SRGB,
    BGRA8_UNORM,
    R32_FLOAT,
    RGBA16_FLOAT,
    RGBA32_FLOAT,
    D32_FLOAT,
    D24_UNORM_S8_UINT,
    R32_UINT, // unsigned integers: storage images and their atomics; not filterable
};

inline constexpr Format kAllFormats[] = {
    Format::R8_UNORM,    Format::RG8_UNORM,         Format::RGBA8_UNORM,  Format::RGBA8_SRGB,
    Format::BGRA8_UNORM, Format::R32_FLOAT,         Format::RGBA16_FLOAT, Format::RGBA32_FLOAT,
    Format::D32_FLOAT,   Format::D24_UNORM_S8_UINT, Format::R32_UINT,
};

struct FormatInfo {
    std::string_view name;
    uint32_t bytesPerTexel;
    uint32_t channels;
    bool isDepth;
    bool hasStencil;
    bool isSrgb;
    bool isFloat;
    bool isInteger; // read in shaders as uint/int, not normalised
};

const FormatInfo& formatInfo(Format format);
inline std::string_view toString(Format format) {
    return formatInfo(format).name;
}
inline bool isDepthFormat(Format format) {
    return formatInfo(format).isDepth;
}
inline bool isColorFormat(Format format) {
    return format != Format::Undefined && !isDepthFormat(format);
}

} // namespace facet
