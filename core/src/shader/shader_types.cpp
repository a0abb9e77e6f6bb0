#include "facet/shader_types.hpp"

namespace facet {

const char* toString(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return "vert";
    case ShaderStage::Fragment:
        return "frag";
    case ShaderStage::Compute:
        return "comp";
    }
    return "?";
}

std::string glPushConstantMember(size_t index) {
    return std::string("m").append(std::to_string(index)); // `"m" + ...` draws a false -Wrestrict from GCC 12
}

std::string glPushConstantUniform(size_t index) {
    return std::string(kGlPushConstantName) + "." + glPushConstantMember(index);
}

bool PushConstantBlock::glUniforms() const {
    // glUniform* reads tightly packed values; std430 packs these so, and vec3 arrays and 3-row matrix
    // columns it pads.
    for (const BlockMember& m : members) {
        const ShaderType& t = m.type;
        const bool numeric = t.base == ShaderBaseType::Float || t.base == ShaderBaseType::Int ||
                             t.base == ShaderBaseType::UInt;
        const bool packedMatrix = t.columns == 1 || (t.base == ShaderBaseType::Float && t.arraySize == 1 &&
                                                     (t.vecSize == 2 || t.vecSize == 4));
        if (!numeric || !packedMatrix || (t.arraySize > 1 && t.vecSize == 3)) return false;
    }
    return !members.empty();
}

const char* toString(ShaderTarget target) {
    return target == ShaderTarget::Vulkan ? "vulkan (SPIR-V)" : "opengl (GLSL 450 core)";
}

const char* toString(ImageDimension dimension) {
    switch (dimension) {
    case ImageDimension::Texture2D:
        return "2D";
    case ImageDimension::Texture2DArray:
        return "2D array";
    case ImageDimension::Texture3D:
        return "3D";
    case ImageDimension::Cube:
        return "cube";
    case ImageDimension::CubeArray:
        return "cube array";
    }
    return "?";
}

namespace {

// Blocks are found by their type name or their instance name; images by their variable name.
template <class Block>
const Block* findBlock(const std::vector<Block>& blocks, std::string_view name) {
    for (const Block& block : blocks)
        if (block.name == name || (!block.instanceName.empty() && block.instanceName == name)) return &block;
    return nullptr;
}

template <class Image>
const Image* findImage(const std::vector<Image>& images, std::string_view name) {
    for (const Image& image : images)
        if (image.name == name) return &image;
    return nullptr;
}

} // namespace

const UniformBlock* ShaderReflection::findUniformBlock(std::string_view name) const {
    return findBlock(uniformBlocks, name);
}
const StorageBlock* ShaderReflection::findStorageBlock(std::string_view name) const {
    return findBlock(storageBlocks, name);
}
const SampledImage* ShaderReflection::findSampledImage(std::string_view name) const {
    return findImage(sampledImages, name);
}
const StorageImage* ShaderReflection::findStorageImage(std::string_view name) const {
    return findImage(storageImages, name);
}

} // namespace facet
