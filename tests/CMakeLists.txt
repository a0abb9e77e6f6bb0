find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(facet_test_support STATIC support/test_context.cpp support/image_compare.cpp support/test_environment.cpp)
target_include_directories(facet_test_support PUBLIC support)
target_compile_definitions(facet_test_support
  PUBLIC FACET_TEST_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/conformance/shaders"
  PRIVATE FACET_TEST_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(facet_test_support PUBLIC facet Catch2::Catch2)

add_subdirectory(unit)
add_subdirectory(conformance)
add_subdirectory(tools)
