#include "facet/error.hpp"
#include "shader_stages.hpp"

#include <spirv_cross/spirv_glsl.hpp>

namespace facet::shader {
namespace {

// OpenGL has no descriptor sets: each resource moves from its (set, binding) to the flat binding point the
// reflection assigned for its kind.
template <class Reflected>
void remapToGlBindings(spirv_cross::CompilerGLSL& compiler,
                       const spirv_cross::SmallVector<spirv_cross::Resource>& resources,
                       const std::vector<Reflected>& reflected) {
    for (const auto& resource : resources) {
        const uint32_t set = compiler.get_decoration(resource.id, spv::DecorationDescriptorSet);
        const uint32_t binding = compiler.get_decoration(resource.id, spv::DecorationBinding);
        for (const Reflected& r : reflected)
            if (r.set == set && r.binding == binding) {
                compiler.set_decoration(resource.id, spv::DecorationBinding, r.glBinding);
                compiler.unset_decoration(resource.id, spv::DecorationDescriptorSet);
            }
    }
}

} // namespace

std::string crossCompileToGlsl(const std::vector<uint32_t>& spirv, const ShaderReflection& reflection) {
    spirv_cross::CompilerGLSL compiler(spirv);
    spirv_cross::CompilerGLSL::Options options;
    options.version = 450;
    options.es = false;
    options.vulkan_semantics = false;
    options.emit_push_constant_as_uniform_buffer =
        !(reflection.pushConstants && reflection.pushConstants->glUniforms());
    compiler.set_common_options(options);

    const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
    remapToGlBindings(compiler, resources.uniform_buffers, reflection.uniformBlocks);
    remapToGlBindings(compiler, resources.sampled_images, reflection.sampledImages);
    remapToGlBindings(compiler, resources.storage_buffers, reflection.storageBlocks);
    remapToGlBindings(compiler, resources.storage_images, reflection.storageImages);
    for (const auto& pc : resources.push_constant_buffers) {
        compiler.set_decoration(pc.id, spv::DecorationBinding, reflection.pushConstants->glBinding);
        compiler.set_name(pc.id, kGlPushConstantName);
    }

    try {
        return compiler.compile();
    } catch (const spirv_cross::CompilerError& e) {
        fail(ErrorCode::ShaderCompilation, std::string("SPIRV-Cross could not produce GLSL: ") + e.what());
    }
}

} // namespace facet::shader
