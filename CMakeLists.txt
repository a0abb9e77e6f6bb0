cmake_minimum_required(VERSION 3.25)
project(Facet VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)

# Where the renderer's shaders go, under the build folder as under an installed prefix.
set(FACET_SHADER_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/facet/shaders)

# Everything below is set for Facet's own folders only: when Facet is another project's subdirectory these
# variables, options and compile flags stay inside Facet's scope.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  # Programs land in bin/ and the renderer's shaders in share/facet/shaders, the layout of an installed Facet.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
endif()

option(FACET_WITH_OPENGL "Build the OpenGL 4.5 backend" ON)
option(FACET_WITH_VULKAN "Build the Vulkan 1.3 backend" ON)
option(FACET_BUILD_TOOLS "Build facet-shaderc, facet-info and facet-reference" ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_SAMPLES "Build facet-viewer and the other samples" ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_TESTS "Build the unit and conformance tests" ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_FUZZERS "Build the libFuzzer targets and their tests (clang: the fuzz preset)" OFF)
option(FACET_INSTALL "Install Facet's libraries, headers, tools, shaders and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(FACET_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in Facet's own code" OFF)
option(FACET_USE_CCACHE "Compile through ccache when it is installed" ${PROJECT_IS_TOP_LEVEL})
option(FACET_SANITIZED "Built with sanitizers: also build the library the asan suite preloads" OFF)

if(NOT FACET_WITH_OPENGL AND NOT FACET_WITH_VULKAN)
  message(FATAL_ERROR "Facet needs at least one backend: FACET_WITH_OPENGL or FACET_WITH_VULKAN")
endif()
if(FACET_BUILD_TESTS AND NOT (FACET_WITH_OPENGL AND FACET_WITH_VULKAN))
  message(FATAL_ERROR "The test suite runs every case on both backends: FACET_BUILD_TESTS needs "
                      "FACET_WITH_OPENGL and FACET_WITH_VULKAN (or turn FACET_BUILD_TESTS off)")
endif()
if(FACET_BUILD_TESTS AND NOT (FACET_BUILD_SAMPLES AND FACET_BUILD_TOOLS))
  message(FATAL_ERROR "The tests run the samples and tools: FACET_BUILD_TESTS needs FACET_BUILD_SAMPLES and "
                      "FACET_BUILD_TOOLS")
endif()

if(FACET_USE_CCACHE)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
endif()

include(cmake/FacetDependencies.cmake)
include(cmake/FacetWarnings.cmake)
if(FACET_WITH_OPENGL)
  include(cmake/FacetGlad.cmake)
endif()
include(cmake/FacetShaders.cmake)

add_subdirectory(core)
add_subdirectory(backends)
add_subdirectory(renderer)
add_subdirectory(window)
add_subdirectory(ui)
# The command lines of the samples and tools, facet-shaderc's included.
add_subdirectory(samples/common)
# facet-shaderc is always defined: facet_add_shaders runs it. Without FACET_BUILD_TOOLS it is built only when
# a program's shaders need it.
add_subdirectory(tools)
if(FACET_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()

if(FACET_BUILD_TESTS OR FACET_BUILD_FUZZERS)
  enable_testing()
endif()
if(FACET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)

if(FACET_INSTALL)
  include(cmake/FacetInstall.cmake)
endif()
