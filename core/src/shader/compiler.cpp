#include "facet/error.hpp"
#include "facet/log.hpp"
#include "facet/shader_compiler.hpp"
#include "shader_stages.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glslang/build_info.h>
#include <map>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace facet {
namespace {

// Two independent 64-bit FNV-1a hashes (different offset bases) make a 128-bit key; collisions are then
// practically impossible, and the entry still stores its key to reject a mismatched file.
struct Hash128 {
    uint64_t a = 0xcbf29ce484222325ull;
    uint64_t b = 0x84222325cbf29ce4ull;
    void add(std::string_view s) {
        for (unsigned char c : s) {
            a = (a ^ c) * 0x100000001b3ull;
            b = (b ^ c) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
        }
        a = (a ^ 0xff) * 0x100000001b3ull; // separator, so that ("ab","c") differs from ("a","bc")
        b = (b ^ 0xff) * 0x100000001b3ull;
    }
    std::string hex() const {
        char text[33];
        std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                      static_cast<unsigned long long>(b));
        return text;
    }
};

uint64_t checksum(const std::vector<uint8_t>& bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (uint8_t c : bytes) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

constexpr char kMagic[8] = {'F', 'C', 'T', 'S', 'H', 'D', 'R', '1'};

std::vector<uint8_t> readAll(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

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
    return "facet-shaders-3 glslang-" + std::to_string(GLSLANG_VERSION_MAJOR) + "." +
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
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return std::nullopt;
        const std::vector<uint8_t> bytes = readAll(path);
        // magic, key (32 hex chars), checksum (8 bytes), payload
        constexpr size_t header = sizeof kMagic + 32 + 8;
        std::optional<CompiledShader> shader;
        if (bytes.size() > header && std::equal(kMagic, kMagic + 8, bytes.begin()) &&
            std::string(bytes.begin() + 8, bytes.begin() + 40) == key) {
            uint64_t storedSum = 0;
            std::memcpy(&storedSum, bytes.data() + 40, 8);
            const std::vector<uint8_t> payload(bytes.begin() + header, bytes.end());
            if (checksum(payload) == storedSum) shader = shader::deserialize(payload);
        }
        if (!shader) {
            ++stats.corruptEntries;
            log(LogLevel::Warning, "shader cache entry " + path.string() + " is corrupt; recompiling");
            std::filesystem::remove(path, ec);
        }
        return shader;
    }

    void storeOnDisk(const std::string& key, const CompiledShader& shader) {
        if (options.cacheDir.empty()) return;
        std::error_code ec;
        std::filesystem::create_directories(options.cacheDir, ec);
        const std::vector<uint8_t> payload = shader::serialize(shader);
        const uint64_t sum = checksum(payload);
        // Written under a unique temporary name, then renamed: readers never see half a file.
        const std::filesystem::path path = options.cacheDir / (key + ".bin");
        const std::filesystem::path temp = options.cacheDir / (key + ".tmp" + std::to_string(::getpid()));
        {
            std::ofstream out(temp, std::ios::binary);
            out.write(kMagic, sizeof kMagic);
            out.write(key.data(), static_cast<std::streamsize>(key.size()));
            out.write(reinterpret_cast<const char*>(&sum), 8);
            out.write(reinterpret_cast<const char*>(payload.data()),
                      static_cast<std::streamsize>(payload.size()));
            if (!out) {
                log(LogLevel::Warning, "cannot write shader cache entry " + temp.string());
                out.close();
                std::filesystem::remove(temp, ec);
                return;
            }
        }
        std::filesystem::rename(temp, path, ec);
        if (ec) std::filesystem::remove(temp, ec);
    }

    CompiledShader compile(const PreprocessedShader& pre, const std::string& name, ShaderTarget target) {
        Hash128 hash;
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
