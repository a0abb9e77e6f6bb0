#include "facet/error.hpp"
#include "facet/shader_preprocessor.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace facet {
namespace {

struct SourceLine {
    std::string text;
    SourceLocation location;
};

[[noreturn]] void errorAt(const SourceLocation& at, const std::string& message) {
    fail(ErrorCode::ShaderCompilation, at.file + ":" + std::to_string(at.line) + ": error: " + message);
}

std::vector<SourceLine> splitLines(const std::string& text, const std::string& file) {
    std::vector<SourceLine> lines;
    std::istringstream stream(text);
    std::string line;
    uint32_t number = 0;
    while (std::getline(stream, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back({line, {file, ++number}});
    }
    return lines;
}

std::string_view trimmed(std::string_view s) {
    const auto begin = s.find_first_not_of(" \t");
    if (begin == std::string_view::npos) return {};
    const auto end = s.find_last_not_of(" \t");
    return s.substr(begin, end - begin + 1);
}

// For "#name rest", returns "rest" when the line is that directive (spaces allowed after '#').
std::optional<std::string_view> directive(std::string_view line, std::string_view name) {
    std::string_view t = trimmed(line);
    if (t.empty() || t.front() != '#') return std::nullopt;
    t = trimmed(t.substr(1));
    if (t.substr(0, name.size()) != name) return std::nullopt;
    std::string_view rest = t.substr(name.size());
    if (!rest.empty() && rest.front() != ' ' && rest.front() != '\t') return std::nullopt;
    return trimmed(rest);
}

bool isIdentifier(std::string_view s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s.front()))) return false;
    return std::all_of(s.begin(), s.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::optional<std::string> readFromDisk(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Includes without #pragma once can multiply: three files each including the next 100 times expand to
// a million copies. Real stages have a few thousand lines.
constexpr size_t kMaxStageLines = size_t(1) << 18;
// Cycles are found by path, but a path can differ at each level and still name the same file again
// (through a symbolic link to a parent folder, say).
constexpr size_t kMaxIncludeDepth = 64;

struct Section {
    std::optional<ShaderStage> stage; // nullopt: the shared part before the first marker
    std::vector<SourceLine> lines;
};

class Expander {
public:
    Expander(const std::vector<std::filesystem::path>& includeDirs, const FileReader& reader,
             std::vector<std::string>& features, std::vector<std::string>& dependencies)
        : includeDirs_(includeDirs), reader_(reader), features_(features), dependencies_(dependencies) {}

    // Appends `lines` of `file` to `out`, expanding includes; `once` holds the files with `#pragma once`
    // seen.
    void expand(const std::vector<SourceLine>& lines, const std::filesystem::path& file,
                std::vector<SourceLine>& out, std::set<std::filesystem::path>& once) {
        stack_.push_back(file);
        for (const SourceLine& line : lines) {
            if (auto arg = directive(line.text, "include")) {
                includeFile(*arg, line.location, file, out, once);
            } else if (directive(line.text, "pragma") && trimmed(*directive(line.text, "pragma")) == "once") {
                once.insert(file);
            } else if (auto name = directive(line.text, "feature")) {
                if (!isIdentifier(*name))
                    errorAt(line.location, "#feature needs an identifier, got '" + std::string(*name) + "'");
                if (std::find(features_.begin(), features_.end(), *name) == features_.end())
                    features_.emplace_back(*name);
            } else if (directive(line.text, "shader")) {
                errorAt(line.location,
                        "#shader markers belong in the main shader file, not in an included file");
            } else if (auto version = directive(line.text, "version")) {
                if (*version != "450" && *version != "450 core")
                    errorAt(line.location, "Facet compiles GLSL 450; '#version " + std::string(*version) +
                                               "' is not supported");
            } else {
                if (out.size() >= kMaxStageLines)
                    errorAt(line.location, "the stage expands to more than " +
                                               std::to_string(kMaxStageLines) +
                                               " lines (a file included many times without #pragma once?)");
                out.push_back(line);
            }
        }
        stack_.pop_back();
    }

private:
    void includeFile(std::string_view arg, const SourceLocation& at, const std::filesystem::path& from,
                     std::vector<SourceLine>& out, std::set<std::filesystem::path>& once) {
        if (arg.size() < 2 || arg.front() != '"' || arg.back() != '"')
            errorAt(at, "#include expects a quoted file name, got '" + std::string(arg) + "'");
        const std::string name(arg.substr(1, arg.size() - 2));
        std::vector<std::filesystem::path> candidates{from.parent_path() / name};
        for (const auto& dir : includeDirs_) candidates.push_back(dir / name);
        for (const auto& candidate : candidates) {
            std::optional<std::string> text = reader_(candidate);
            if (!text) continue;
            const std::filesystem::path path = candidate.lexically_normal();
            if (std::find(stack_.begin(), stack_.end(), path) != stack_.end()) {
                std::string chain;
                for (const auto& p : stack_) chain += p.string() + " -> ";
                errorAt(at, "include cycle: " + chain + path.string());
            }
            if (once.count(path)) return;
            if (stack_.size() >= kMaxIncludeDepth)
                errorAt(at, "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
            if (std::find(dependencies_.begin(), dependencies_.end(), path.string()) == dependencies_.end())
                dependencies_.push_back(path.string());
            expand(splitLines(*text, path.string()), path, out, once);
            return;
        }
        std::string searched;
        for (const auto& c : candidates) searched += (searched.empty() ? "" : ", ") + c.string();
        errorAt(at, "cannot open include file '" + name + "' (searched " + searched + ")");
    }

    const std::vector<std::filesystem::path>& includeDirs_;
    const FileReader& reader_;
    std::vector<std::string>& features_;
    std::vector<std::string>& dependencies_;
    std::vector<std::filesystem::path> stack_;
};

std::optional<ShaderStage> parseStage(std::string_view name) {
    if (name == "vert") return ShaderStage::Vertex;
    if (name == "frag") return ShaderStage::Fragment;
    if (name == "comp") return ShaderStage::Compute;
    return std::nullopt;
}

const char* stageMacro(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return "FACET_STAGE_VERTEX";
    case ShaderStage::Fragment:
        return "FACET_STAGE_FRAGMENT";
    case ShaderStage::Compute:
        return "FACET_STAGE_COMPUTE";
    }
    return "";
}

} // namespace

SourceLocation PreprocessedStage::locate(uint32_t outputLine) const {
    if (outputLine == 0 || outputLine > lineMap.size()) return {"<facet preamble>", outputLine};
    return lineMap[outputLine - 1];
}

ShaderPreprocessor::ShaderPreprocessor(std::vector<std::filesystem::path> includeDirs, FileReader reader)
    : includeDirs_(std::move(includeDirs)), reader_(reader ? std::move(reader) : FileReader(readFromDisk)) {}

PreprocessedShader ShaderPreprocessor::preprocess(const std::filesystem::path& file,
                                                  const std::vector<ShaderDefine>& defines) const {
    std::optional<std::string> text = reader_(file);
    if (!text) fail(ErrorCode::Io, file.string() + ": error: cannot read shader source");
    return preprocessSource(*text, file.string(), defines);
}

PreprocessedShader ShaderPreprocessor::preprocessSource(const std::string& source,
                                                        const std::string& fileName,
                                                        const std::vector<ShaderDefine>& defines) const {
    PreprocessedShader result;
    result.dependencies.push_back(fileName);

    std::vector<Section> sections(1);
    for (SourceLine& line : splitLines(source, fileName)) {
        if (auto name = directive(line.text, "shader")) {
            const auto stage = parseStage(*name);
            if (!stage)
                errorAt(line.location,
                        "unknown shader stage '" + std::string(*name) + "' (use vert, frag or comp)");
            for (const Section& s : sections)
                if (s.stage == stage)
                    errorAt(line.location, "a second '#shader " + std::string(*name) + "' section");
            sections.push_back({stage, {}});
            continue;
        }
        sections.back().lines.push_back(std::move(line));
    }
    if (sections.size() == 1)
        fail(ErrorCode::ShaderCompilation,
             fileName + ":1: error: no '#shader vert', '#shader frag' or '#shader comp' section");

    const std::filesystem::path mainPath = std::filesystem::path(fileName).lexically_normal();
    Expander expander(includeDirs_, reader_, result.features, result.dependencies);
    for (size_t i = 1; i < sections.size(); ++i) {
        std::vector<SourceLine> body;
        std::set<std::filesystem::path> once;
        expander.expand(sections[0].lines, mainPath, body, once);
        expander.expand(sections[i].lines, mainPath, body, once);

        PreprocessedStage stage;
        stage.stage = *sections[i].stage;
        std::string preamble = "#version 450\n#define " + std::string(stageMacro(stage.stage)) + " 1\n";
        for (const ShaderDefine& d : defines) preamble += "#define " + d.name + " " + d.value + "\n";
        const auto preambleLines = static_cast<uint32_t>(std::count(preamble.begin(), preamble.end(), '\n'));
        stage.lineMap.assign(preambleLines, SourceLocation{"<facet preamble>", 0});
        stage.text = std::move(preamble);
        for (SourceLine& line : body) {
            stage.text += line.text;
            stage.text += '\n';
            stage.lineMap.push_back(std::move(line.location));
        }
        result.stages.push_back(std::move(stage));
    }

    for (const ShaderDefine& d : defines) {
        if (std::find(result.features.begin(), result.features.end(), d.name) != result.features.end())
            continue;
        std::string declared;
        for (const auto& f : result.features) declared += (declared.empty() ? "" : ", ") + f;
        fail(ErrorCode::ShaderCompilation, fileName + ":1: error: define '" + d.name +
                                               "' is not a feature this shader declares (declared: " +
                                               (declared.empty() ? "none" : declared) + ")");
    }
    const bool hasCompute =
        std::any_of(result.stages.begin(), result.stages.end(),
                    [](const PreprocessedStage& s) { return s.stage == ShaderStage::Compute; });
    const bool hasVertex =
        std::any_of(result.stages.begin(), result.stages.end(),
                    [](const PreprocessedStage& s) { return s.stage == ShaderStage::Vertex; });
    if (hasCompute && result.stages.size() > 1)
        fail(ErrorCode::ShaderCompilation, fileName + ":1: error: a compute shader cannot have other stages");
    if (!hasCompute && !hasVertex)
        fail(ErrorCode::ShaderCompilation,
             fileName + ":1: error: a graphics shader needs a '#shader vert' section");
    std::sort(result.stages.begin(), result.stages.end(),
              [](const PreprocessedStage& a, const PreprocessedStage& b) { return a.stage < b.stage; });
    return result;
}

} // namespace facet
