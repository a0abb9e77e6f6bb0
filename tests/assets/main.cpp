// Tests over ../shared/assets: without that folder the run is reported as skipped (exit 77), not passed.
#define CATCH_CONFIG_RUNNER
#include "shared_assets.hpp"
#include "test_environment.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
    facet::test::prepareEnvironment(argc, argv);
    if (!facet::test::listingOnly(argc, argv) &&
        !std::filesystem::is_directory(facet::test::sharedAssets() / "gltf")) {
        std::printf("SKIPPED: no shared assets at %s\n", facet::test::sharedAssets().c_str());
        return 77;
    }
    return Catch::Session().run(argc, argv);
}
