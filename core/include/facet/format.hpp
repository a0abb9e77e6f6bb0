// Texture formats and the facts about them that both backends and users need.
#pragma once

#include <cstddef>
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
    R32_UINT, // unsigned integers: storage images and their atomics, integer colour targets; not filterable
    R16_FLOAT,
    RG16_FLOAT,
    RGBA16_UNORM,
    RGB10A2_UNORM,   // 10 bits each of red, green, blue in the low 30 bits, 2 of alpha above
    R11G11B10_FLOAT, // unsigned 11-, 11- and 10-bit floats (red in the low bits), no alpha: HDR colour
    RG32_UINT,       // e.g. object and primitive IDs
};
inline constexpr size_t kFormatCount = static_cast<size_t>(Format::RG32_UINT) + 1; // Undefined included

inline constexpr Format kAllFormats[] = {
    Format::R8_UNORM,    Format::RG8_UNORM,         Format::RGBA8_UNORM,   Format::RGBA8_SRGB,
    Format::BGRA8_UNORM, Format::R32_FLOAT,         Format::RGBA16_FLOAT,  Format::RGBA32_FLOAT,
    Format::D32_FLOAT,   Format::D24_UNORM_S8_UINT, Format::R32_UINT,      Format::R16_FLOAT,
    Format::RG16_FLOAT,  Format::RGBA16_UNORM,      Format::RGB10A2_UNORM, Format::R11G11B10_FLOAT,
    Format::RG32_UINT,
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
