#include "facet/detail/cache_file.hpp"
#include "facet/error.hpp"
#include "facet/log.hpp"
#include "facet/shader_compiler.hpp"
#include "shader_stages.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glslang/build_info.h>
#include <map>
#include <sstream>
#include <system_error>

namespace facet {
namespace {

constexpr detail::CacheMagic kMagic = {'F', 'C', 'T', 'S', 'H', 'D', 'R', '1'};

std::string describe(const std::string& file, const std::vector<ShaderDefine>& defines) {
    std::string name = file;
    for (const ShaderDefine& d : defines)
        name += (&d == &defines.front() ? " [" : " ") + d.name + (d.value == "1" ? "" : "=" + d.value);
    if (!defines.empty()) name += "]";
    return name;
}

} // namespace

std::filesystem::path ShaderCompilerOptions::defaultShaderCacheDir() {
    if (const char* dir = std::getenv("FACET_SHADER_CACHE")) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "facet" / "shaders";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "facet" / "shaders";
    return {};
}

std::string shaderCompilerVersion() {
    return "facet-shaders-4 glslang-" + std::to_string(GLSLANG_VERSION_MAJOR) + "." +
           std::to_string(GLSLANG_VERSION_MINOR) + "." + std::to_string(GLSLANG_VERSION_PATCH) +
           " spirv-cross-" FACET_SPIRV_CROSS_VERSION;
}

struct ShaderCompiler::State {
    ShaderCompilerOptions options;
    ShaderPreprocessor preprocessor;
    std::map<std::string, CompiledShader> memory;
    ShaderCacheStats stats;

    explicit State(ShaderCompilerOptions o) : options(std::move(o)), preprocessor(options.includeDirs) {}

    std::optional<CompiledShader> loadFromDisk(const std::string& key) {
        if (options.cacheDir.empty()) return std::nullopt;
        const std::filesystem::path path = options.cacheDir / (key + ".bin");
        const detail::CacheEntry entry = detail::readCacheFile(path, kMagic, key);
        if (entry.status == detail::CacheEntry::Status::Missing) return std::nullopt;
        std::optional<CompiledShader> shader;
        if (entry.status == detail::CacheEntry::Status::Valid) shader = shader::deserialize(entry.payload);
        if (!shader) {
            ++stats.corruptEntries;
            log(LogLevel::Warning, "shader cache entry " + path.string() + " is corrupt; recompiling");
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
        return shader;
    }

    void storeOnDisk(const std::string& key, const CompiledShader& shader) {
        if (options.cacheDir.empty()) return;
        const std::filesystem::path path = options.cacheDir / (key + ".bin");
        if (!detail::writeCacheFile(path, kMagic, key, shader::serialize(shader)))
            log(LogLevel::Warning, "cannot write shader cache entry " + path.string());
    }

    CompiledShader compile(const PreprocessedShader& pre, const std::string& name, ShaderTarget target) {
        detail::ContentHash hash;
        hash.add(shaderCompilerVersion());
        hash.add(toString(target));
        for (const PreprocessedStage& stage : pre.stages) {
            hash.add(toString(stage.stage));
            hash.add(stage.text);
        }
        const std::string key = hash.hex();

        if (auto it = memory.find(key); it != memory.end()) {
            ++stats.memoryHits;
            CompiledShader hit = it->second;
            hit.name = name;
            return hit;
        }
        CompiledShader result;
        if (std::optional<CompiledShader> cached = loadFromDisk(key)) {
            ++stats.diskHits;
            result = std::move(*cached);
        } else {
            const std::vector<std::vector<uint32_t>> spirv = shader::compileToSpirv(pre, name);
            result.target = target;
            result.reflection = shader::reflect(pre.stages, spirv, name);
            for (size_t i = 0; i < pre.stages.size(); ++i) {
                ShaderStageCode code;
                code.stage = pre.stages[i].stage;
                code.spirv = spirv[i];
                if (target == ShaderTarget::OpenGL)
                    code.glsl = shader::crossCompileToGlsl(spirv[i], result.reflection);
                result.stages.push_back(std::move(code));
            }
            ++stats.compiles;
            storeOnDisk(key, result);
        }
        result.name = name;
        memory.emplace(key, result);
        return result;
    }
};

ShaderCompiler::ShaderCompiler(ShaderCompilerOptions options)
    : state_(std::make_unique<State>(std::move(options))) {}
ShaderCompiler::~ShaderCompiler() = default;
ShaderCompiler::ShaderCompiler(ShaderCompiler&&) noexcept = default;
ShaderCompiler& ShaderCompiler::operator=(ShaderCompiler&&) noexcept = default;

CompiledShader ShaderCompiler::compile(const std::filesystem::path& file,
                                       const std::vector<ShaderDefine>& defines, ShaderTarget target) {
    const PreprocessedShader pre = state_->preprocessor.preprocess(file, defines);
    return state_->compile(pre, describe(file.string(), defines), target);
}

CompiledShader ShaderCompiler::compileSource(const std::string& source, const std::string& fileName,
                                             const std::vector<ShaderDefine>& defines, ShaderTarget target) {
    const PreprocessedShader pre = state_->preprocessor.preprocessSource(source, fileName, defines);
    return state_->compile(pre, describe(fileName, defines), target);
}

const ShaderCacheStats& ShaderCompiler::stats() const {
    return state_->stats;
}
const ShaderCompilerOptions& ShaderCompiler::options() const {
    return state_->options;
}

} // namespace facet
