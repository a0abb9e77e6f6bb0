add_executable(facet-cross-backend main.cpp test_cross_backend.cpp test_misuse_parity.cpp)
target_link_libraries(facet-cross-backend PRIVATE facet_test_support)
# The misuse cases share the conformance suite's helpers and shaders.
target_include_directories(facet-cross-backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../conformance)
catch_discover_tests(facet-cross-backend
  TEST_PREFIX "cross-backend."
  EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS cross-backend SKIP_RETURN_CODE 77)
