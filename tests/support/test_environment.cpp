#include "test_environment.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <sys/stat.h>

namespace facet::test {

void prepareEnvironment(int& argc, char** argv) {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--facet-backend") == 0 && i + 1 < argc) {
            setenv("FACET_TEST_BACKEND", argv[++i], 1);
            continue;
        }
        if (std::strcmp(argv[i], "--facet-sync-validation") == 0) {
            setenv("FACET_VK_SYNC_VALIDATION", "1", 1);
            continue;
        }
        argv[kept++] = argv[i];
    }
    argc = kept;
    const std::filesystem::path build = FACET_TEST_BUILD_DIR;
    setenv("FACET_SHADER_CACHE", (build / "test-shader-cache").c_str(), 0);
    setenv("FACET_TEST_OUTPUT", (build / "test-output").c_str(), 0);
    if (!std::getenv("XDG_RUNTIME_DIR")) {
        const std::filesystem::path runtime = build / "test-runtime";
        std::error_code ec;
        std::filesystem::create_directories(runtime, ec);
        chmod(runtime.c_str(), 0700);
        setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
    }
}

bool listingOnly(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--list", 6) == 0) return true;
    return false;
}

} // namespace facet::test
