// The shader preprocessor: sections, includes, defines, line mapping and its errors.
#include "facet/error.hpp"
#include "facet/shader_preprocessor.hpp"

#include <catch2/catch.hpp>
#include <map>

using namespace facet;

namespace {

// An in-memory file system for the preprocessor.
struct Files {
    std::map<std::string, std::string> contents;
    FileReader reader() const {
        return [this](const std::filesystem::path& p) -> std::optional<std::string> {
            auto it = contents.find(p.lexically_normal().string());
            if (it == contents.end()) return std::nullopt;
            return it->second;
        };
    }
};

const PreprocessedStage& stage(const PreprocessedShader& s, ShaderStage which) {
    for (const auto& st : s.stages)
        if (st.stage == which) return st;
    FAIL("no such stage");
    throw;
}

// The output line holding `text`, 1-based.
uint32_t lineOf(const PreprocessedStage& s, const std::string& text) {
    uint32_t line = 1;
    size_t start = 0;
    while (start < s.text.size()) {
        const size_t end = s.text.find('\n', start);
        if (s.text.compare(start, end - start, text) == 0) return line;
        start = end + 1;
        ++line;
    }
    FAIL("line '" << text << "' not found in:\n" << s.text);
    return 0;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::ShaderCompilation);
        return e.what();
    }
    FAIL("no error thrown");
    return {};
}

} // namespace

TEST_CASE("sections split the stages and share the text before the first marker", "[preprocessor]") {
    Files files;
    files.contents["s/a.glsl"] =
        "// shared\nconst float k = 1.0;\n#shader vert\nvoid main() { gl_Position = vec4(k); }\n"
        "#shader frag\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(k); }\n";
    const ShaderPreprocessor pre({}, files.reader());
    const PreprocessedShader out = pre.preprocess("s/a.glsl", {});
    REQUIRE(out.stages.size() == 2);
    const PreprocessedStage& vert = stage(out, ShaderStage::Vertex);
    const PreprocessedStage& frag = stage(out, ShaderStage::Fragment);
    CHECK(vert.text.rfind("#version 450\n", 0) == 0);
    CHECK(vert.text.find("const float k = 1.0;") != std::string::npos);
    CHECK(frag.text.find("const float k = 1.0;") != std::string::npos);
    CHECK(vert.text.find("layout(location = 0) out vec4 c;") == std::string::npos);
    CHECK(vert.text.find("#define FACET_STAGE_VERTEX 1") != std::string::npos);
    CHECK(frag.text.find("#define FACET_STAGE_FRAGMENT 1") != std::string::npos);
    const SourceLocation at = frag.locate(lineOf(frag, "void main() { c = vec4(k); }"));
    CHECK(at.file == "s/a.glsl");
    CHECK(at.line == 7);
}

TEST_CASE("includes resolve relative to the includer, then include folders, and map their lines",
          "[preprocessor]") {
    Files files;
    files.contents["s/main.glsl"] =
        "#include \"lib/brdf.glsl\"\n#shader vert\n#include \"common.glsl\"\nvoid main() {}\n";
    files.contents["s/lib/brdf.glsl"] =
        "#pragma once\n#include \"../helpers.glsl\"\nfloat brdf() { return helper(); }\n";
    files.contents["s/helpers.glsl"] = "#pragma once\nfloat helper() { return 1.0; }\n";
    files.contents["inc/common.glsl"] = "#include \"lib2.glsl\"\n";
    files.contents["inc/lib2.glsl"] = "float lib2() { return 2.0; }\n#include \"../s/helpers.glsl\"\n";
    const ShaderPreprocessor pre({"inc"}, files.reader());
    const PreprocessedShader out = pre.preprocess("s/main.glsl", {});
    const PreprocessedStage& vert = stage(out, ShaderStage::Vertex);
    const std::string helperLine = "float helper() { return 1.0; }";
    // #pragma once: the second include of helpers.glsl adds nothing.
    CHECK(vert.text.find(helperLine) == vert.text.rfind(helperLine));
    SourceLocation at = vert.locate(lineOf(vert, helperLine));
    CHECK(at.file == "s/helpers.glsl");
    CHECK(at.line == 2);
    at = vert.locate(lineOf(vert, "float lib2() { return 2.0; }"));
    CHECK(at.file == "inc/lib2.glsl");
    CHECK(at.line == 1);
    at = vert.locate(lineOf(vert, "void main() {}"));
    CHECK(at.file == "s/main.glsl");
    CHECK(at.line == 4);
    CHECK(out.dependencies.size() == 5);
}

