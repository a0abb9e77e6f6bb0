# Tests over the shared assets (../shared/assets): skipped, not passed, where that folder is missing.
add_executable(facet-asset-tests main.cpp test_shared_models.cpp test_shared_animations.cpp test_shared_tangents.cpp
  test_shared_draco.cpp)
# The tangent test runs the renderer's own generator on models whose tangents it removed.
target_include_directories(facet-asset-tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
# The Draco tests decode when the renderer was built with libdraco, and check its refusal otherwise.
if(draco_FOUND)
  target_compile_definitions(facet-asset-tests PRIVATE FACET_HAS_DRACO=1)
else()
  target_compile_definitions(facet-asset-tests PRIVATE FACET_HAS_DRACO=0)
endif()
target_link_libraries(facet-asset-tests PRIVATE facet_test_rendering)
target_compile_definitions(facet-asset-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(facet-asset-tests TEST_PREFIX "assets." EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS assets SKIP_RETURN_CODE 77 TIMEOUT 600)
