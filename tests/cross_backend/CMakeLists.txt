add_executable(facet-cross-backend main.cpp test_cross_backend.cpp)
target_link_libraries(facet-cross-backend PRIVATE facet_test_support)
catch_discover_tests(facet-cross-backend
  TEST_PREFIX "cross-backend."
  EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS cross-backend SKIP_RETURN_CODE 77)
