#include "gl_program_cache.hpp"

#include "facet/detail/cache_file.hpp"
#include "facet/log.hpp"

#include <algorithm>
#include <cstring>
#include <system_error>
#include <vector>

namespace facet::gl {
namespace {

constexpr detail::CacheMagic kMagic = {'F', 'C', 'T', 'G', 'L', 'P', 'B', '1'};

std::string glString(GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "";
}

} // namespace

GLProgramCache::GLProgramCache(const std::filesystem::path& cacheDir) {
    GLint formats = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    if (cacheDir.empty() || formats == 0) return;
    formats_.resize(static_cast<size_t>(formats));
    glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats_.data());
    dir_ = cacheDir / "opengl-programs";
    driver_ = glString(GL_VENDOR) + "|" + glString(GL_RENDERER) + "|" + glString(GL_VERSION);
}

std::string GLProgramCache::key(std::span<const ShaderStageCode> stages) const {
    detail::ContentHash hash;
    hash.add(driver_);
    for (const ShaderStageCode& stage : stages) {
        hash.add(std::to_string(static_cast<int>(stage.stage)));
        hash.add(stage.glsl);
    }
    return hash.hex();
}

bool GLProgramCache::load(GLuint program, const std::string& key) const {
    const detail::CacheEntry entry = detail::readCacheFile(path(key), kMagic, key);
    if (entry.status == detail::CacheEntry::Status::Missing) return false;
    bool linked = false;
    if (entry.status == detail::CacheEntry::Status::Valid && entry.payload.size() > 4) {
        GLenum format = 0;
        std::memcpy(&format, entry.payload.data(), 4);
        // Only a format the driver lists is handed to it: another one is GL_INVALID_ENUM, not a rejection.
        if (std::find(formats_.begin(), formats_.end(), static_cast<GLint>(format)) != formats_.end()) {
            glProgramBinary(program, format, entry.payload.data() + 4,
                            static_cast<GLsizei>(entry.payload.size() - 4));
            GLint ok = GL_FALSE;
            glGetProgramiv(program, GL_LINK_STATUS, &ok);
            linked = ok == GL_TRUE;
        }
    }
    if (!linked) {
        log(LogLevel::Warning, "OpenGL program cache entry " + path(key).string() +
                                   " is stale or corrupt, or the driver rejected it; relinking");
        std::error_code ec;
        std::filesystem::remove(path(key), ec);
    }
    return linked;
}

void GLProgramCache::store(GLuint program, const std::string& key) const {
    GLint length = 0;
    glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
    if (length <= 0) return;
    std::vector<uint8_t> payload(4 + static_cast<size_t>(length));
    GLenum format = 0;
    GLsizei written = 0;
    glGetProgramBinary(program, length, &written, &format, payload.data() + 4);
    if (written <= 0) return;
    std::memcpy(payload.data(), &format, 4);
    payload.resize(4 + static_cast<size_t>(written));
    if (!detail::writeCacheFile(path(key), kMagic, key, payload))
        log(LogLevel::Warning, "cannot write OpenGL program cache entry " + path(key).string());
}

} // namespace facet::gl
