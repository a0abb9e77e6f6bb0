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
