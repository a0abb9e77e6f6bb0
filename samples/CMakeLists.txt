# Shared support for the samples: command-line parsing, on the public headers only.
add_library(facet_sample_support STATIC common/sample_support.cpp)
target_include_directories(facet_sample_support PUBLIC common)
target_link_libraries(facet_sample_support PUBLIC facet)

add_subdirectory(triangle)
add_subdirectory(particles)
add_subdirectory(viewer)
add_subdirectory(tutorial)
# The benchmarks measure each backend against its raw API: they need both.
if(FACET_WITH_OPENGL AND FACET_WITH_VULKAN)
  add_subdirectory(bench)
endif()