TEST_CASE("defines must be declared features and are injected after #version", "[preprocessor][variants]") {
    Files files;
    files.contents["a.glsl"] =
        "#feature HAS_NORMAL_MAP\n#feature LIGHT_COUNT\n#shader vert\nvoid main() {}\n";
    const ShaderPreprocessor pre({}, files.reader());
    const PreprocessedShader out = pre.preprocess("a.glsl", {{"HAS_NORMAL_MAP"}, {"LIGHT_COUNT", "4"}});
    CHECK(out.features == std::vector<std::string>{"HAS_NORMAL_MAP", "LIGHT_COUNT"});
    const PreprocessedStage& vert = out.stages[0];
    CHECK(lineOf(vert, "#version 450") == 1);
    CHECK(lineOf(vert, "#define HAS_NORMAL_MAP 1") > 1);
    CHECK(lineOf(vert, "#define LIGHT_COUNT 4") > 1);
    CHECK(vert.locate(lineOf(vert, "#define LIGHT_COUNT 4")).file == "<facet preamble>");
    const std::string error = errorOf([&] { pre.preprocess("a.glsl", {{"HAS_SHADOWS"}}); });
    CHECK_THAT(error, Catch::Matchers::Contains("a.glsl:1: error: define 'HAS_SHADOWS' is not a feature"));
    CHECK_THAT(error, Catch::Matchers::Contains("declared: HAS_NORMAL_MAP, LIGHT_COUNT"));
}

TEST_CASE("preprocessor errors name the file and line", "[preprocessor][errors]") {
    Files files;
    files.contents["none.glsl"] = "void main() {}\n";
    files.contents["cycle.glsl"] = "#shader vert\n#include \"x.glsl\"\n";
    files.contents["x.glsl"] = "\n#include \"y.glsl\"\n";
    files.contents["y.glsl"] = "#include \"x.glsl\"\n";
    files.contents["missing.glsl"] = "#shader vert\n\n#include \"nowhere.glsl\"\n";
    files.contents["twice.glsl"] = "#shader vert\n#shader frag\n#shader vert\n";
    files.contents["stage.glsl"] = "#shader geom\n";
    files.contents["version.glsl"] = "#shader vert\n#version 330\n";
    files.contents["nested.glsl"] = "#shader vert\n#include \"marker.glsl\"\n";
    files.contents["marker.glsl"] = "#shader frag\n";
    files.contents["fragonly.glsl"] = "#shader frag\nvoid main() {}\n";
    const ShaderPreprocessor pre({}, files.reader());
    auto error = [&](const std::string& f) { return errorOf([&] { pre.preprocess(f, {}); }); };
    CHECK_THAT(error("none.glsl"), Catch::Matchers::Contains("none.glsl:1: error: no '#shader vert'"));
    CHECK_THAT(error("cycle.glsl"),
               Catch::Matchers::Contains(
                   "y.glsl:1: error: include cycle: cycle.glsl -> x.glsl -> y.glsl -> x.glsl"));
    CHECK_THAT(error("missing.glsl"),
               Catch::Matchers::Contains("missing.glsl:3: error: cannot open include file 'nowhere.glsl'"));
    CHECK_THAT(error("twice.glsl"),
               Catch::Matchers::Contains("twice.glsl:3: error: a second '#shader vert' section"));
    CHECK_THAT(error("stage.glsl"),
               Catch::Matchers::Contains("stage.glsl:1: error: unknown shader stage 'geom'"));
    CHECK_THAT(error("version.glsl"),
               Catch::Matchers::Contains("version.glsl:2: error: Facet compiles GLSL 450"));
    CHECK_THAT(error("nested.glsl"),
               Catch::Matchers::Contains("marker.glsl:1: error: #shader markers belong in the main"));
    CHECK_THAT(error("fragonly.glsl"), Catch::Matchers::Contains("needs a '#shader vert' section"));
    try {
        pre.preprocess("absent.glsl", {});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::Io);
        CHECK_THAT(std::string(e.what()),
                   Catch::Matchers::Contains("absent.glsl: error: cannot read shader source"));
    }
}

TEST_CASE("includes that multiply are stopped at a bounded size", "[preprocessor][errors]") {
    Files files;
    auto hundredTimes = [](const std::string& name) {
        std::string text;
        for (int i = 0; i < 100; ++i) text += "#include \"" + name + "\"\n";
        return text;
    };
    files.contents["main.glsl"] = "#shader vert\n#include \"a.glsl\"\n";
    files.contents["a.glsl"] = hundredTimes("b.glsl");
    files.contents["b.glsl"] = hundredTimes("c.glsl");
    files.contents["c.glsl"] = hundredTimes("d.glsl");
    files.contents["d.glsl"] = "float x;\n";
    const ShaderPreprocessor pre({}, files.reader());
    CHECK_THAT(errorOf([&] { pre.preprocess("main.glsl", {}); }),
               Catch::Matchers::Contains("d.glsl:1: error: the stage expands to more than 262144 lines"));
}

TEST_CASE("includes that reach the same file by ever longer paths are stopped", "[preprocessor][errors]") {
    // As through a symbolic link to the including folder: sub/a.glsl, sub/sub/a.glsl, ... are one file.
    const FileReader reader = [](const std::filesystem::path& p) -> std::optional<std::string> {
        if (p.filename() == "main.glsl") return "#shader vert\n#include \"sub/a.glsl\"\n";
        if (p.filename() == "a.glsl") return "\n#include \"sub/a.glsl\"\n";
        return std::nullopt;
    };
    const ShaderPreprocessor pre({}, reader);
    CHECK_THAT(errorOf([&] { pre.preprocess("main.glsl", {}); }),
               Catch::Matchers::Contains("a.glsl:2: error: includes nested deeper than 64 files"));
}
