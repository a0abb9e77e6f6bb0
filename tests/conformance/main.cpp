// The conformance runner: `--facet-backend NAME` picks the backend; a backend that cannot start here makes
// the run exit with 77, which CTest reports as skipped.
#define CATCH_CONFIG_RUNNER
#include "test_context.hpp"
#include "test_environment.hpp"

#include <catch2/catch.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    facet::test::prepareEnvironment(argc, argv);
    if (!facet::test::listingOnly(argc, argv)) {
        try {
            facet::Device probe = facet::Device::create(facet::test::testDeviceDesc());
        } catch (const facet::Error& e) {
            if (e.code() != facet::ErrorCode::BackendUnavailable) throw;
            std::printf("SKIPPED: %s\n", e.what());
            return 77;
        }
    }
    return Catch::Session().run(argc, argv);
}
