#include "facet/error.hpp"
#include "shader_stages.hpp"

#include <algorithm>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>

namespace facet::shader {
namespace {

EShLanguage language(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return EShLangVertex;
    case ShaderStage::Fragment:
        return EShLangFragment;
    case ShaderStage::Compute:
        return EShLangCompute;
    }
    return EShLangVertex;
}

// glslang reports "ERROR: facet:12: 'x' : undeclared identifier"; the line is one of the preprocessed text.
std::string mapDiagnostics(const std::string& log, const PreprocessedStage& stage, const std::string& name) {
    static const std::regex located(R"(^(ERROR|WARNING): [^:]*:(\d+): (.*)$)");
    static const std::regex summary(R"(^(ERROR|WARNING): (\d+ compilation errors|Linking).*$)");
    std::istringstream lines(log);
    std::string line, mapped, unlocated;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_match(line, m, located)) {
            const SourceLocation at = stage.locate(static_cast<uint32_t>(std::stoul(m[2])));
            std::string message = m[3].str();
            if (message.find("compilation terminated") != std::string::npos) continue;
            while (!message.empty() && message.back() == ' ') message.pop_back();
            const std::string severity = m[1] == "ERROR" ? "error" : "warning";
            mapped += at.file + ":" + std::to_string(at.line) + ": " + severity + ": " + message + "\n";
        } else if (!line.empty() && !std::regex_match(line, summary)) {
            unlocated += name + ": " + toString(stage.stage) + ": " + line + "\n";
        }
    }
    std::string text = mapped.empty() ? unlocated : mapped;
    if (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
}

void initializeGlslang() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

} // namespace

std::vector<std::vector<uint32_t>> compileToSpirv(const PreprocessedShader& shader, const std::string& name) {
    initializeGlslang();
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    std::vector<std::unique_ptr<glslang::TShader>> parsed;
    glslang::TProgram program;
    for (const PreprocessedStage& stage : shader.stages) {
        auto s = std::make_unique<glslang::TShader>(language(stage.stage));
        const char* text = stage.text.c_str();
        const char* stringName = "facet";
        s->setStringsWithLengthsAndNames(&text, nullptr, &stringName, 1);
        s->setEnvInput(glslang::EShSourceGlsl, language(stage.stage), glslang::EShClientVulkan, 100);
        s->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
        s->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
        if (!s->parse(GetDefaultResources(), 450, ECoreProfile, false, false, messages)) {
            const std::string diagnostics = mapDiagnostics(s->getInfoLog(), stage, name);
            fail(ErrorCode::ShaderCompilation,
                 diagnostics.empty() ? name + ": error: compilation failed" : diagnostics);
        }
        program.addShader(s.get());
        parsed.push_back(std::move(s));
    }
    if (!program.link(messages)) {
        std::string log = program.getInfoLog();
        while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
        // The linker names a mismatched variable but not its line: find its declaration in the fragment
        // stage.
        std::string site = name + ":1";
        static const std::regex mismatch(R"re(fragment stage: " ?[\w\[\] ]*?\b(\w+)")re");
        std::smatch m;
        for (const PreprocessedStage& stage : shader.stages)
            if (stage.stage == ShaderStage::Fragment && std::regex_search(log, m, mismatch))
                site = inputDeclarationSite(stage, m[1], name);
        std::replace(log.begin(), log.end(), '\n', ' ');
        fail(ErrorCode::ShaderCompilation, site + ": error: linking the stages failed: " + log);
    }

    std::vector<std::vector<uint32_t>> spirv;
    for (const PreprocessedStage& stage : shader.stages) {
        glslang::SpvOptions options;
        options.disableOptimizer = true;
        std::vector<uint32_t> words;
        spv::SpvBuildLogger logger;
        glslang::GlslangToSpv(*program.getIntermediate(language(stage.stage)), words, &logger, &options);
        const std::string messagesText = logger.getAllMessages();
        if (words.empty())
            fail(ErrorCode::ShaderCompilation, name + ": error: SPIR-V generation failed: " + messagesText);
        spirv.push_back(std::move(words));
    }
    return spirv;
}

} // namespace facet::shader
