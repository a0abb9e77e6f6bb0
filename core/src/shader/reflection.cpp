#include "facet/error.hpp"
#include "shader_stages.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <spirv_cross/spirv_cross.hpp>

namespace facet::shader {
namespace {

ShaderType typeOf(const spirv_cross::SPIRType& t) {
    ShaderType type;
    switch (t.basetype) {
    case spirv_cross::SPIRType::Float:
        type.base = ShaderBaseType::Float;
        break;
    case spirv_cross::SPIRType::Int:
        type.base = ShaderBaseType::Int;
        break;
    case spirv_cross::SPIRType::UInt:
        type.base = ShaderBaseType::UInt;
        break;
    case spirv_cross::SPIRType::Boolean:
        type.base = ShaderBaseType::Bool;
        break;
    case spirv_cross::SPIRType::Struct:
        type.base = ShaderBaseType::Struct;
        break;
    default:
        type.base = ShaderBaseType::Other;
        break;
    }
    type.vecSize = t.vecsize;
    type.columns = t.columns;
    type.arraySize = t.array.empty() ? 1 : t.array[0];
    return type;
}

std::vector<BlockMember> membersOf(const spirv_cross::Compiler& compiler,
                                   const spirv_cross::SPIRType& block) {
    std::vector<BlockMember> members;
    for (uint32_t i = 0; i < block.member_types.size(); ++i) {
        BlockMember m;
        m.name = compiler.get_member_name(block.self, i);
        m.offset = compiler.type_struct_member_offset(block, i);
        m.size = static_cast<uint32_t>(compiler.get_declared_struct_member_size(block, i));
        m.type = typeOf(compiler.get_type(block.member_types[i]));
        members.push_back(std::move(m));
    }
    return members;
}

template <class Resource>
void mergeInto(std::vector<Resource>& all, Resource r, const std::string& name, const char* kind) {
    for (Resource& existing : all) {
        if (existing.set != r.set || existing.binding != r.binding) continue;
        if (existing.name != r.name)
            fail(ErrorCode::ShaderCompilation, name + ":1: error: " + kind + " at (set " +
                                                   std::to_string(r.set) + ", binding " +
                                                   std::to_string(r.binding) + ") is '" + existing.name +
                                                   "' in one stage and '" + r.name + "' in another");
        existing.stages = existing.stages | r.stages;
        return;
    }
    all.push_back(std::move(r));
}

std::string glslTypeName(const ShaderType& t) {
    const char* prefix = t.base == ShaderBaseType::Int ? "i" : t.base == ShaderBaseType::UInt ? "u" : "";
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on `"mat" + std::to_string(...)` in release.
    std::string name = t.columns > 1   ? std::string("mat").append(std::to_string(t.columns))
                       : t.vecSize > 1 ? std::string(prefix).append("vec").append(std::to_string(t.vecSize))
                       : t.base == ShaderBaseType::Int  ? "int"
                       : t.base == ShaderBaseType::UInt ? "uint"
                                                        : "float";
    if (t.arraySize > 1) name.append("[").append(std::to_string(t.arraySize)).append("]");
    return name;
}

// A stage's non-built-in inputs or outputs, with their locations and types.
std::vector<VertexInput> locatedVariables(const spirv_cross::Compiler& compiler,
                                          const spirv_cross::SmallVector<spirv_cross::Resource>& variables) {
    std::vector<VertexInput> out;
    for (const auto& v : variables)
        if (!compiler.has_decoration(v.id, spv::DecorationBuiltIn))
            out.push_back({v.name, compiler.get_decoration(v.id, spv::DecorationLocation),
                           typeOf(compiler.get_type(v.type_id))});
    return out;
}

// glslang links each stage on its own terms; a fragment input the vertex stage does not write, or writes
// with another type, would fail only at pipeline creation (or read garbage).
void checkStageInterface(const std::vector<VertexInput>& written, const std::vector<VertexInput>& read,
                         const PreprocessedStage& fragment, const std::string& name) {
    for (const VertexInput& input : read) {
        const auto it = std::find_if(written.begin(), written.end(),
                                     [&](const VertexInput& out) { return out.location == input.location; });
        if (it != written.end() && it->type == input.type) continue;
        const std::string problem =
            it == written.end()
                ? "is not written by the vertex stage"
                : "is " + glslTypeName(input.type) + " but the vertex stage writes " + glslTypeName(it->type);
        fail(ErrorCode::ShaderCompilation, inputDeclarationSite(fragment, input.name, name) +
                                               ": error: fragment input '" + input.name + "' (location " +
                                               std::to_string(input.location) + ") " + problem);
    }
}

ImageDimension dimensionOf(const spirv_cross::SPIRType::ImageType& image) {
    switch (image.dim) {
    case spv::Dim3D:
        return ImageDimension::Texture3D;
    case spv::DimCube:
        return image.arrayed ? ImageDimension::CubeArray : ImageDimension::Cube;
    default:
        return image.arrayed ? ImageDimension::Texture2DArray : ImageDimension::Texture2D;
    }
}

// The layout format qualifiers Facet's storage textures come in.
std::optional<Format> storageFormatOf(spv::ImageFormat format) {
    switch (format) {
    case spv::ImageFormatRgba8:
        return Format::RGBA8_UNORM;
    case spv::ImageFormatRgba16f:
        return Format::RGBA16_FLOAT;
    case spv::ImageFormatRgba32f:
        return Format::RGBA32_FLOAT;
    case spv::ImageFormatR32f:
        return Format::R32_FLOAT;
    case spv::ImageFormatR32ui:
        return Format::R32_UINT;
    case spv::ImageFormatR8:
        return Format::R8_UNORM;
    case spv::ImageFormatRg8:
        return Format::RG8_UNORM;
    case spv::ImageFormatR16f:
        return Format::R16_FLOAT;
    case spv::ImageFormatRg16f:
        return Format::RG16_FLOAT;
    case spv::ImageFormatRgba16:
        return Format::RGBA16_UNORM;
    case spv::ImageFormatRgb10A2:
        return Format::RGB10A2_UNORM;
    case spv::ImageFormatR11fG11fB10f:
        return Format::R11G11B10_FLOAT;
    case spv::ImageFormatRg32ui:
        return Format::RG32_UINT;
    default:
        return std::nullopt;
    }
}

// Bytes of a `shared` variable: scalars, vectors, matrices, arrays of them and structs (std430-like sizes).
uint64_t sharedBytes(const spirv_cross::Compiler& compiler, const spirv_cross::SPIRType& type) {
    uint64_t bytes = 0;
    if (type.basetype == spirv_cross::SPIRType::Struct) {
        for (uint32_t member : type.member_types) bytes += sharedBytes(compiler, compiler.get_type(member));
    } else {
        bytes = uint64_t(type.width / 8) * type.vecsize * type.columns;
    }
    for (size_t i = 0; i < type.array.size(); ++i) bytes *= type.array_size_literal[i] ? type.array[i] : 1;
    return bytes;
}

// SPIRV-Cross lists no `shared` variables: find the OpVariables in the Workgroup storage class in the words.
uint32_t sharedMemoryOf(const spirv_cross::Compiler& compiler, const std::vector<uint32_t>& words) {
    uint64_t bytes = 0;
    for (size_t at = 5; at < words.size();) {
        const uint32_t count = words[at] >> 16, opcode = words[at] & 0xffff;
        if (count == 0) break;
        if (opcode == spv::OpVariable && count >= 4 && at + 3 < words.size() &&
            words[at + 3] == spv::StorageClassWorkgroup)
            bytes += sharedBytes(compiler, compiler.get_type(words[at + 1]));
        at += count;
    }
    return static_cast<uint32_t>(std::min<uint64_t>(bytes, UINT32_MAX));
}

} // namespace

std::string inputDeclarationSite(const PreprocessedStage& stage, const std::string& name,
                                 const std::string& shader) {
    size_t lineStart = 0;
    for (uint32_t line = 1; lineStart < stage.text.size(); ++line) {
        const size_t lineEnd = std::min(stage.text.find('\n', lineStart), stage.text.size());
        const std::string_view text(stage.text.data() + lineStart, lineEnd - lineStart);
        const size_t at = text.find(name);
        const auto isWordChar = [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        };
        if (at != std::string_view::npos && text.find(" in ") != std::string_view::npos &&
            (at == 0 || !isWordChar(text[at - 1])) &&
            (at + name.size() == text.size() || !isWordChar(text[at + name.size()]))) {
            const SourceLocation where = stage.locate(line);
            return where.file + ":" + std::to_string(where.line);
        }
        lineStart = lineEnd + 1;
    }
    return shader + ":1";
}

ShaderReflection reflect(const std::vector<PreprocessedStage>& stages,
                         const std::vector<std::vector<uint32_t>>& spirv, const std::string& name) {
    ShaderReflection reflection;
    std::vector<VertexInput> vertexOutputs, fragmentInputs;
    const PreprocessedStage* fragment = nullptr;
    for (size_t s = 0; s < stages.size(); ++s) {
        const spirv_cross::Compiler compiler(spirv[s]);
        const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
        const ShaderStageBits bit = stageBit(stages[s].stage);

        if (stages[s].stage == ShaderStage::Vertex) {
            reflection.vertexInputs = locatedVariables(compiler, resources.stage_inputs);
            vertexOutputs = locatedVariables(compiler, resources.stage_outputs);
        }
        if (stages[s].stage == ShaderStage::Fragment) {
            fragment = &stages[s];
            fragmentInputs = locatedVariables(compiler, resources.stage_inputs);
            for (const auto& output : resources.stage_outputs) {
                const uint32_t location = compiler.get_decoration(output.id, spv::DecorationLocation);
                reflection.colorOutputs = std::max(reflection.colorOutputs, location + 1);
            }
        }
        for (const auto& ubo : resources.uniform_buffers) {
            const spirv_cross::SPIRType& type = compiler.get_type(ubo.base_type_id);
            UniformBlock block;
            block.name = compiler.get_name(ubo.base_type_id);
            block.instanceName = compiler.get_name(ubo.id);
            if (block.name.empty()) block.name = ubo.name;
            block.set = compiler.get_decoration(ubo.id, spv::DecorationDescriptorSet);
            block.binding = compiler.get_decoration(ubo.id, spv::DecorationBinding);
            block.size = static_cast<uint32_t>(compiler.get_declared_struct_size(type));
            block.members = membersOf(compiler, type);
            block.stages = bit;
            mergeInto(reflection.uniformBlocks, std::move(block), name, "uniform block");
        }
        for (const auto& image : resources.sampled_images) {
            const spirv_cross::SPIRType& type = compiler.get_type(image.type_id);
            SampledImage sampled;
            sampled.name = image.name;
            sampled.set = compiler.get_decoration(image.id, spv::DecorationDescriptorSet);
            sampled.binding = compiler.get_decoration(image.id, spv::DecorationBinding);
            sampled.dimension = dimensionOf(type.image);
            sampled.depthCompare = type.image.depth;
            sampled.stages = bit;
            mergeInto(reflection.sampledImages, std::move(sampled), name, "texture");
        }
        for (const auto& ssbo : resources.storage_buffers) {
            const spirv_cross::SPIRType& type = compiler.get_type(ssbo.base_type_id);
            StorageBlock block;
            block.name = compiler.get_name(ssbo.base_type_id);
            block.instanceName = compiler.get_name(ssbo.id);
            if (block.name.empty()) block.name = ssbo.name;
            block.set = compiler.get_decoration(ssbo.id, spv::DecorationDescriptorSet);
            block.binding = compiler.get_decoration(ssbo.id, spv::DecorationBinding);
            block.size = static_cast<uint32_t>(compiler.get_declared_struct_size(type));
            if (!type.member_types.empty()) {
                const spirv_cross::SPIRType& last = compiler.get_type(type.member_types.back());
                if (!last.array.empty() && last.array.back() == 0 && !last.array_size_literal.empty())
                    block.runtimeArrayStride = static_cast<uint32_t>(
                        compiler.get_declared_struct_size_runtime_array(type, 1) - block.size);
            }
            const spirv_cross::Bitset flags = compiler.get_buffer_block_flags(ssbo.id);
            block.writable = !flags.get(spv::DecorationNonWritable);
            block.readable = !flags.get(spv::DecorationNonReadable);
            block.members = membersOf(compiler, type);
            block.stages = bit;
            mergeInto(reflection.storageBlocks, std::move(block), name, "storage block");
        }
        for (const auto& image : resources.storage_images) {
            const spirv_cross::SPIRType& type = compiler.get_type(image.type_id);
            if (type.image.dim == spv::DimBuffer)
                fail(ErrorCode::ShaderCompilation, name + ":1: error: image buffers ('" + image.name +
                                                       "') are not supported; use a storage block");
            const std::optional<Format> format = storageFormatOf(type.image.format);
            if (!format)
                fail(ErrorCode::ShaderCompilation, name + ":1: error: storage image '" + image.name +
                                                       "' needs one of the layout formats rgba8, rgba16f, "
                                                       "rgba32f, r32f, r32ui, r8, rg8, r16f, "
                                                       "rg16f, rgba16, rgb10_a2, r11f_g11f_b10f or rg32ui");
            StorageImage storage;
            storage.name = image.name;
            storage.set = compiler.get_decoration(image.id, spv::DecorationDescriptorSet);
            storage.binding = compiler.get_decoration(image.id, spv::DecorationBinding);
            storage.dimension = dimensionOf(type.image);
            storage.format = *format;
            storage.writable = !compiler.has_decoration(image.id, spv::DecorationNonWritable);
            storage.readable = !compiler.has_decoration(image.id, spv::DecorationNonReadable);
            storage.stages = bit;
            mergeInto(reflection.storageImages, std::move(storage), name, "storage image");
        }
        if (stages[s].stage == ShaderStage::Compute) {
            for (uint32_t axis = 0; axis < 3; ++axis)
                reflection.workgroupSize[axis] =
                    compiler.get_execution_mode_argument(spv::ExecutionModeLocalSize, axis);
            reflection.sharedMemoryBytes = sharedMemoryOf(compiler, spirv[s]);
        }
        if (!resources.separate_images.empty() || !resources.separate_samplers.empty())
            fail(ErrorCode::ShaderCompilation, name + ":1: error: separate texture and sampler objects are "
                                                      "not supported; use combined samplers "
                                                      "(sampler2D)");
        for (const auto& pc : resources.push_constant_buffers) {
            const spirv_cross::SPIRType& type = compiler.get_type(pc.base_type_id);
            PushConstantBlock block;
            block.size = static_cast<uint32_t>(compiler.get_declared_struct_size(type));
            block.members = membersOf(compiler, type);
            block.stages = bit;
            if (block.size > kMaxPushConstantBytes)
                fail(ErrorCode::ShaderCompilation, name + ":1: error: the push-constant block has " +
                                                       std::to_string(block.size) + " bytes; Facet allows " +
                                                       std::to_string(kMaxPushConstantBytes));
            if (reflection.pushConstants) {
                if (reflection.pushConstants->members != block.members)
                    fail(ErrorCode::ShaderCompilation,
                         name + ":1: error: the stages declare different push-constant blocks");
                reflection.pushConstants->stages = reflection.pushConstants->stages | bit;
            } else {
                reflection.pushConstants = std::move(block);
            }
        }
    }
    if (fragment) checkStageInterface(vertexOutputs, fragmentInputs, *fragment, name);

    auto bySetBinding = [](const auto& a, const auto& b) {
        return std::tie(a.set, a.binding) < std::tie(b.set, b.binding);
    };
    std::sort(reflection.uniformBlocks.begin(), reflection.uniformBlocks.end(), bySetBinding);
    std::sort(reflection.sampledImages.begin(), reflection.sampledImages.end(), bySetBinding);
    std::sort(reflection.storageBlocks.begin(), reflection.storageBlocks.end(), bySetBinding);
    std::sort(reflection.storageImages.begin(), reflection.storageImages.end(), bySetBinding);
    std::sort(reflection.vertexInputs.begin(), reflection.vertexInputs.end(),
              [](const VertexInput& a, const VertexInput& b) { return a.location < b.location; });
    // Every resource of every kind needs a (set, binding) of its own, within Facet's limits.
    struct Slot {
        uint32_t set, binding;
        const std::string* name;
    };
    std::vector<Slot> slots;
    for (const UniformBlock& b : reflection.uniformBlocks) slots.push_back({b.set, b.binding, &b.name});
    for (const SampledImage& i : reflection.sampledImages) slots.push_back({i.set, i.binding, &i.name});
    for (const StorageBlock& b : reflection.storageBlocks) slots.push_back({b.set, b.binding, &b.name});
    for (const StorageImage& i : reflection.storageImages) slots.push_back({i.set, i.binding, &i.name});
    for (size_t a = 0; a < slots.size(); ++a) {
        if (slots[a].set >= kMaxBindingSets || slots[a].binding >= kMaxBindingsPerSet)
            fail(ErrorCode::ShaderCompilation,
                 name + ":1: error: '" + *slots[a].name + "' is at (set " + std::to_string(slots[a].set) +
                     ", binding " + std::to_string(slots[a].binding) + "); Facet allows sets 0.." +
                     std::to_string(kMaxBindingSets - 1) + " and bindings 0.." +
                     std::to_string(kMaxBindingsPerSet - 1));
        for (size_t b = a + 1; b < slots.size(); ++b)
            if (slots[a].set == slots[b].set && slots[a].binding == slots[b].binding)
                fail(ErrorCode::ShaderCompilation, name + ":1: error: '" + *slots[a].name + "' and '" +
                                                       *slots[b].name + "' share (set " +
                                                       std::to_string(slots[a].set) + ", binding " +
                                                       std::to_string(slots[a].binding) + ")");
    }

    // OpenGL has one flat namespace per resource kind: number them in (set, binding) order.
    uint32_t next = 0;
    for (UniformBlock& b : reflection.uniformBlocks) b.glBinding = next++;
    next = 0;
    for (SampledImage& i : reflection.sampledImages) i.glBinding = next++;
    next = 0;
    for (StorageBlock& b : reflection.storageBlocks) b.glBinding = next++;
    if (reflection.pushConstants && !reflection.pushConstants->glUniforms())
        reflection.pushConstants->glBinding = next++;
    next = 0;
    for (StorageImage& i : reflection.storageImages) i.glBinding = next++;
    return reflection;
}

} // namespace facet::shader
