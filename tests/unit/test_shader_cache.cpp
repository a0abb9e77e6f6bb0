// The shader cache: memory and disk hits, misses on any change of input, and corrupt entries recompiled.
#include "facet/shader_compiler.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace facet;

namespace {

ShaderCompiler compilerWithCache(const std::filesystem::path& dir) {
    ShaderCompilerOptions options;
    options.includeDirs = {FACET_TEST_SHADER_DIR};
    options.cacheDir = dir;
    return ShaderCompiler(options);
}

const std::string kSolid = std::string(FACET_TEST_SHADER_DIR) + "/solid.glsl";
const std::string kTextured = std::string(FACET_TEST_SHADER_DIR) + "/textured.glsl";

std::vector<std::filesystem::path> entries(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
    return files;
}

} // namespace

TEST_CASE("a second compile hits memory, a second launch hits the disk", "[cache]") {
    test::TempDir dir("cache-test");
    CompiledShader first;
    {
        ShaderCompiler compiler = compilerWithCache(dir.path);
        first = compiler.compile(kSolid, {}, ShaderTarget::OpenGL);
        CHECK(compiler.stats().compiles == 1);
        const CompiledShader again = compiler.compile(kSolid, {}, ShaderTarget::OpenGL);
        CHECK(compiler.stats().memoryHits == 1);
        CHECK(again == first);
    }
    REQUIRE(entries(dir.path).size() == 1);
    ShaderCompiler relaunched = compilerWithCache(dir.path);
    const CompiledShader fromDisk = relaunched.compile(kSolid, {}, ShaderTarget::OpenGL);
    CHECK(relaunched.stats().diskHits == 1);
    CHECK(relaunched.stats().compiles == 0);
    CHECK(fromDisk == first);
}

TEST_CASE("changing target, defines or source misses the cache", "[cache]") {
    test::TempDir dir("cache-test");
    ShaderCompiler compiler = compilerWithCache(dir.path);
    compiler.compile(kTextured, {}, ShaderTarget::OpenGL);
    compiler.compile(kTextured, {}, ShaderTarget::Vulkan);
    compiler.compile(kTextured, {{"ARRAY"}}, ShaderTarget::OpenGL);
    const std::string source = "#shader vert\nvoid main() { gl_Position = vec4(1.0); }\n";
    compiler.compileSource(source, "a.glsl", {}, ShaderTarget::OpenGL);
    compiler.compileSource(source + "\n", "a.glsl", {}, ShaderTarget::OpenGL);
    CHECK(compiler.stats().compiles == 5);
    CHECK(compiler.stats().memoryHits == 0);
    CHECK(entries(dir.path).size() == 5);
    // The same text under another file name is the same code: a hit, reported under its own name.
    const CompiledShader other = compiler.compileSource(source, "b.glsl", {}, ShaderTarget::OpenGL);
    CHECK(compiler.stats().memoryHits == 1);
    CHECK(other.name == "b.glsl");
}

TEST_CASE("corrupt or truncated disk entries are detected and recompiled", "[cache]") {
    test::TempDir dir("cache-test");
    CompiledShader original;
    {
        ShaderCompiler compiler = compilerWithCache(dir.path);
        original = compiler.compile(kSolid, {}, ShaderTarget::Vulkan);
    }
    const std::filesystem::path entry = entries(dir.path).at(0);
    const auto size = std::filesystem::file_size(entry);
    auto corruptAndReload = [&](const std::function<void()>& corrupt) {
        corrupt();
        ShaderCompiler compiler = compilerWithCache(dir.path);
        const CompiledShader reloaded = compiler.compile(kSolid, {}, ShaderTarget::Vulkan);
        CHECK(compiler.stats().corruptEntries == 1);
        CHECK(compiler.stats().compiles == 1);
        CHECK(compiler.stats().diskHits == 0);
        CHECK(reloaded == original);
        REQUIRE(std::filesystem::file_size(entry) == size); // rewritten whole
    };
    SECTION("a flipped payload byte") {
        corruptAndReload([&] {
            std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
            f.seekg(static_cast<std::streamoff>(size - 10));
            char c;
            f.read(&c, 1);
            f.seekp(static_cast<std::streamoff>(size - 10));
            c = static_cast<char>(c ^ 0x5a);
            f.write(&c, 1);
        });
    }
    SECTION("a truncated file") {
        corruptAndReload([&] { std::filesystem::resize_file(entry, size / 2); });
    }
    SECTION("a file of another format") {
        corruptAndReload(
            [&] { std::ofstream(entry, std::ios::binary | std::ios::trunc) << "not a shader cache entry"; });
    }
}

TEST_CASE("an empty cache folder setting disables the disk cache", "[cache]") {
    ShaderCompilerOptions options;
    options.cacheDir.clear();
    ShaderCompiler compiler(options);
    compiler.compile(kSolid, {}, ShaderTarget::OpenGL);
    CHECK(compiler.stats().compiles == 1);
    ShaderCompiler second(options);
    second.compile(kSolid, {}, ShaderTarget::OpenGL);
    CHECK(second.stats().compiles == 1);
    CHECK(second.stats().diskHits == 0);
}

TEST_CASE("compute shaders with storage resources come back from the disk cache whole", "[cache][compute]") {
    test::TempDir dir("cache-compute");
    const std::filesystem::path histogram =
        std::filesystem::path(FACET_TEST_SHADER_DIR) / "compute_histogram.glsl";
    const std::filesystem::path image = std::filesystem::path(FACET_TEST_SHADER_DIR) / "compute_image.glsl";
    for (ShaderTarget target : {ShaderTarget::Vulkan, ShaderTarget::OpenGL})
        for (const auto& file : {histogram, image}) {
            CompiledShader first;
            {
                ShaderCompiler compiler = compilerWithCache(dir.path);
                first = compiler.compile(file, {}, target);
            }
            ShaderCompiler relaunched = compilerWithCache(dir.path);
            const CompiledShader fromDisk = relaunched.compile(file, {}, target);
            CHECK(relaunched.stats().diskHits == 1);
            CHECK(fromDisk == first);
            CHECK((fromDisk.reflection.storageBlocks.size() + fromDisk.reflection.storageImages.size()) > 0);
            CHECK(fromDisk.reflection.workgroupSize[0] > 0);
        }
}
