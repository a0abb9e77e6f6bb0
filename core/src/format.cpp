#include "facet/format.hpp"

#include "facet/error.hpp"

#include <array>

namespace facet {

const FormatInfo& formatInfo(Format format) {
    //                                   name            bytes ch depth stencil srgb  float  integer
    static const std::array<FormatInfo, kFormatCount> table = {{
        {"undefined", 0, 0, false, false, false, false, false},
        {"R8_UNORM", 1, 1, false, false, false, false, false},
        {"RG8_UNORM", 2, 2, false, false, false, false, false},
        {"RGBA8_UNORM", 4, 4, false, false, false, false, false},
        {"RGBA8_SRGB", 4, 4, false, false, true, false, false},
        {"BGRA8_UNORM", 4, 4, false, false, false, false, false},
        {"R32_FLOAT", 4, 1, false, false, false, true, false},
        {"RGBA16_FLOAT", 8, 4, false, false, false, true, false},
        {"RGBA32_FLOAT", 16, 4, false, false, false, true, false},
        {"D32_FLOAT", 4, 1, true, false, false, true, false},
        {"D24_UNORM_S8_UINT", 4, 2, true, true, false, false, false},
        {"R32_UINT", 4, 1, false, false, false, false, true},
        {"R16_FLOAT", 2, 1, false, false, false, true, false},
        {"RG16_FLOAT", 4, 2, false, false, false, true, false},
        {"RGBA16_UNORM", 8, 4, false, false, false, false, false},
        {"RGB10A2_UNORM", 4, 4, false, false, false, false, false},
        {"R11G11B10_FLOAT", 4, 3, false, false, false, true, false},
        {"RG32_UINT", 8, 2, false, false, false, false, true},
    }};
    const auto index = static_cast<size_t>(format);
    if (index >= table.size())
        fail(ErrorCode::InvalidArgument, "unknown texture format value " + std::to_string(index));
    return table[index];
}

} // namespace facet
