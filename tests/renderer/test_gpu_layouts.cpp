// The renderer's CPU mirrors of its shader blocks (renderer/src/gpu_layouts.hpp) against the blocks the
// shaders declare, member by member, through reflection: a member moved, resized or retyped on one side only
// fails here with the block and the member named, before any picture goes wrong.
#include "facet/shader_compiler.hpp"
#include "gpu_layouts.hpp"

#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdint>
#include <sstream>

using namespace facet;
using namespace facet::renderer::detail;

namespace {

struct Field {
    const char* name;
    size_t offset;
    size_t size;
};
// offsetof needs standard-layout types; the mirrors are made of glm vectors and matrices only.
#define FACET_FIELD(Struct, member)                                                                          \
    Field {                                                                                                  \
#member, offsetof(Struct, member), sizeof(Struct::member)                                            \
    }

struct Mirror {
    std::string shader;
    std::vector<ShaderDefine> defines;
    std::string block;
    size_t size;               // sizeof the C++ struct; for a storage block, of one runtime-array element
    std::vector<Field> fields; // empty for a storage block of a runtime array
};

std::vector<Mirror> mirrors() {
    const std::vector<ShaderDefine> lit{{"SHADOWS"}, {"IMAGE_BASED_LIGHTING"}};
    return {
        {"pbr.glsl",
         lit,
         "Camera",
         sizeof(CameraData),
         {FACET_FIELD(CameraData, viewProjection), FACET_FIELD(CameraData, cameraPosition)}},
        {"pbr.glsl",
         lit,
         "Lighting",
         sizeof(LightingData),
         {FACET_FIELD(LightingData, ambient), FACET_FIELD(LightingData, environment),
          FACET_FIELD(LightingData, bruteForce), FACET_FIELD(LightingData, lights)}},
        {"pbr.glsl",
         lit,
         "Shadows",
         sizeof(ShadowData),
         {FACET_FIELD(ShadowData, matrices), FACET_FIELD(ShadowData, layerTexel),
          FACET_FIELD(ShadowData, cascadeSplits), FACET_FIELD(ShadowData, viewDepthRow),
          FACET_FIELD(ShadowData, params)}},
        {"pbr.glsl",
         lit,
         "MaterialParams",
         sizeof(MaterialData),
         {FACET_FIELD(MaterialData, baseColorFactor), FACET_FIELD(MaterialData, emissive),
          FACET_FIELD(MaterialData, factors), FACET_FIELD(MaterialData, alpha),
          FACET_FIELD(MaterialData, texCoordSets), FACET_FIELD(MaterialData, texCoordSets2),
          FACET_FIELD(MaterialData, texCoordSets3), FACET_FIELD(MaterialData, texCoordSets4),
          FACET_FIELD(MaterialData, dielectric), FACET_FIELD(MaterialData, clearcoat),
          FACET_FIELD(MaterialData, sheen), FACET_FIELD(MaterialData, transmission),
          FACET_FIELD(MaterialData, absorption), FACET_FIELD(MaterialData, uvTransforms)}},
        {"pbr.glsl", lit, "Objects", sizeof(ObjectData), {}},
        {"pbr.glsl", lit, "Instances", sizeof(uint32_t), {}},
        {"sky.glsl",
         {},
         "Sky",
         sizeof(SkyData),
         {FACET_FIELD(SkyData, inverseViewProjection), FACET_FIELD(SkyData, params)}},
        {"tonemap.glsl", {}, "Display", sizeof(DisplayData), {FACET_FIELD(DisplayData, exposure)}},
    };
}

// Every difference between the reflected members and the mirror's, one line each; "" when they agree.
std::string compare(const std::vector<BlockMember>& reflected, uint32_t size, const Mirror& m) {
    std::ostringstream out;
    if (size != m.size) out << "block size: the shader's is " << size << ", sizeof is " << m.size << "\n";
    if (reflected.size() != m.fields.size())
        out << "members: the shader has " << reflected.size() << ", the struct " << m.fields.size() << "\n";
    for (size_t i = 0; i < std::min(reflected.size(), m.fields.size()); ++i) {
        const BlockMember& r = reflected[i];
        const Field& f = m.fields[i];
        if (r.name != f.name)
            out << "member " << i << ": '" << r.name << "' in the shader, '" << f.name << "' in C++\n";
        if (r.offset != f.offset)
            out << "member '" << r.name << "': offset " << r.offset << " in the shader, " << f.offset
                << " in C++\n";
        if (r.size != f.size)
            out << "member '" << r.name << "': " << r.size << " bytes in the shader, " << f.size
                << " in C++\n";
        // An array's stride: std140 rounds its elements up to 16 bytes, which the C++ element must match.
        if (r.type.arraySize > 1 && r.size % r.type.arraySize == 0 && f.size % r.type.arraySize == 0 &&
            r.size / r.type.arraySize != f.size / r.type.arraySize)
            out << "member '" << r.name << "': array stride " << r.size / r.type.arraySize
                << " in the shader, " << f.size / r.type.arraySize << " in C++\n";
    }
    return out.str();
}

} // namespace

TEST_CASE("the renderer's CPU mirrors lay out every shader block as the shaders do", "[renderer][layouts]") {
    ShaderCompilerOptions options;
    options.includeDirs = {std::string(FACET_SOURCE_DIR) + "/shaders"};
    options.cacheDir.clear();
    ShaderCompiler compiler(options);
    for (const ShaderTarget target : {ShaderTarget::Vulkan, ShaderTarget::OpenGL})
        for (const Mirror& m : mirrors()) {
            INFO(toString(target) << ": block '" << m.block << "' of " << m.shader);
            const CompiledShader shader =
                compiler.compile(std::string(FACET_SOURCE_DIR) + "/shaders/" + m.shader, m.defines, target);
            const ShaderReflection& r = shader.reflection;
            if (const UniformBlock* block = r.findUniformBlock(m.block)) {
                CHECK(compare(block->members, block->size, m) == "");
            } else {
                const StorageBlock* storage = r.findStorageBlock(m.block);
                REQUIRE(storage);
                CHECK(storage->size == 0);
                CHECK(storage->runtimeArrayStride == m.size);
            }
        }
}
