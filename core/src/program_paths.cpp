#include "facet/program_paths.hpp"

#include "facet/error.hpp"

namespace facet {

std::filesystem::path executableDir() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) fail(ErrorCode::Io, "cannot find the running executable (/proc/self/exe): " + error.message());
    return exe.parent_path();
}

} // namespace facet
