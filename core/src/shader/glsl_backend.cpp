#include "facet/error.hpp"
#include "shader_stages.hpp"

#include <spirv_cross/spirv_glsl.hpp>

namespace facet::shader {

std::string crossCompileToGlsl(const std::vector<uint32_t>& spirv, const ShaderReflection& reflection) {
    spirv_cross::CompilerGLSL compiler(spirv);
    spirv_cross::CompilerGLSL::Options options;
    options.version = 450;
    options.es = false;
    options.vulkan_semantics = false;
    options.emit_push_constant_as_uniform_buffer = true;
    compiler.set_common_options(options);

    const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
    auto remap = [&](spirv_cross::ID id, uint32_t glBinding) {
        compiler.set_decoration(id, spv::DecorationBinding, glBinding);
        compiler.unset_decoration(id, spv::DecorationDescriptorSet);
    };
    for (const auto& ubo : resources.uniform_buffers) {
        const uint32_t set = compiler.get_decoration(ubo.id, spv::DecorationDescriptorSet);
        const uint32_t binding = compiler.get_decoration(ubo.id, spv::DecorationBinding);
        for (const UniformBlock& b : reflection.uniformBlocks)
            if (b.set == set && b.binding == binding) remap(ubo.id, b.glBinding);
    }
    for (const auto& image : resources.sampled_images) {
        const uint32_t set = compiler.get_decoration(image.id, spv::DecorationDescriptorSet);
        const uint32_t binding = compiler.get_decoration(image.id, spv::DecorationBinding);
        for (const SampledImage& i : reflection.sampledImages)
            if (i.set == set && i.binding == binding) remap(image.id, i.glBinding);
    }
    for (const auto& pc : resources.push_constant_buffers)
        compiler.set_decoration(pc.id, spv::DecorationBinding, reflection.pushConstants->glBinding);

    try {
        return compiler.compile();
    } catch (const spirv_cross::CompilerError& e) {
        fail(ErrorCode::ShaderCompilation, std::string("SPIRV-Cross could not produce GLSL: ") + e.what());
    }
}

} // namespace facet::shader
