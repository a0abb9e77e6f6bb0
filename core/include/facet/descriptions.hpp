// Plain descriptions of GPU objects. A value-initialised description means "the defaults".
#pragma once

#include "facet/format.hpp"
#include "facet/limits.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace facet {

enum class BufferUsage : uint32_t {
    None = 0,
    Vertex = 1u << 0,
    Index = 1u << 1,
    Uniform = 1u << 2,
    Storage = 1u << 3,
    TransferSrc = 1u << 4, // the transfer usages state intent: every buffer can be uploaded, read and copied
    TransferDst = 1u << 5,
    Indirect = 1u << 6, // arguments of drawIndirect / dispatchIndirect, and their counts
};
constexpr BufferUsage operator|(BufferUsage a, BufferUsage b) {
    return static_cast<BufferUsage>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
constexpr bool hasAny(BufferUsage set, BufferUsage bits) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(bits)) != 0;
}

struct BufferDesc {
    uint64_t size = 0;
    BufferUsage usage = BufferUsage::None;
    std::string name;
};

// Cube maps hold their faces as layers in the order +X, -X, +Y, -Y, +Z, -Z (a cube array: 6 per cube); a 3D
// texture has `depth` slices, addressed where other types take a layer.
enum class TextureType : uint8_t { Texture2D, Texture2DArray, Cube, CubeArray, Texture3D };
const char* toString(TextureType type);
inline constexpr uint32_t kCubeFaces = 6;

enum class TextureUsage : uint32_t {
    None = 0,
    Sampled = 1u << 0,
    RenderTarget = 1u << 1, // colour or depth attachment, by format
    TransferSrc = 1u << 2,  // as for buffers: every texture can be uploaded, read and copied
    TransferDst = 1u << 3,
    Storage = 1u << 4, // read and written by shaders as an image (bindStorageTexture)
};
constexpr TextureUsage operator|(TextureUsage a, TextureUsage b) {
    return static_cast<TextureUsage>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
constexpr bool hasAny(TextureUsage set, TextureUsage bits) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(bits)) != 0;
}

inline constexpr uint32_t kAllMips = 0; // TextureDesc::mipLevels: the full chain down to 1x1

struct TextureDesc {
    TextureType type = TextureType::Texture2D;
    Format format = Format::RGBA8_UNORM;
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t depth = 1;  // Texture3D only
    uint32_t layers = 1; // Texture2DArray; Cube: 6; CubeArray: 6 per cube
    uint32_t mipLevels = 1;
    uint32_t samples = 1;
    TextureUsage usage = TextureUsage::Sampled | TextureUsage::TransferSrc | TextureUsage::TransferDst;
    std::string name;
};

uint32_t fullMipCount(uint32_t width, uint32_t height, uint32_t depth = 1);
inline uint32_t mipExtent(uint32_t extent, uint32_t mip) {
    return extent >> mip ? extent >> mip : 1;
}
// What `layer` counts to at a mip level: the array layers (faces of cubes), or a 3D texture's depth slices.
inline uint32_t layerCount(const TextureDesc& desc, uint32_t mip) {
    return desc.type == TextureType::Texture3D ? mipExtent(desc.depth, mip) : desc.layers;
}

enum class Filter : uint8_t { Nearest, Linear };
enum class MipFilter : uint8_t { None, Nearest, Linear };
enum class WrapMode : uint8_t { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };
// The border colours both APIs share, for WrapMode::ClampToBorder.
enum class BorderColor : uint8_t { TransparentBlack, OpaqueBlack, OpaqueWhite };
enum class CompareOp : uint8_t { Never, Less, Equal, LessOrEqual, Greater, NotEqual, GreaterOrEqual, Always };

