// facet-shaderc: compiles Facet shaders, one file or every shader of a folder with all its declared variants,
// for both targets. Prints diagnostics as FILE:LINE: and exits non-zero on any failure.
#include "command_line.hpp"
#include "facet/error.hpp"
#include "facet/shader_compiler.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Options {
    std::vector<std::filesystem::path> inputs;
    std::vector<facet::ShaderTarget> targets{facet::ShaderTarget::Vulkan, facet::ShaderTarget::OpenGL};
    facet::ShaderCompilerOptions compiler;
    std::vector<facet::ShaderDefine> defines;
    bool explicitDefines = false;
    bool printGlsl = false;
    bool printReflection = false;
};

Options parse(int argc, char** argv) {
    Options o;
    facet::samples::CommandLine line(
        "facet-shaderc", "compiles Facet shaders, one file or every shader of a folder with all its "
                         "declared variants, for both targets; prints diagnostics as FILE:LINE:");
    line.app()
        .add_option("inputs", o.inputs, "shader files, or folders searched for them")
        ->type_name("FILE.glsl|FOLDER")
        ->required();
    line.value<std::vector<facet::ShaderTarget>>(
        "--target", o.targets, "vulkan|opengl|all", "code to produce",
        [](const std::string& t) -> std::vector<facet::ShaderTarget> {
            if (t == "vulkan") return {facet::ShaderTarget::Vulkan};
            if (t == "opengl") return {facet::ShaderTarget::OpenGL};
            if (t == "all") return {facet::ShaderTarget::Vulkan, facet::ShaderTarget::OpenGL};
            facet::fail(facet::ErrorCode::InvalidArgument,
                        "--target: unknown target '" + t + "' (vulkan, opengl, all)");
        },
        "all");
    line.app()
        .add_option_function<std::vector<std::string>>(
            "-I",
            [&o](const std::vector<std::string>& dirs) {
                o.compiler.includeDirs.assign(dirs.begin(), dirs.end());
            },
            "extra include folder (repeatable)")
        ->type_name("DIR")
        ->allow_extra_args(false);
    line.app()
        .add_option_function<std::vector<std::string>>(
            "-D",
            [&o](const std::vector<std::string>& defines) {
                for (const std::string& d : defines) {
                    const auto eq = d.find('=');
                    o.defines.push_back(eq == std::string::npos
                                            ? facet::ShaderDefine{d}
                                            : facet::ShaderDefine{d.substr(0, eq), d.substr(eq + 1)});
                }
                o.explicitDefines = true;
            },
            "compile only this variant (repeatable; default: every declared variant)")
        ->type_name("NAME[=VALUE]")
        ->allow_extra_args(false);
    bool noCache = false;
    line.flag("--no-cache", noCache, "compile everything, neither reading nor writing the disk cache");
    std::string cache = o.compiler.cacheDir.string();
    line.text("--cache", cache, "DIR", "disk cache folder");
    line.flag("--print-glsl", o.printGlsl, "print the OpenGL GLSL of each stage");
    line.flag("--reflect", o.printReflection, "print each shader's reflection");
    line.parse(argc, argv);
    o.compiler.cacheDir = noCache ? std::filesystem::path() : std::filesystem::path(cache);
    return o;
}

// A file is a shader (rather than an include) when a line starts with a #shader marker.
bool isShaderSource(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        const auto start = line.find_first_not_of(" \t");
        if (start != std::string::npos && line.compare(start, 7, "#shader") == 0) return true;
    }
    return false;
}

