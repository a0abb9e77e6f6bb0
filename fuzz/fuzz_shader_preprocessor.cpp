// libFuzzer target: the shader preprocessor on arbitrary sources. NUL bytes split the input into a main
// file and up to three include files; every #include resolves to one of them (by a hash of its name), so
// include chains, cycles and markers in included files are all reachable. A source that preprocesses is
// run again with each feature it declares defined. Beyond crashes, it fails on an exception that is not
// facet::Error and on a line map that does not cover every output line.
#include "facet/error.hpp"
#include "facet/shader_preprocessor.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "fuzz_shader_preprocessor: %s\n", what.c_str());
    std::abort();
}

void checkLineMaps(const facet::PreprocessedShader& shader) {
    for (const facet::PreprocessedStage& stage : shader.stages) {
        if (stage.text.rfind("#version 450\n", 0) != 0) broken("a stage that does not start with #version 450");
        const auto lines = size_t(std::count(stage.text.begin(), stage.text.end(), '\n'));
        if (stage.lineMap.size() != lines)
            broken("a line map of " + std::to_string(stage.lineMap.size()) + " entries for " +
                   std::to_string(lines) + " lines");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> files(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0 && files.size() < 4)
            files.emplace_back();
        else
            files.back() += char(data[i]);
    }
    const facet::FileReader reader = [&](const std::filesystem::path& path) -> std::optional<std::string> {
        const std::string name = path.filename().string();
        if (name == "main.glsl") return files[0];
        if (files.size() == 1) return std::nullopt;
        return files[1 + std::hash<std::string>{}(name) % (files.size() - 1)];
    };
    const facet::ShaderPreprocessor preprocessor({}, reader);
    try {
        const facet::PreprocessedShader shader = preprocessor.preprocess("main.glsl", {});
        checkLineMaps(shader);
        if (shader.features.empty()) return 0;
        std::vector<facet::ShaderDefine> defines;
        for (const std::string& feature : shader.features) defines.push_back({feature, "1"});
        checkLineMaps(preprocessor.preprocess("main.glsl", defines));
    } catch (const facet::Error&) {
        // Every malformed source is an Error; its text is checked by the unit tests.
    }
    return 0;
}
