#include "facet/descriptions.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <array>
#include <bit>

namespace facet {

uint32_t fullMipCount(uint32_t width, uint32_t height, uint32_t depth) {
    return static_cast<uint32_t>(std::bit_width(std::max({width, height, depth, 1u})));
}

const char* toString(TextureType type) {
    switch (type) {
    case TextureType::Texture2D:
        return "Texture2D";
    case TextureType::Texture2DArray:
        return "Texture2DArray";
    case TextureType::Cube:
        return "Cube";
    case TextureType::CubeArray:
        return "CubeArray";
    case TextureType::Texture3D:
        return "Texture3D";
    }
    return "?";
}

const VertexFormatInfo& vertexFormatInfo(VertexFormat format) {
    using K = VertexFormatInfo::Kind;
    static const std::array<VertexFormatInfo, 18> table = {{
        {"Float", 1, 4, K::Float},
        {"Float2", 2, 8, K::Float},
        {"Float3", 3, 12, K::Float},
        {"Float4", 4, 16, K::Float},
        {"Half2", 2, 4, K::Float},
        {"Half4", 4, 8, K::Float},
        {"UByte4", 4, 4, K::UInt},
        {"UByte4Norm", 4, 4, K::Float},
        {"Byte4Norm", 4, 4, K::Float},
        {"UShort2", 2, 4, K::UInt},
        {"UShort2Norm", 2, 4, K::Float},
        {"Short2Norm", 2, 4, K::Float},
        {"UShort4Norm", 4, 8, K::Float},
        {"UInt", 1, 4, K::UInt},
        {"UInt2", 2, 8, K::UInt},
        {"UInt4", 4, 16, K::UInt},
        {"Int", 1, 4, K::Int},
        {"Int4", 4, 16, K::Int},
    }};
    const auto index = static_cast<size_t>(format);
    if (index >= table.size())
        fail(ErrorCode::InvalidArgument, "unknown vertex format value " + std::to_string(index));
    return table[index];
}

BlendState BlendState::alpha() {
    BlendState s;
    s.enable = true;
    s.srcColor = BlendFactor::SrcAlpha;
    s.dstColor = BlendFactor::OneMinusSrcAlpha;
    s.srcAlpha = BlendFactor::One;
    s.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    return s;
}

BlendState BlendState::additive() {
    BlendState s;
    s.enable = true;
    s.srcColor = s.dstColor = s.srcAlpha = s.dstAlpha = BlendFactor::One;
    return s;
}

} // namespace facet
