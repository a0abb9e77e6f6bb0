add_subdirectory(triangle)
add_subdirectory(particles)
add_subdirectory(viewer)
add_subdirectory(tutorial)
# The benchmarks measure each backend against its raw API: they need both.
if(FACET_WITH_OPENGL AND FACET_WITH_VULKAN)
  add_subdirectory(bench)
endif()
