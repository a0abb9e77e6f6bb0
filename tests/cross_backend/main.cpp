// The cross-backend runner: both backends must start here, or the run is reported as skipped (exit 77).
#define CATCH_CONFIG_RUNNER
#include "test_context.hpp"
#include "test_environment.hpp"

#include <catch2/catch.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    facet::test::prepareEnvironment(argc, argv);
    if (!facet::test::listingOnly(argc, argv)) {
        for (facet::Backend backend : {facet::Backend::OpenGL, facet::Backend::Vulkan}) {
            try {
                facet::DeviceDesc desc = facet::test::testDeviceDesc();
                desc.backend = backend;
                facet::Device probe = facet::Device::create(desc);
            } catch (const facet::Error& e) {
                if (e.code() != facet::ErrorCode::BackendUnavailable) throw;
                std::printf("SKIPPED: %s\n", e.what());
                return 77;
            }
        }
    }
    return Catch::Session().run(argc, argv);
}
