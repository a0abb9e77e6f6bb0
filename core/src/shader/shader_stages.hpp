// The steps of the shader pipeline, each in its own file; ShaderCompiler chains them.
#pragma once

#include "facet/shader_preprocessor.hpp"
#include "facet/shader_types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace facet::shader {

// glslang: GLSL 450 with Vulkan semantics → SPIR-V, one vector per stage, diagnostics mapped to the original
// files and lines. Throws Error(ShaderCompilation).
std::vector<std::vector<uint32_t>> compileToSpirv(const PreprocessedShader& shader, const std::string& name);

// "FILE:LINE" of the original source where `stage` declares the input `name` (a line with the name and
// " in "), else "SHADER:1": for diagnostics that come after preprocessing.
std::string inputDeclarationSite(const PreprocessedStage& stage, const std::string& name,
                                 const std::string& shader);

// SPIRV-Cross: reflection of all stages merged, with flat GL binding points assigned.
ShaderReflection reflect(const std::vector<PreprocessedStage>& stages,
                         const std::vector<std::vector<uint32_t>>& spirv, const std::string& name);

// SPIRV-Cross: SPIR-V → GLSL 450 core with (set, binding) remapped to the reflection's GL bindings.
std::string crossCompileToGlsl(std::vector<uint32_t> spirv, const ShaderReflection& reflection);

// The on-disk cache entry format.
std::vector<uint8_t> serialize(const CompiledShader& shader);
std::optional<CompiledShader> deserialize(const std::vector<uint8_t>& bytes);

} // namespace facet::shader
