add_executable(facet-unit-tests
  main.cpp
  test_preprocessor.cpp
  test_shader_compiler.cpp
  test_shader_cache.cpp
  test_handle_semantics.cpp
  test_formats.cpp)
target_link_libraries(facet-unit-tests PRIVATE facet_test_support)
target_compile_definitions(facet-unit-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(facet-unit-tests TEST_PREFIX "unit." EXTRA_ARGS --warn NoTests PROPERTIES LABELS unit)
