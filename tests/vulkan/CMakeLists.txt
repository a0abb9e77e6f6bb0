# Vulkan-only behaviour; the runner is the conformance one, so a machine without Vulkan reports skips.
add_executable(facet-vulkan-tests ../conformance/main.cpp test_vulkan_backend.cpp)
target_link_libraries(facet-vulkan-tests PRIVATE facet_test_support Vulkan::Vulkan)
# Backend-specific tests may look inside the backend (vk_common.hpp: how results become errors).
target_include_directories(facet-vulkan-tests PRIVATE ${PROJECT_SOURCE_DIR}/backends/vulkan)
catch_discover_tests(facet-vulkan-tests
  TEST_PREFIX "vulkan-backend."
  EXTRA_ARGS --facet-backend vulkan --warn NoTests
  PROPERTIES LABELS vulkan SKIP_RETURN_CODE 77)