std::vector<std::filesystem::path> collect(const std::vector<std::filesystem::path>& inputs) {
    std::vector<std::filesystem::path> files;
    for (const auto& input : inputs) {
        if (std::filesystem::is_directory(input)) {
            std::vector<std::filesystem::path> found;
            for (const auto& entry : std::filesystem::recursive_directory_iterator(input))
                if (entry.is_regular_file() && entry.path().extension() == ".glsl" &&
                    isShaderSource(entry.path()))
                    found.push_back(entry.path());
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else {
            files.push_back(input);
        }
    }
    return files;
}

// Every combination of features while there are at most 6 (64 variants); beyond that none, each alone, and
// all.
std::vector<std::vector<facet::ShaderDefine>> variantsOf(const std::vector<std::string>& features) {
    std::vector<std::vector<facet::ShaderDefine>> variants;
    if (features.size() <= 6) {
        for (uint32_t mask = 0; mask < (1u << features.size()); ++mask) {
            std::vector<facet::ShaderDefine> v;
            for (size_t i = 0; i < features.size(); ++i)
                if (mask & (1u << i)) v.push_back({features[i]});
            variants.push_back(std::move(v));
        }
        return variants;
    }
    variants.emplace_back();
    std::vector<facet::ShaderDefine> all;
    for (const auto& f : features) {
        variants.push_back({{f}});
        all.push_back({f});
    }
    variants.push_back(all);
    return variants;
}

void printReflection(const facet::ShaderReflection& r) {
    for (const auto& v : r.vertexInputs)
        std::printf("    input    location %u  %s\n", v.location, v.name.c_str());
    for (const auto& b : r.uniformBlocks) {
        std::printf("    uniform  set %u binding %u (gl %u)  %s, %u bytes\n", b.set, b.binding, b.glBinding,
                    b.name.c_str(), b.size);
        for (const auto& m : b.members)
            std::printf("               +%-4u %s (%u bytes)\n", m.offset, m.name.c_str(), m.size);
    }
    for (const auto& s : r.sampledImages)
        std::printf("    texture  set %u binding %u (gl unit %u)  %s (%s)\n", s.set, s.binding, s.glBinding,
                    s.name.c_str(), facet::toString(s.dimension));
    for (const auto& b : r.storageBlocks)
        std::printf("    storage  set %u binding %u (gl %u)  %s, %u bytes%s%s\n", b.set, b.binding,
                    b.glBinding, b.name.c_str(), b.size,
                    b.runtimeArrayStride
                        ? (" + " + std::to_string(b.runtimeArrayStride) + " per element").c_str()
                        : "",
                    !b.writable   ? ", readonly"
                    : !b.readable ? ", writeonly"
                                  : "");
    for (const auto& i : r.storageImages)
        std::printf("    image    set %u binding %u (gl unit %u)  %s (%s, %s)%s\n", i.set, i.binding,
                    i.glBinding, i.name.c_str(), facet::toString(i.dimension),
                    std::string(facet::toString(i.format)).c_str(),
                    !i.writable   ? ", readonly"
                    : !i.readable ? ", writeonly"
                                  : "");
    if (r.pushConstants)
        std::printf("    push constants: %u bytes (gl binding %u)\n", r.pushConstants->size,
                    r.pushConstants->glBinding);
    if (r.workgroupSize[0])
        std::printf("    workgroup: %u x %u x %u, %u bytes shared\n", r.workgroupSize[0], r.workgroupSize[1],
                    r.workgroupSize[2], r.sharedMemoryBytes);
    else
        std::printf("    colour outputs: %u\n", r.colorOutputs);
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options options = parse(argc, argv);
        facet::ShaderCompiler compiler(options.compiler);
        facet::ShaderPreprocessor preprocessor(options.compiler.includeDirs);
        int failures = 0, compiled = 0;
        for (const auto& file : collect(options.inputs)) {
            try {
                std::vector<std::vector<facet::ShaderDefine>> variants{options.defines};
                if (!options.explicitDefines)
                    variants = variantsOf(preprocessor.preprocess(file, {}).features);
                for (const auto& defines : variants)
                    for (facet::ShaderTarget target : options.targets) {
                        const facet::CompiledShader shader = compiler.compile(file, defines, target);
                        ++compiled;
                        if (options.printReflection && target == options.targets.front()) {
                            std::printf("%s\n", shader.name.c_str());
                            printReflection(shader.reflection);
                        }
                        if (options.printGlsl && target == facet::ShaderTarget::OpenGL)
                            for (const auto& stage : shader.stages)
                                std::printf("// %s, %s stage\n%s\n", shader.name.c_str(),
                                            facet::toString(stage.stage), stage.glsl.c_str());
                    }
                std::printf("%s: %zu variant(s) x %zu target(s) ok\n", file.string().c_str(), variants.size(),
                            options.targets.size());
            } catch (const facet::Error& e) {
                std::fprintf(stderr, "%s\n", e.what());
                ++failures;
            }
        }
        const facet::ShaderCacheStats& stats = compiler.stats();
        std::printf(
            "facet-shaderc: %d compiled (%llu from the disk cache, %llu compiled now), %d file(s) failed\n",
            compiled, static_cast<unsigned long long>(stats.diskHits),
            static_cast<unsigned long long>(stats.compiles), failures);
        return failures ? 1 : 0;
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-shaderc: %s\n", e.what());
        return 2;
    }
}
