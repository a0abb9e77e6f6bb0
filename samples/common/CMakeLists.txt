# What the samples and the tools share: their command lines (CLI11), on the public headers only.
# Without samples or tools only facet-shaderc needs it, when facet_add_shaders builds that.
if(FACET_BUILD_SAMPLES OR FACET_BUILD_TOOLS)
  add_library(facet_sample_support STATIC sample_support.cpp command_line.cpp)
else()
  add_library(facet_sample_support STATIC EXCLUDE_FROM_ALL sample_support.cpp command_line.cpp)
endif()
target_include_directories(facet_sample_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facet_sample_support PUBLIC facet_core CLI11::CLI11)
