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

const UniformBlock* ShaderReflection::findUniformBlock(std::string_view name) const {
    for (const UniformBlock& block : uniformBlocks)
        if (block.name == name || (!block.instanceName.empty() && block.instanceName == name)) return &block;
    return nullptr;
}

const SampledImage* ShaderReflection::findSampledImage(std::string_view name) const {
    for (const SampledImage& image : sampledImages)
        if (image.name == name) return &image;
    return nullptr;
}

} // namespace facet
