#include "facet/renderer/shader_location.hpp"

#include "facet/error.hpp"
#include "facet/program_paths.hpp"

#include <cstdlib>
#include <string>
#include <vector>

namespace facet::renderer {

namespace {

// pbr.glsl stands for the whole set: a folder without it is not the renderer's.
bool holdsRendererShaders(const std::filesystem::path& dir) {
    std::error_code error;
    return std::filesystem::is_regular_file(dir / "pbr.glsl", error);
}

} // namespace

std::filesystem::path findShaderDir(const std::filesystem::path& configuredDir) {
    if (const char* overridden = std::getenv("FACET_SHADER_DIR"); overridden && *overridden) {
        if (!holdsRendererShaders(overridden))
            fail(ErrorCode::Io, std::string("FACET_SHADER_DIR='") + overridden +
                                    "' holds no renderer shaders (no pbr.glsl)");
        return overridden;
    }
    const std::vector<std::filesystem::path> candidates{
        executableDir().parent_path() / "share" / "facet" / "shaders", configuredDir};
    std::string tried;
    for (const std::filesystem::path& dir : candidates) {
        if (holdsRendererShaders(dir)) return dir;
        tried += (tried.empty() ? "" : ", ") + dir.string();
    }
    fail(ErrorCode::Io, "cannot find the renderer's shaders (pbr.glsl) in " + tried +
                            "; set FACET_SHADER_DIR or pass the folder to SceneRenderer");
}

} // namespace facet::renderer
