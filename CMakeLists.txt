cmake_minimum_required(VERSION 3.25)
project(Facet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FACET_BUILD_TESTS "Build the unit and conformance tests" ON)
option(FACET_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(FACET_BUILD_FUZZERS "Build the libFuzzer targets and their tests (clang: the fuzz preset)" OFF)
option(FACET_SANITIZED "Built with sanitizers: also build the library the asan suite preloads" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Debian's glslang package refers to Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# OpenEXR reads .exr environments (DWAA/DWAB-compressed ones too, which tinyexr cannot); without it Facet
# still reads Radiance .hdr files and says why an .exr cannot be loaded.
find_package(OpenEXR CONFIG QUIET)
if(NOT OpenEXR_FOUND)
  message(WARNING "OpenEXR not found (Debian: libopenexr-dev, which scripts/install-deps installs): "
                  "OpenEXR (.exr) environments cannot be loaded; Radiance (.hdr) ones can")
endif()
# libdraco decodes KHR_draco_mesh_compression; without it such files load only when they carry uncompressed
# data as well.
find_package(draco CONFIG QUIET)
if(NOT draco_FOUND)
  message(WARNING "draco not found (Debian: libdraco-dev, which scripts/install-deps installs): "
                  "KHR_draco_mesh_compression files cannot be decoded")
endif()
# libmeshoptimizer decodes EXT_meshopt_compression; without it such files load only when they carry
# uncompressed data as well.
find_package(meshoptimizer CONFIG QUIET)
if(NOT meshoptimizer_FOUND)
  message(WARNING "meshoptimizer not found (Debian: libmeshoptimizer-dev, which scripts/install-deps installs): "
                  "EXT_meshopt_compression files cannot be decoded")
endif()

include(cmake/FacetWarnings.cmake)
include(cmake/FacetGlad.cmake)

add_subdirectory(core)
add_subdirectory(backends)
add_subdirectory(renderer)
add_subdirectory(tools)
add_subdirectory(samples)

if(FACET_BUILD_TESTS OR FACET_BUILD_FUZZERS)
  enable_testing()
endif()
if(FACET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
