# The tutorial's program (docs/tutorial.md). It builds inside Facet's tree, beside Facet through
# add_subdirectory, and on its own against an installed Facet: cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(facet-tutorial LANGUAGES CXX)

if(NOT TARGET Facet::rhi)
  find_package(Facet 0.1 CONFIG REQUIRED)
endif()
# The program's own matrices (Debian: libglm-dev).
find_package(glm CONFIG REQUIRED)

add_executable(facet-tutorial main.cpp)
target_compile_features(facet-tutorial PRIVATE cxx_std_20)
target_link_libraries(facet-tutorial PRIVATE Facet::rhi Facet::window glm::glm)
facet_add_shaders(facet-tutorial FILES cube.glsl)
