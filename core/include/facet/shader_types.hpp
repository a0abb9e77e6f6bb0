// What the shader pipeline produces: code per stage and the reflection both backends bind by.
#pragma once

#include "facet/format.hpp"
#include "facet/limits.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

enum class ShaderStage : uint8_t { Vertex, Fragment, Compute };
const char* toString(ShaderStage stage); // "vert", "frag", "comp": the #shader marker names

enum class ShaderStageBits : uint32_t { None = 0, Vertex = 1, Fragment = 2, Compute = 4 };
constexpr ShaderStageBits operator|(ShaderStageBits a, ShaderStageBits b) {
    return static_cast<ShaderStageBits>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
constexpr ShaderStageBits stageBit(ShaderStage s) {
    return static_cast<ShaderStageBits>(1u << static_cast<uint32_t>(s));
}
constexpr bool hasAny(ShaderStageBits set, ShaderStageBits bits) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(bits)) != 0;
}

// The code one backend consumes: SPIR-V for Vulkan, GLSL 450 core (cross-compiled from that SPIR-V) for
// OpenGL.
enum class ShaderTarget : uint8_t { Vulkan, OpenGL };
const char* toString(ShaderTarget target);

enum class ShaderBaseType : uint8_t { Float, Int, UInt, Bool, Struct, Other };

struct ShaderType {
    ShaderBaseType base = ShaderBaseType::Other;
    uint32_t vecSize = 1;   // components per column
    uint32_t columns = 1;   // >1 for matrices
    uint32_t arraySize = 1; // 1 for non-arrays
    bool operator==(const ShaderType&) const = default;
};

struct VertexInput {
    std::string name;
    uint32_t location = 0;
    ShaderType type;
    bool operator==(const VertexInput&) const = default;
};

struct BlockMember {
    std::string name;
    uint32_t offset = 0;
    uint32_t size = 0;
    ShaderType type;
    bool operator==(const BlockMember&) const = default;
};

struct UniformBlock {
    std::string name;         // the block's type name: `uniform Camera { ... } camera;` gives "Camera"
    std::string instanceName; // "camera" (may be empty)
    uint32_t set = 0;
    uint32_t binding = 0;
    uint32_t size = 0;
    std::vector<BlockMember> members;
    ShaderStageBits stages = ShaderStageBits::None;
    uint32_t glBinding = 0; // flat GL uniform-buffer binding point assigned by the compiler
    bool operator==(const UniformBlock&) const = default;
};

// The shape of a texture a shader declares: sampler2D / image2D, sampler2DArray / image2DArray, ...
enum class ImageDimension : uint8_t { Texture2D, Texture2DArray, Texture3D, Cube, CubeArray };
const char* toString(ImageDimension dimension);

struct SampledImage {
    std::string name;
    uint32_t set = 0;
    uint32_t binding = 0;
    ImageDimension dimension = ImageDimension::Texture2D;
    bool depthCompare = false; // sampler2DShadow and kin: needs a comparison sampler
    ShaderStageBits stages = ShaderStageBits::None;
    uint32_t glBinding = 0; // flat GL texture unit assigned by the compiler
    bool operator==(const SampledImage&) const = default;
};

// A `buffer` block (std430). Its last member may be a runtime-sized array, whose element stride is given.
struct StorageBlock {
    std::string name;         // the block's type name
    std::string instanceName; // may be empty
    uint32_t set = 0;
    uint32_t binding = 0;
    uint32_t size = 0;               // bytes before a runtime-sized array, or of the whole block
    uint32_t runtimeArrayStride = 0; // 0 when the block has no runtime-sized array
    bool readable = true;            // false for `writeonly`
    bool writable = true;            // false for `readonly`
    std::vector<BlockMember> members;
    ShaderStageBits stages = ShaderStageBits::None;
    uint32_t glBinding = 0; // flat GL shader-storage binding point
    bool operator==(const StorageBlock&) const = default;
};

// An `image2D` (etc.) with its layout format qualifier.
struct StorageImage {
    std::string name;
    uint32_t set = 0;
    uint32_t binding = 0;
    ImageDimension dimension = ImageDimension::Texture2D;
    Format format = Format::Undefined;
    bool readable = true; // false for `writeonly`
    bool writable = true; // false for `readonly`
    ShaderStageBits stages = ShaderStageBits::None;
    uint32_t glBinding = 0; // flat GL image unit
    bool operator==(const StorageImage&) const = default;
};

struct PushConstantBlock {
    uint32_t size = 0;
    std::vector<BlockMember> members;
    ShaderStageBits stages = ShaderStageBits::None;
    // OpenGL sets push constants as plain uniforms, member by member, when glUniforms() holds (the fastest
    // way OpenGL has to feed small per-draw data); otherwise it emulates them with a read-only storage
    // buffer at glBinding (a storage-block binding point; std430, the push constants' own layout).
    uint32_t glBinding = 0;
    bool glUniforms() const; // every member a float, int or uint scalar, vector, array of those (not of
                             // 3-vectors), or one matrix of 2- or 4-row columns
    bool operator==(const PushConstantBlock&) const = default;
};
// The name OpenGL's GLSL gives the push constants' uniform when glUniforms() holds.
inline constexpr const char* kGlPushConstantName = "facet_push";
// Member `index` of that uniform is named "m<index>" in OpenGL's GLSL, so it is found as
// "facet_push.m<index>". Members go by index, not by the shader's names, because SPIRV-Cross renames members
// that GLSL reserves (a member called `step` or `mix` would become `_RESERVED_IDENTIFIER_FIXUP_step` and
// never be found).
std::string glPushConstantMember(size_t index);  // "m<index>"
std::string glPushConstantUniform(size_t index); // "facet_push.m<index>"

struct ShaderReflection {
    std::vector<VertexInput> vertexInputs;   // sorted by location
    std::vector<UniformBlock> uniformBlocks; // sorted by (set, binding)
    std::vector<SampledImage> sampledImages; // sorted by (set, binding)
    std::vector<StorageBlock> storageBlocks; // sorted by (set, binding)
    std::vector<StorageImage> storageImages; // sorted by (set, binding)
    std::optional<PushConstantBlock> pushConstants;
    uint32_t colorOutputs = 0; // fragment outputs (locations 0..n-1)
    // Compute shaders: local_size_x/y/z, and the bytes of their `shared` variables.
    std::array<uint32_t, 3> workgroupSize{0, 0, 0};
    uint32_t sharedMemoryBytes = 0;

    const UniformBlock* findUniformBlock(std::string_view name) const; // by block or instance name
    const SampledImage* findSampledImage(std::string_view name) const;
    const StorageBlock* findStorageBlock(std::string_view name) const; // by block or instance name
    const StorageImage* findStorageImage(std::string_view name) const;
    bool operator==(const ShaderReflection&) const = default;
};

struct ShaderStageCode {
    ShaderStage stage = ShaderStage::Vertex;
    std::vector<uint32_t> spirv; // always present: reflection is taken from it
    std::string glsl;            // OpenGL target only
    bool operator==(const ShaderStageCode&) const = default;
};

struct ShaderDefine {
    std::string name;
    std::string value = "1";
    bool operator==(const ShaderDefine&) const = default;
};

struct CompiledShader {
    std::string name; // the source path as given, plus its defines, for messages and debug labels
    ShaderTarget target = ShaderTarget::Vulkan;
    std::vector<ShaderStageCode> stages;
    ShaderReflection reflection;
    bool operator==(const CompiledShader&) const = default;
};

} // namespace facet
