# Each case is written once; CTest runs it once per backend, named "<backend>.<case>".
add_executable(facet-conformance
  main.cpp
  test_clear_and_readback.cpp
  test_rasterization.cpp
  test_vertex_input.cpp
  test_resource_binding.cpp
  test_textures.cpp
  test_depth_and_blend.cpp
  test_msaa.cpp
  test_transfers.cpp
  test_handles.cpp
  test_device.cpp
  test_misuse.cpp
  test_compute.cpp
  test_compute_misuse.cpp
  test_texture_types.cpp
  test_pipeline_state.cpp
  test_block_members.cpp
  test_attachments_and_ranges.cpp
  test_format_capabilities.cpp)
target_link_libraries(facet-conformance PRIVATE facet_test_support)

foreach(backend opengl vulkan)
  catch_discover_tests(facet-conformance
    TEST_PREFIX "${backend}."
    EXTRA_ARGS --facet-backend ${backend} --warn NoTests
    PROPERTIES LABELS conformance SKIP_RETURN_CODE 77)
endforeach()

# Once more on Vulkan with synchronization validation: hazards between commands fail the case too.
catch_discover_tests(facet-conformance
  TEST_PREFIX "vksync."
  EXTRA_ARGS --facet-backend vulkan --facet-sync-validation --warn NoTests
  PROPERTIES LABELS "sync-validation" SKIP_RETURN_CODE 77)
