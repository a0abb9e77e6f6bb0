# A project that uses an installed Facet: cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX. It builds the
# tutorial's program and a renderer program, as any user's project would.
cmake_minimum_required(VERSION 3.25)
project(facet-find-package-consumer LANGUAGES CXX)

find_package(Facet 0.1 CONFIG REQUIRED)
message(STATUS "Facet ${Facet_VERSION} from ${Facet_DIR}, backends: ${Facet_BACKENDS}")

add_subdirectory(../../../samples/tutorial tutorial)
add_executable(default-scene ../default_scene.cpp)
target_compile_features(default-scene PRIVATE cxx_std_20)
target_link_libraries(default-scene PRIVATE Facet::renderer)
if(TARGET Facet::ui)
  target_link_libraries(default-scene PRIVATE Facet::ui)
  target_compile_definitions(default-scene PRIVATE FACET_CONSUMER_HAS_UI=1)
endif()
