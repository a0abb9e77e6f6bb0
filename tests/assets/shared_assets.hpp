// Where the shared test assets are: $FACET_SHARED_ASSETS, else ../shared/assets beside the source tree.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace facet::test {

inline std::filesystem::path sharedAssets() {
    if (const char* dir = std::getenv("FACET_SHARED_ASSETS")) return dir;
    return std::filesystem::path(FACET_SOURCE_DIR).parent_path() / "shared" / "assets";
}

} // namespace facet::test
