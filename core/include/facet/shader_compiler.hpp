// GLSL → SPIR-V (glslang) → reflection and GLSL 450 core (SPIRV-Cross), with an in-memory and on-disk cache.
#pragma once

#include "facet/shader_preprocessor.hpp"
#include "facet/shader_types.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace facet {

struct ShaderCompilerOptions {
    std::vector<std::filesystem::path> includeDirs;
    // Where compiled shaders persist between launches; empty disables the disk cache.
    std::filesystem::path cacheDir = defaultShaderCacheDir();

    // $FACET_SHADER_CACHE, else $XDG_CACHE_HOME/facet/shaders, else ~/.cache/facet/shaders.
    static std::filesystem::path defaultShaderCacheDir();
};

struct ShaderCacheStats {
    uint64_t memoryHits = 0;
    uint64_t diskHits = 0;
    uint64_t compiles = 0;
    uint64_t corruptEntries = 0; // disk entries rejected and recompiled
};

// A string naming the compilers that produced cached code; part of every cache key.
std::string shaderCompilerVersion();

class ShaderCompiler {
public:
    explicit ShaderCompiler(ShaderCompilerOptions options = {});
    ~ShaderCompiler();
    ShaderCompiler(ShaderCompiler&&) noexcept;
    ShaderCompiler& operator=(ShaderCompiler&&) noexcept;

    CompiledShader compile(const std::filesystem::path& file, const std::vector<ShaderDefine>& defines,
                           ShaderTarget target);
    CompiledShader compileSource(const std::string& source, const std::string& fileName,
                                 const std::vector<ShaderDefine>& defines, ShaderTarget target);

    const ShaderCacheStats& stats() const;
    const ShaderCompilerOptions& options() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace facet