struct SamplerDesc {
    Filter minFilter = Filter::Linear;
    Filter magFilter = Filter::Linear;
    MipFilter mipFilter = MipFilter::Linear;
    WrapMode wrapU = WrapMode::Repeat;
    WrapMode wrapV = WrapMode::Repeat;
    WrapMode wrapW = WrapMode::Repeat;
    float maxAnisotropy = 1.0f; // 1 disables anisotropic filtering
    float minLod = 0.0f;
    float maxLod = 1000.0f;
    BorderColor borderColor = BorderColor::TransparentBlack;
    // Set: a comparison sampler for depth textures (sampler2DShadow and kin), returning the share of texels
    // for which `reference compare texel` holds (filtered when the filters are linear).
    std::optional<CompareOp> compare;
    std::string name;
};

enum class VertexFormat : uint8_t {
    Float,
    Float2,
    Float3,
    Float4,
    Half2,
    Half4,
    UByte4,
    UByte4Norm,
    Byte4Norm,
    UShort2,
    UShort2Norm,
    Short2Norm,
    UShort4Norm,
    UInt,
    UInt2,
    UInt4,
    Int,
    Int4,
};

struct VertexFormatInfo {
    const char* name;
    uint32_t components;
    uint32_t bytes;
    enum class Kind : uint8_t { Float, UInt, Int } shaderKind; // the GLSL input type the format feeds
};
const VertexFormatInfo& vertexFormatInfo(VertexFormat format);

struct VertexAttribute {
    uint32_t location = 0;
    uint32_t bufferSlot = 0;
    VertexFormat format = VertexFormat::Float3;
    uint32_t offset = 0;
};

struct VertexBufferLayout {
    uint32_t stride = 0;
    bool perInstance = false;
    // perInstance: the buffer advances once every stepRate instances. Above 1 needs
    // Capabilities::vertexStepRate, up to Capabilities::maxVertexStepRate.
    uint32_t stepRate = 1;
};

struct VertexLayout {
    std::vector<VertexBufferLayout> buffers;
    std::vector<VertexAttribute> attributes;
};

enum class PrimitiveTopology : uint8_t { TriangleList, TriangleStrip, LineList, LineStrip, PointList };
enum class CullMode : uint8_t { None, Front, Back };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };

struct DepthState {
    bool testEnable = false;
    bool writeEnable = false;
    CompareOp compare = CompareOp::Less;
    // Depth = constant * r + slope * max |dz/dx|, |dz/dy|, clamped to +-clamp (0: unclamped; a non-zero clamp
    // needs Capabilities::depthBiasClamp), with r the smallest resolvable difference of the depth format.
    float biasConstant = 0.0f;
    float biasSlope = 0.0f;
    float biasClamp = 0.0f;
    // Clamp fragment depth to the viewport's range instead of clipping at the near and far planes
    // (Capabilities::depthClamp).
    bool clamp = false;
};

enum class StencilOp : uint8_t {
    Keep,
    Zero,
    Replace,
    IncrementClamp,
    DecrementClamp,
    Invert,
    IncrementWrap,
    DecrementWrap
};

struct StencilFace {
    CompareOp compare = CompareOp::Always; // reference compare stencil
    StencilOp fail = StencilOp::Keep;
    StencilOp depthFail = StencilOp::Keep;
    StencilOp pass = StencilOp::Keep;
};

// The reference value is set per draw (CommandList::setStencilReference); the masks are per pipeline.
struct StencilState {
    bool enable = false;
    StencilFace front;
    StencilFace back;
    uint8_t readMask = 0xff;
    uint8_t writeMask = 0xff;
};

enum class BlendFactor : uint8_t {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
};
enum class BlendOp : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

