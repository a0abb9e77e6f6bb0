# The renderer on both backends (the cross-backend runner: skipped unless both start).
add_executable(facet-renderer-gpu-tests ../cross_backend/main.cpp test_renderer_gpu.cpp test_skipping.cpp
  test_instancing.cpp test_image_based_lighting.cpp test_shadows.cpp test_mip_chain.cpp test_mesh_deformer.cpp)
target_link_libraries(facet-renderer-gpu-tests PRIVATE facet_test_rendering facet_reference)
# The mip-chain and deformation tests reach the renderer's own headers: the CPU levels and vertices are compared
# with the GPU's.
target_include_directories(facet-renderer-gpu-tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
target_compile_definitions(facet-renderer-gpu-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(facet-renderer-gpu-tests TEST_PREFIX "renderer-gpu." EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS renderer-gpu SKIP_RETURN_CODE 77)

# Counting every allocation means replacing the global operator new, for the whole program: a program of its
# own. Not in sanitized builds, whose runtime replaces operator new itself (a replacement there meets memory
# the drivers got from the sanitizer's and reports a mismatch).
if(NOT FACET_SANITIZED)
  add_executable(facet-frame-allocation-tests ../cross_backend/main.cpp test_frame_allocations.cpp)
  target_link_libraries(facet-frame-allocation-tests PRIVATE facet_test_support facet_renderer)
  target_compile_definitions(facet-frame-allocation-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(facet-frame-allocation-tests TEST_PREFIX "renderer-gpu." EXTRA_ARGS --warn NoTests
    PROPERTIES LABELS renderer-gpu SKIP_RETURN_CODE 77)
endif()
