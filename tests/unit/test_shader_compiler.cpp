// glslang → SPIR-V → reflection and GLSL, on the real compilers.
#include "facet/error.hpp"
#include "facet/shader_compiler.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace facet;

namespace {

const std::string kShaderDir = FACET_TEST_SHADER_DIR;

ShaderCompiler memoryOnlyCompiler() {
    ShaderCompilerOptions options;
    options.includeDirs = {kShaderDir};
    options.cacheDir.clear();
    return ShaderCompiler(options);
}

std::string compileError(const std::string& source, const std::string& name = "inline.glsl") {
    ShaderCompiler compiler = memoryOnlyCompiler();
    try {
        compiler.compileSource(source, name, {}, ShaderTarget::Vulkan);
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::ShaderCompilation);
        return e.what();
    }
    FAIL("the shader compiled");
    return {};
}

} // namespace

TEST_CASE("both targets get SPIR-V, and OpenGL also gets GLSL 450 with flat bindings", "[compiler]") {
    ShaderCompiler compiler = memoryOnlyCompiler();
    const CompiledShader vk = compiler.compile(kShaderDir + "/uniforms.glsl", {}, ShaderTarget::Vulkan);
    const CompiledShader gl = compiler.compile(kShaderDir + "/uniforms.glsl", {}, ShaderTarget::OpenGL);
    REQUIRE(vk.stages.size() == 2);
    for (const ShaderStageCode& stage : vk.stages) {
        REQUIRE(stage.spirv.size() > 5);
        CHECK(stage.spirv[0] == 0x07230203u); // SPIR-V magic
        CHECK(stage.glsl.empty());
    }
    REQUIRE(gl.stages.size() == 2);
    const std::string& frag = gl.stages[1].glsl;
    CHECK(frag.rfind("#version 450", 0) == 0);
    // (set 0, binding 0) and (set 1, binding 2) become GL bindings 0 and 1, as the reflection says.
    const UniformBlock* material = gl.reflection.findUniformBlock("Material");
    const UniformBlock* frame = gl.reflection.findUniformBlock("Frame");
    REQUIRE(material);
    REQUIRE(frame);
    CHECK(material->glBinding == 0);
    CHECK(frame->glBinding == 1);
    CHECK(frag.find("layout(binding = 0, std140) uniform Material") != std::string::npos);
    CHECK(frag.find("layout(binding = 1, std140) uniform Frame") != std::string::npos);
    CHECK(material->stages == ShaderStageBits::Fragment);
    CHECK(vk.reflection == gl.reflection);
}

TEST_CASE("reflection lists inputs, textures, push constants and outputs", "[compiler][reflection]") {
    ShaderCompiler compiler = memoryOnlyCompiler();
    const CompiledShader shader =
        compiler.compile(kShaderDir + "/textured.glsl", {{"ARRAY"}, {"EXPLICIT_LOD"}}, ShaderTarget::OpenGL);
    const ShaderReflection& r = shader.reflection;
    REQUIRE(r.vertexInputs.size() == 2);
    CHECK(r.vertexInputs[0].name == "inPosition");
    CHECK(r.vertexInputs[1].location == 1);
    CHECK(r.vertexInputs[1].type.base == ShaderBaseType::Float);
    CHECK(r.vertexInputs[1].type.vecSize == 2);
    REQUIRE(r.sampledImages.size() == 1);
    CHECK(r.sampledImages[0].name == "image");
    CHECK(r.sampledImages[0].dimension == ImageDimension::Texture2DArray);
    CHECK(r.sampledImages[0].glBinding == 0);
    REQUIRE(r.pushConstants);
    CHECK(r.pushConstants->size == 8);
    CHECK(r.pushConstants->members.size() == 2);
    CHECK(r.pushConstants->members[1].name == "layer");
    CHECK(r.pushConstants->members[1].offset == 4);
    CHECK(r.colorOutputs == 1);
    // Scalars, vectors and 4-row matrices reach OpenGL as plain uniforms, set member by member.
    CHECK(r.pushConstants->glUniforms());
    CHECK(shader.stages[1].glsl.find("uniform Sampling facet_push;") != std::string::npos);
    // What glUniform* cannot take packed (a 3-row matrix's padded columns) comes through a read-only std430
    // storage block at the storage binding after every other storage block.
    const CompiledShader padded =
        compiler.compileSource("#shader vert\nlayout(push_constant) uniform Padded { mat3 basis; } padded;\n"
                               "void main() { gl_Position = vec4(padded.basis[0], 1.0); }\n",
                               "padded.glsl", {}, ShaderTarget::OpenGL);
    CHECK_FALSE(padded.reflection.pushConstants->glUniforms());
    CHECK(padded.reflection.pushConstants->glBinding == 0);
    CHECK(padded.stages[0].glsl.find("layout(binding = 0, std430) readonly buffer Padded") !=
          std::string::npos);
    const CompiledShader plain = compiler.compile(kShaderDir + "/textured.glsl", {}, ShaderTarget::OpenGL);
    CHECK(plain.reflection.sampledImages[0].dimension == ImageDimension::Texture2D);
    CHECK(plain.name == kShaderDir + "/textured.glsl");
}