enum class ColorMask : uint8_t { None = 0, R = 1, G = 2, B = 4, A = 8, All = 15 };
constexpr ColorMask operator|(ColorMask a, ColorMask b) {
    return static_cast<ColorMask>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr bool hasAny(ColorMask set, ColorMask bits) {
    return (static_cast<uint8_t>(set) & static_cast<uint8_t>(bits)) != 0;
}

struct BlendState {
    bool enable = false;
    BlendFactor srcColor = BlendFactor::One;
    BlendFactor dstColor = BlendFactor::Zero;
    BlendOp colorOp = BlendOp::Add;
    BlendFactor srcAlpha = BlendFactor::One;
    BlendFactor dstAlpha = BlendFactor::Zero;
    BlendOp alphaOp = BlendOp::Add;
    ColorMask writeMask = ColorMask::All;

    static BlendState alpha();    // premultiplied-free "over": src*a + dst*(1-a)
    static BlendState additive(); // src + dst
};

class Shader;

struct GraphicsPipelineDesc {
    const Shader* shader = nullptr;
    VertexLayout vertexLayout;
    PrimitiveTopology topology = PrimitiveTopology::TriangleList;
    CullMode cullMode = CullMode::None;
    FrontFace frontFace = FrontFace::CounterClockwise;
    DepthState depth;
    StencilState stencil; // needs a depth format with stencil
    std::vector<Format> colorFormats;
    std::vector<BlendState> blend; // one per colour attachment; missing entries mean "no blending"
    Format depthFormat = Format::Undefined;
    uint32_t samples = 1;
    // Multisampled targets: the fragment's alpha decides how many samples it covers.
    bool alphaToCoverage = false;
    std::string name;
};

struct ComputePipelineDesc {
    const Shader* shader = nullptr; // a shader with one '#shader comp' section
    std::string name;
};

// The argument records the indirect commands read from buffers, laid out as both APIs define them.
struct DrawIndirectCommand {
    uint32_t vertexCount = 0;
    uint32_t instanceCount = 0;
    uint32_t firstVertex = 0;
    uint32_t firstInstance = 0;
};
struct DrawIndexedIndirectCommand {
    uint32_t indexCount = 0;
    uint32_t instanceCount = 0;
    uint32_t firstIndex = 0;
    int32_t vertexOffset = 0;
    uint32_t firstInstance = 0;
};
struct DispatchIndirectCommand {
    uint32_t x = 0, y = 0, z = 0;
};

enum class LoadOp : uint8_t { Load, Clear, DontCare };
enum class StoreOp : uint8_t { Store, DontCare };

class Texture;

struct ColorAttachment {
    Texture* texture = nullptr;
    uint32_t mip = 0;
    uint32_t layer = 0; // array layer, cube face (6 * cube + face) or 3D slice
    LoadOp load = LoadOp::Clear;
    StoreOp store = StoreOp::Store;
    // Linear RGBA: an sRGB target is cleared to the sRGB encoding of these values, as a shader's output is
    // encoded. An integer target (R32_UINT, RG32_UINT) is cleared to the integers given, which must be whole
    // numbers from 0 to kMaxIntegerClear.
    std::array<float, 4> clearColor{0, 0, 0, 0};
    Texture* resolveTarget = nullptr; // single-sampled texture that receives the resolved image
};

struct DepthAttachment {
    Texture* texture = nullptr;
    uint32_t mip = 0;
    uint32_t layer = 0; // array layer, cube face (6 * cube + face) or 3D slice
    LoadOp load = LoadOp::Clear;
    StoreOp store = StoreOp::Store;
    float clearDepth = 1.0f;
    uint8_t clearStencil = 0;
    // Nothing in the pass writes depth or stencil (its pipelines may not, `load` must be Load, and `store` is
    // ignored: the contents stay as they were), so its shaders may sample this texture: soft particles,
    // depth-fade reads. Vulkan keeps it in DEPTH_STENCIL_READ_ONLY_OPTIMAL with VK_ATTACHMENT_STORE_OP_NONE.
    // Sampling the depth attachment of any other pass is a feedback loop, refused at the draw.
    bool readOnly = false;
};

struct RenderPassDesc {
    std::vector<ColorAttachment> colors;
    DepthAttachment depth; // unused while depth.texture is null
    std::string label;
};

struct Viewport {
    float x = 0, y = 0, width = 0, height = 0; // origin at the top-left of the target
    float minDepth = 0, maxDepth = 1;
};

struct Rect {
    int32_t x = 0, y = 0; // origin at the top-left of the target
    uint32_t width = 0, height = 0;
};

} // namespace facet
