# A project that builds Facet as its subdirectory: cmake -S . -B build. Facet builds only its libraries and
# facet-shaderc here (no tests, samples or tools) and keeps its flags and output folders to itself.
cmake_minimum_required(VERSION 3.25)
project(facet-subdirectory-consumer LANGUAGES CXX)

add_subdirectory(../../.. facet)
foreach(unwanted facet-viewer facet-conformance facet-unit-tests facet-info)
  if(TARGET ${unwanted})
    message(FATAL_ERROR "Facet as a subdirectory defined ${unwanted}: tests, samples and tools should be off")
  endif()
endforeach()

add_subdirectory(../../../samples/tutorial tutorial)
add_executable(default-scene ../default_scene.cpp)
target_compile_features(default-scene PRIVATE cxx_std_20)
target_link_libraries(default-scene PRIVATE Facet::renderer)
if(TARGET Facet::ui)
  target_link_libraries(default-scene PRIVATE Facet::ui)
  target_compile_definitions(default-scene PRIVATE FACET_CONSUMER_HAS_UI=1)
endif()
