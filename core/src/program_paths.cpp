#include "facet/program_paths.hpp"

#include "facet/error.hpp"

#include <cstdlib>
#include <string>
#include <vector>

namespace facet {

std::filesystem::path executableDir() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) fail(ErrorCode::Io, "cannot find the running executable (/proc/self/exe): " + error.message());
    return exe.parent_path();
}

namespace {

// pbr.glsl stands for the whole set: a folder without it is not Facet's.
bool holdsFacetShaders(const std::filesystem::path& dir) {
    std::error_code error;
    return std::filesystem::is_regular_file(dir / "pbr.glsl", error);
}

} // namespace

std::filesystem::path findShaderDir(const std::filesystem::path& configuredDir) {
    if (const char* overridden = std::getenv("FACET_SHADER_DIR"); overridden && *overridden) {
        if (!holdsFacetShaders(overridden))
            fail(ErrorCode::Io,
                 std::string("FACET_SHADER_DIR='") + overridden + "' holds no Facet shaders (no pbr.glsl)");
        return overridden;
    }
    const std::vector<std::filesystem::path> candidates{
        executableDir().parent_path() / FACET_SHADER_INSTALL_DIR, configuredDir};
    std::string tried;
    for (const std::filesystem::path& dir : candidates) {
        if (holdsFacetShaders(dir)) return dir;
        tried += (tried.empty() ? "" : ", ") + dir.string();
    }
    fail(ErrorCode::Io,
         "cannot find Facet's shaders (pbr.glsl) in " + tried + "; set FACET_SHADER_DIR or pass the folder");
}

} // namespace facet
