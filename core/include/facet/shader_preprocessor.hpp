// Splits a Facet shader source into stages, resolves #include and injects variant defines, keeping a map
// from every output line back to the original file and line.
#pragma once

#include "facet/shader_types.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace facet {

struct SourceLocation {
    std::string file;
    uint32_t line = 0;
};

struct PreprocessedStage {
    ShaderStage stage = ShaderStage::Vertex;
    std::string text;                    // complete GLSL, starting with #version 450
    std::vector<SourceLocation> lineMap; // lineMap[k] is where output line k+1 came from

    // "file:line" of an output line; the preamble maps to "<facet preamble>".
    SourceLocation locate(uint32_t outputLine) const;
};

struct PreprocessedShader {
    std::vector<PreprocessedStage> stages;
    std::vector<std::string> features;     // names declared with `#feature NAME`, in order
    std::vector<std::string> dependencies; // every file read, the main file first
};

using FileReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;

// The syntax (docs/shaders.md):
//   text before the first `#shader` marker is shared by every stage;
//   `#shader vert|frag|comp` starts a stage; `#include "file"` inserts a file (relative to the including
//   file, then to each include directory); `#pragma once` includes a file once per stage; `#feature NAME`
//   declares a variant define. Every define passed in must be a declared feature.
class ShaderPreprocessor {
public:
    explicit ShaderPreprocessor(std::vector<std::filesystem::path> includeDirs = {}, FileReader reader = {});

    PreprocessedShader preprocess(const std::filesystem::path& file,
                                  const std::vector<ShaderDefine>& defines) const;
    PreprocessedShader preprocessSource(const std::string& source, const std::string& fileName,
                                        const std::vector<ShaderDefine>& defines) const;

private:
    std::vector<std::filesystem::path> includeDirs_;
    FileReader reader_;
};

} // namespace facet
