#include "gl_formats.hpp"

#include <array>

namespace facet::gl {

const GLFormat& glFormat(Format format) {
    static const std::array<GLFormat, kFormatCount> table = {{
        {GL_NONE, GL_NONE, GL_NONE},
        {GL_R8, GL_RED, GL_UNSIGNED_BYTE},
        {GL_RG8, GL_RG, GL_UNSIGNED_BYTE},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE},
        {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE},
        {GL_RGBA8, GL_BGRA, GL_UNSIGNED_BYTE},
        {GL_R32F, GL_RED, GL_FLOAT},
        {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT},
        {GL_RGBA32F, GL_RGBA, GL_FLOAT},
        {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT},
        {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8},
        {GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT},
        {GL_R16F, GL_RED, GL_HALF_FLOAT},
        {GL_RG16F, GL_RG, GL_HALF_FLOAT},
        {GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT},
        {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV},
        {GL_R11F_G11F_B10F, GL_RGB, GL_UNSIGNED_INT_10F_11F_11F_REV},
        {GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT},
    }};
    return table[static_cast<size_t>(format)];
}

GLenum glCompare(CompareOp op) {
    switch (op) {
    case CompareOp::Never:
        return GL_NEVER;
    case CompareOp::Less:
        return GL_LESS;
    case CompareOp::Equal:
        return GL_EQUAL;
    case CompareOp::LessOrEqual:
        return GL_LEQUAL;
    case CompareOp::Greater:
        return GL_GREATER;
    case CompareOp::NotEqual:
        return GL_NOTEQUAL;
    case CompareOp::GreaterOrEqual:
        return GL_GEQUAL;
    case CompareOp::Always:
        return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum glBlendFactor(BlendFactor factor) {
    switch (factor) {
    case BlendFactor::Zero:
        return GL_ZERO;
    case BlendFactor::One:
        return GL_ONE;
    case BlendFactor::SrcColor:
        return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor:
        return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor:
        return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor:
        return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha:
        return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
        return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha:
        return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha:
        return GL_ONE_MINUS_DST_ALPHA;
    }
    return GL_ONE;
}

GLenum glBlendOp(BlendOp op) {
    switch (op) {
    case BlendOp::Add:
        return GL_FUNC_ADD;
    case BlendOp::Subtract:
        return GL_FUNC_SUBTRACT;
    case BlendOp::ReverseSubtract:
        return GL_FUNC_REVERSE_SUBTRACT;
    case BlendOp::Min:
        return GL_MIN;
    case BlendOp::Max:
        return GL_MAX;
    }
    return GL_FUNC_ADD;
}

GLenum glWrap(WrapMode mode) {
    switch (mode) {
    case WrapMode::Repeat:
        return GL_REPEAT;
    case WrapMode::MirroredRepeat:
        return GL_MIRRORED_REPEAT;
    case WrapMode::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case WrapMode::ClampToBorder:
        return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

GLenum glStencilOp(StencilOp op) {
    switch (op) {
    case StencilOp::Keep:
        return GL_KEEP;
    case StencilOp::Zero:
        return GL_ZERO;
    case StencilOp::Replace:
        return GL_REPLACE;
    case StencilOp::IncrementClamp:
        return GL_INCR;
    case StencilOp::DecrementClamp:
        return GL_DECR;
    case StencilOp::Invert:
        return GL_INVERT;
    case StencilOp::IncrementWrap:
        return GL_INCR_WRAP;
    case StencilOp::DecrementWrap:
        return GL_DECR_WRAP;
    }
    return GL_KEEP;
}

GLenum glMinFilter(Filter filter, MipFilter mip) {
    const bool linear = filter == Filter::Linear;
    switch (mip) {
    case MipFilter::None:
        return linear ? GL_LINEAR : GL_NEAREST;
    case MipFilter::Nearest:
        return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::Linear:
        return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLenum glTopology(PrimitiveTopology topology) {
    switch (topology) {
    case PrimitiveTopology::TriangleList:
        return GL_TRIANGLES;
    case PrimitiveTopology::TriangleStrip:
        return GL_TRIANGLE_STRIP;
    case PrimitiveTopology::LineList:
        return GL_LINES;
    case PrimitiveTopology::LineStrip:
        return GL_LINE_STRIP;
    case PrimitiveTopology::PointList:
        return GL_POINTS;
    }
    return GL_TRIANGLES;
}

GLVertexFormat glVertexFormat(VertexFormat format) {
    switch (format) {
    case VertexFormat::Float:
        return {1, GL_FLOAT, GL_FALSE, false};
    case VertexFormat::Float2:
        return {2, GL_FLOAT, GL_FALSE, false};
    case VertexFormat::Float3:
        return {3, GL_FLOAT, GL_FALSE, false};
    case VertexFormat::Float4:
        return {4, GL_FLOAT, GL_FALSE, false};
    case VertexFormat::Half2:
        return {2, GL_HALF_FLOAT, GL_FALSE, false};
    case VertexFormat::Half4:
        return {4, GL_HALF_FLOAT, GL_FALSE, false};
    case VertexFormat::UByte4:
        return {4, GL_UNSIGNED_BYTE, GL_FALSE, true};
    case VertexFormat::UByte4Norm:
        return {4, GL_UNSIGNED_BYTE, GL_TRUE, false};
    case VertexFormat::Byte4Norm:
        return {4, GL_BYTE, GL_TRUE, false};
    case VertexFormat::UShort2:
        return {2, GL_UNSIGNED_SHORT, GL_FALSE, true};
    case VertexFormat::UShort2Norm:
        return {2, GL_UNSIGNED_SHORT, GL_TRUE, false};
    case VertexFormat::Short2Norm:
        return {2, GL_SHORT, GL_TRUE, false};
    case VertexFormat::UShort4Norm:
        return {4, GL_UNSIGNED_SHORT, GL_TRUE, false};
    case VertexFormat::UInt:
        return {1, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::UInt2:
        return {2, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::UInt4:
        return {4, GL_UNSIGNED_INT, GL_FALSE, true};
    case VertexFormat::Int:
        return {1, GL_INT, GL_FALSE, true};
    case VertexFormat::Int4:
        return {4, GL_INT, GL_FALSE, true};
    }
    return {4, GL_FLOAT, GL_FALSE, false};
}

} // namespace facet::gl
