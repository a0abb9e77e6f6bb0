// Linked programs kept on disk through glProgramBinary, beside the shader cache, as the Vulkan backend keeps
// its pipeline cache: a warm start hands the driver its own binary instead of GLSL to compile and link. An
// entry is keyed by the driver (vendor, renderer, version) and the stages' GLSL; one the driver rejects, or
// that is stale or corrupt, is reported, removed and rebuilt from source.
#pragma once

#include "facet/shader_types.hpp"

#include <filesystem>
#include <glad/gl.h>
#include <span>
#include <string>
#include <vector>

namespace facet::gl {

class GLProgramCache {
public:
    GLProgramCache() = default; // off
    // Off without a folder, or when the driver offers no binary format (GL_NUM_PROGRAM_BINARY_FORMATS 0).
    explicit GLProgramCache(const std::filesystem::path& cacheDir);
    bool enabled() const noexcept { return !dir_.empty(); }
    std::string key(std::span<const ShaderStageCode> stages) const;
    // True when `program` is now linked from the binary stored under `key`.
    bool load(GLuint program, const std::string& key) const;
    // Stores a program linked with GL_PROGRAM_BINARY_RETRIEVABLE_HINT.
    void store(GLuint program, const std::string& key) const;

private:
    std::filesystem::path path(const std::string& key) const { return dir_ / (key + ".bin"); }
    std::filesystem::path dir_;
    std::string driver_;
    std::vector<GLint> formats_; // GL_PROGRAM_BINARY_FORMATS
};

} // namespace facet::gl
