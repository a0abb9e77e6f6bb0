// facet-shaderc: compiles Facet shaders, one file or every shader of a folder with all its declared variants,
// for both targets. Prints diagnostics as FILE:LINE: and exits non-zero on any failure.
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

void usage() {
    std::printf(
        "usage: facet-shaderc [options] FILE.glsl|FOLDER...\n"
        "  --target vulkan|opengl|all   code to produce (default: all)\n"
        "  -I DIR                       extra include folder\n"
        "  -D NAME[=VALUE]              compile only this variant (repeatable); default: every declared "
        "variant\n"
        "  --no-cache                   compile everything, neither reading nor writing the disk cache\n"
        "  --cache DIR                  disk cache folder (default: %s)\n"
        "  --print-glsl                 print the OpenGL GLSL of each stage\n"
        "  --reflect                    print each shader's reflection\n",
        facet::ShaderCompilerOptions::defaultShaderCacheDir().string().c_str());
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) facet::fail(facet::ErrorCode::InvalidArgument, arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--target") {
            const std::string t = value();
            if (t == "vulkan")
                o.targets = {facet::ShaderTarget::Vulkan};
            else if (t == "opengl")
                o.targets = {facet::ShaderTarget::OpenGL};
            else if (t != "all")
                facet::fail(facet::ErrorCode::InvalidArgument,
                            "unknown target '" + t + "' (vulkan, opengl, all)");
        } else if (arg == "-I") {
            o.compiler.includeDirs.push_back(value());
        } else if (arg == "-D") {
            const std::string d = value();
            const auto eq = d.find('=');
            o.defines.push_back(eq == std::string::npos
                                    ? facet::ShaderDefine{d}
                                    : facet::ShaderDefine{d.substr(0, eq), d.substr(eq + 1)});
            o.explicitDefines = true;
        } else if (arg == "--no-cache") {
            o.compiler.cacheDir.clear();
        } else if (arg == "--cache") {
            o.compiler.cacheDir = value();
        } else if (arg == "--print-glsl") {
            o.printGlsl = true;
        } else if (arg == "--reflect") {
            o.printReflection = true;
        } else if (arg == "--help" || arg == "-h") {
            usage();
            std::exit(0);
        } else if (!arg.empty() && arg[0] == '-') {
            facet::fail(facet::ErrorCode::InvalidArgument, "unknown option '" + arg + "' (see --help)");
        } else {
            o.inputs.emplace_back(arg);
        }
    }
    if (o.inputs.empty())
        facet::fail(facet::ErrorCode::InvalidArgument, "no shader file or folder given (see --help)");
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
