# Numerical stability (label `stability`): CPU sweeps of the shading functions; GPU runs join in this folder.
add_executable(facet-stability-tests ../unit/main.cpp test_brdf_stability.cpp test_reference_environment.cpp)
target_link_libraries(facet-stability-tests PRIVATE facet_test_support facet_reference)
catch_discover_tests(facet-stability-tests TEST_PREFIX "stability." EXTRA_ARGS --warn NoTests PROPERTIES LABELS stability)

# On both backends (the cross-backend runner: skipped unless both start).
add_executable(facet-stability-gpu-tests ../cross_backend/main.cpp test_gpu_stability.cpp
  test_environment_stability.cpp)
target_link_libraries(facet-stability-gpu-tests PRIVATE facet_test_rendering facet_reference)
target_compile_definitions(facet-stability-gpu-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(facet-stability-gpu-tests TEST_PREFIX "stability-gpu." EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS stability SKIP_RETURN_CODE 77)
