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

include(../consumer_programs.cmake)
