if(NOT TARGET facet_ui)
  return()
endif()
# Both backends in one process, like the cross-backend tests.
add_executable(facet-ui-tests ../cross_backend/main.cpp test_imgui_renderer.cpp)
target_link_libraries(facet-ui-tests PRIVATE facet_test_support facet_ui)
target_compile_definitions(facet-ui-tests PRIVATE FACET_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
catch_discover_tests(facet-ui-tests
  TEST_PREFIX "ui."
  EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS ui SKIP_RETURN_CODE 77)
