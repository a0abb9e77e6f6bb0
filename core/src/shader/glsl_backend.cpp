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
                       const std::vector<Reflected>& reflected, uint32_t pushConstants = 0) {
    for (const auto& resource : resources) {
        if (resource.id == pushConstants) continue; // no set or binding of its own: it would read as (0, 0)
        const uint32_t set = compiler.get_decoration(resource.id, spv::DecorationDescriptorSet);
        const uint32_t binding = compiler.get_decoration(resource.id, spv::DecorationBinding);
        for (const Reflected& r : reflected)
            if (r.set == set && r.binding == binding) {
                compiler.set_decoration(resource.id, spv::DecorationBinding, r.glBinding);
                compiler.unset_decoration(resource.id, spv::DecorationDescriptorSet);
            }
    }
}

// OpenGL has no push constants. Those that cannot be plain uniforms become a read-only storage block: its
// std430 rules are the push-constant block's own, whereas a uniform block's std140 cannot place what std430
// packs tighter (a float array, a vec2 array, a mat3x2's columns), and SPIRV-Cross would emit offsets that
// overlap. SPIR-V 1.0 spells a storage block as a Uniform pointer to a BufferBlock struct; returns the
// variable's id.
uint32_t pushConstantsAsStorageBlock(std::vector<uint32_t>& spirv) {
    constexpr uint32_t kHeaderWords = 5;
    uint32_t variable = 0, pointerType = 0, block = 0;
    auto each = [&](auto&& visit) {
        for (size_t at = kHeaderWords; at < spirv.size();) {
            const uint32_t words = spirv[at] >> 16;
            if (words == 0 || at + words > spirv.size()) return;
            visit(static_cast<spv::Op>(spirv[at] & 0xffff), &spirv[at]);
            at += words;
        }
    };
    each([&](spv::Op op, uint32_t* w) {
        if (op == spv::OpTypePointer && w[2] == spv::StorageClassPushConstant) {
            w[2] = spv::StorageClassUniform;
        } else if (op == spv::OpVariable && w[3] == spv::StorageClassPushConstant) {
            w[3] = spv::StorageClassUniform;
            pointerType = w[1];
            variable = w[2];
        }
    });
    each([&](spv::Op op, const uint32_t* w) {
        if (op == spv::OpTypePointer && w[1] == pointerType) block = w[3];
    });
    each([&](spv::Op op, uint32_t* w) {
        if (op == spv::OpDecorate && w[1] == block && w[2] == spv::DecorationBlock)
            w[2] = spv::DecorationBufferBlock;
    });
    return variable;
}

} // namespace

std::string crossCompileToGlsl(std::vector<uint32_t> spirv, const ShaderReflection& reflection) {
    const bool pushUniforms = reflection.pushConstants && reflection.pushConstants->glUniforms();
    const uint32_t pushBlock =
        reflection.pushConstants && !pushUniforms ? pushConstantsAsStorageBlock(spirv) : 0;
    spirv_cross::CompilerGLSL compiler(std::move(spirv));
    spirv_cross::CompilerGLSL::Options options;
    options.version = 450;
    options.es = false;
    options.vulkan_semantics = false;
    compiler.set_common_options(options);

    const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
    remapToGlBindings(compiler, resources.uniform_buffers, reflection.uniformBlocks);
    remapToGlBindings(compiler, resources.sampled_images, reflection.sampledImages);
    remapToGlBindings(compiler, resources.storage_buffers, reflection.storageBlocks, pushBlock);
    remapToGlBindings(compiler, resources.storage_images, reflection.storageImages);
    if (pushBlock) {
        compiler.set_decoration(pushBlock, spv::DecorationBinding, reflection.pushConstants->glBinding);
        compiler.set_decoration(pushBlock, spv::DecorationNonWritable);
        compiler.set_name(pushBlock, kGlPushConstantName);
    }
    for (const auto& pc : resources.push_constant_buffers) {
        compiler.set_name(pc.id, kGlPushConstantName);
        const spirv_cross::SPIRType& block = compiler.get_type(pc.base_type_id);
        for (uint32_t i = 0; i < block.member_types.size(); ++i)
            compiler.set_member_name(pc.base_type_id, i, glPushConstantMember(i));
    }

    try {
        return compiler.compile();
    } catch (const spirv_cross::CompilerError& e) {
        fail(ErrorCode::ShaderCompilation, std::string("SPIRV-Cross could not produce GLSL: ") + e.what());
    }
}

} // namespace facet::shader
