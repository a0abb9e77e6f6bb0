# OpenGL-only behaviour; the runner is the conformance one, so a machine without OpenGL reports skips.
add_executable(facet-opengl-tests ../conformance/main.cpp test_opengl_backend.cpp)
target_link_libraries(facet-opengl-tests PRIVATE facet_test_support)
catch_discover_tests(facet-opengl-tests
  TEST_PREFIX "opengl-backend."
  EXTRA_ARGS --facet-backend opengl --warn NoTests
  PROPERTIES LABELS opengl SKIP_RETURN_CODE 77)