TEST_CASE("compiler diagnostics point at the original file and line", "[compiler][errors]") {
    const std::string source = "#shader vert\nvoid main() {\n    gl_Position = vec4(1.0);\n}\n#shader frag\n"
                               "layout(location = 0) out vec4 c;\nvoid main() {\n    c = undefinedName;\n}\n";
    CHECK_THAT(compileError(source),
               Catch::Matchers::StartsWith("inline.glsl:8: error: 'undefinedName' : undeclared identifier"));

    // Through an include: the line in the included file, and lines in the main file after it.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "facet-compiler-test";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "broken.glsl") << "float ok() { return 1.0; }\nfloat bad() { return missing; }\n";
    std::ofstream(dir / "good.glsl") << "float fine() { return 1.0; }\n\n\n";
    std::ofstream(dir / "main.glsl")
        << "#include \"broken.glsl\"\n#shader vert\nvoid main() { gl_Position = vec4(ok()); }\n";
    std::ofstream(dir / "after.glsl")
        << "#include \"good.glsl\"\n#shader vert\nvoid main() {\n  gl_Position = vec4(nope);\n}\n";
    ShaderCompiler compiler = memoryOnlyCompiler();
    auto errorIn = [&](const std::string& file) -> std::string {
        try {
            compiler.compile(dir / file, {}, ShaderTarget::OpenGL);
        } catch (const Error& e) {
            return e.what();
        }
        return "compiled";
    };
    CHECK_THAT(errorIn("main.glsl"),
               Catch::Matchers::Contains((dir / "broken.glsl").string() + ":2: error: 'missing'"));
    CHECK_THAT(errorIn("after.glsl"),
               Catch::Matchers::Contains((dir / "after.glsl").string() + ":4: error: 'nope'"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("shaders Facet cannot bind are rejected with reasons", "[compiler][errors]") {
    CHECK_THAT(compileError("#shader vert\nlayout(push_constant) uniform P { mat4 a; mat4 b; mat4 c; } p;\n"
                            "void main() { gl_Position = p.a[0] + p.b[0] + p.c[0]; }\n"),
               Catch::Matchers::Contains("Facet allows 128"));
    CHECK_THAT(
        compileError(
            "#shader vert\nvoid main() { gl_Position = vec4(0); }\n#shader frag\n"
            "layout(set = 0, binding = 0) uniform texture2D t;\nlayout(set = 0, binding = 1) uniform sampler "
            "s;\n"
            "layout(location = 0) out vec4 c;\nvoid main() { c = texture(sampler2D(t, s), vec2(0)); }\n"),
        Catch::Matchers::Contains("use combined samplers"));
    CHECK_THAT(compileError("#shader vert\nvoid main() { gl_Position = vec4(0) }\n"),
               Catch::Matchers::StartsWith("inline.glsl:2: error:"));
}

TEST_CASE("fragment inputs the vertex stage does not write, or writes with another type, are errors",
          "[compiler][errors]") {
    const std::string vertex = "#shader vert\nlayout(location = 0) out vec3 vColor;\n"
                               "void main() { vColor = vec3(1); gl_Position = vec4(0); }\n#shader frag\n";
    CHECK_THAT(compileError(vertex +
                            "layout(location = 0) out vec4 c;\nlayout(location = 0) in vec4 vColor;\n"
                            "void main() { c = vColor; }\n"),
               Catch::Matchers::StartsWith("inline.glsl:6: error: linking the stages failed") &&
                   Catch::Matchers::Contains("vertex stage: \" vec3 vColor\"") &&
                   Catch::Matchers::Contains("fragment stage: \" vec4 vColor\""));
    // Under another name, the linker says nothing: Facet's own check compares the locations.
    CHECK_THAT(compileError(vertex + "layout(location = 0) out vec4 c;\nlayout(location = 0) in vec4 tint;\n"
                                     "void main() { c = tint; }\n"),
               Catch::Matchers::StartsWith("inline.glsl:6: error: fragment input 'tint' (location 0) is vec4 "
                                           "but the vertex stage writes vec3"));
    CHECK_THAT(
        compileError(vertex + "layout(location = 0) in vec3 vColor;\nlayout(location = 1) in vec2 vUv;\n"
                              "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(vColor, vUv.x); }\n"),
        Catch::Matchers::StartsWith(
            "inline.glsl:6: error: fragment input 'vUv' (location 1) is not written by the vertex stage"));
}

TEST_CASE("compute shaders reflect storage blocks, storage images, workgroup size and shared memory",
          "[compiler][reflection][compute]") {
    ShaderCompiler compiler = memoryOnlyCompiler();
    const std::string source = R"(// a compute shader
#shader comp
layout(local_size_x = 8, local_size_y = 4, local_size_z = 2) in;
struct Particle { vec4 position; vec4 velocity; };
layout(std430, set = 0, binding = 0) readonly buffer Input { uint count; Particle particles[]; } inputs;
layout(std430, set = 0, binding = 1) writeonly buffer Output { vec4 positions[]; };
layout(std430, set = 1, binding = 0) buffer Counters { uint hits[4]; } counters;
layout(set = 0, binding = 2, r32f) readonly uniform image2DArray heights;
layout(set = 0, binding = 3, rgba8) writeonly uniform imageCube sky;
layout(set = 0, binding = 4) uniform samplerCubeShadow shadow;
shared vec4 tile[8][4];
shared uint flags[16];
void main() {
    tile[gl_LocalInvocationID.x][gl_LocalInvocationID.y] = inputs.particles[0].position;
    flags[0] = 1u;
    positions[gl_LocalInvocationIndex] = tile[0][0] + imageLoad(heights, ivec3(0)).x +
                                         texture(shadow, vec4(1, 0, 0, 0.5));
    imageStore(sky, ivec3(0), vec4(1));
    atomicAdd(counters.hits[0], inputs.count + flags[0]);
}
)";
    for (ShaderTarget target : {ShaderTarget::Vulkan, ShaderTarget::OpenGL}) {
        const CompiledShader shader = compiler.compileSource(source, "compute.glsl", {}, target);
        const ShaderReflection& r = shader.reflection;
        REQUIRE(shader.stages.size() == 1);
        CHECK(shader.stages[0].stage == ShaderStage::Compute);
        CHECK(r.workgroupSize == std::array<uint32_t, 3>{8, 4, 2});
        CHECK(r.sharedMemoryBytes == 8 * 4 * 16 + 16 * 4);
        REQUIRE(r.storageBlocks.size() == 3);
        const StorageBlock* in = r.findStorageBlock("inputs");
        REQUIRE(in);
        CHECK(in->name == "Input");
        CHECK(in->size == 16); // the uint, padded to the struct array's 16-byte alignment
        CHECK(in->runtimeArrayStride == 32);
        CHECK(in->readable);
        CHECK_FALSE(in->writable);
        const StorageBlock* out = r.findStorageBlock("Output");
        REQUIRE(out);
        CHECK_FALSE(out->readable);
        CHECK(out->writable);
        CHECK(out->runtimeArrayStride == 16);
        const StorageBlock* counters = r.findStorageBlock("counters");
        REQUIRE(counters);
        CHECK(counters->set == 1);
        CHECK(counters->runtimeArrayStride == 0);
        CHECK(counters->size == 16);
        REQUIRE(r.storageImages.size() == 2);
        CHECK(r.storageImages[0].name == "heights");
        CHECK(r.storageImages[0].format == Format::R32_FLOAT);
        CHECK(r.storageImages[0].dimension == ImageDimension::Texture2DArray);
        CHECK_FALSE(r.storageImages[0].writable);
        CHECK(r.storageImages[1].format == Format::RGBA8_UNORM);
        CHECK(r.storageImages[1].dimension == ImageDimension::Cube);
        CHECK_FALSE(r.storageImages[1].readable);
        REQUIRE(r.sampledImages.size() == 1);
        CHECK(r.sampledImages[0].dimension == ImageDimension::Cube);
        CHECK(r.sampledImages[0].depthCompare);
        if (target == ShaderTarget::OpenGL) {
            // Each resource kind has its own flat GL namespace.
            CHECK(r.storageBlocks[0].glBinding == 0);
            CHECK(r.storageBlocks[2].glBinding == 2);
            CHECK(r.storageImages[1].glBinding == 1);
            CHECK(shader.stages[0].glsl.find("layout(binding = 2, std430) buffer Counters") !=
                  std::string::npos);
        }
    }
}

TEST_CASE("compute shaders Facet cannot bind are rejected with reasons", "[compiler][errors][compute]") {
    CHECK_THAT(compileError("#shader comp\nlayout(local_size_x = 1) in;\n"
                            "layout(set = 0, binding = 0) writeonly uniform image2D img;\n"
                            "void main() { imageStore(img, ivec2(0), vec4(1)); }\n"),
               Catch::Matchers::Contains("storage image 'img' needs one of the layout formats"));
    CHECK_THAT(compileError("#shader comp\nlayout(local_size_x = 1) in;\n"
                            "layout(std430, set = 4, binding = 0) buffer B { uint v; } b;\n"
                            "void main() { b.v = 1u; }\n"),
               Catch::Matchers::Contains("'B' is at (set 4, binding 0); Facet allows sets 0..3"));
    CHECK_THAT(compileError("#shader comp\nlayout(local_size_x = 1) in;\n"
                            "layout(std430, set = 0, binding = 0) buffer A { uint v; } a;\n"
                            "layout(set = 0, binding = 0) uniform U { uint w; } u;\n"
                            "void main() { a.v = u.w; }\n"),
               Catch::Matchers::Contains("share (set 0, binding 0)"));
    CHECK_THAT(compileError("#shader comp\nlayout(local_size_x = 1) in;\nvoid main() { undefined(); }\n",
                            "broken.glsl"),
               Catch::Matchers::StartsWith("broken.glsl:3: error:"));
    CHECK_THAT(compileError("#shader comp\nlayout(local_size_x = 1) in;\nvoid main() {}\n#shader frag\n"
                            "void main() {}\n"),
               Catch::Matchers::Contains("a compute shader cannot have other stages"));
}
