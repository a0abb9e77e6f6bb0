#define CATCH_CONFIG_RUNNER
#include "test_environment.hpp"

#include <catch2/catch.hpp>

int main(int argc, char** argv) {
    facet::test::prepareEnvironment(argc, argv);
    return Catch::Session().run(argc, argv);
}
