find_package(Catch2 2 REQUIRED)
include(Catch)

# Mesa wants a private runtime folder; tests that run programs directly point XDG_RUNTIME_DIR here.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-runtime)
file(CHMOD ${PROJECT_BINARY_DIR}/test-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

add_library(facet_test_support STATIC
  support/encoded_images.cpp support/image_compare.cpp support/test_context.cpp support/test_environment.cpp)
target_include_directories(facet_test_support PUBLIC support)
# stb's encoder is third-party code: its warnings are not ours to fix.
set_source_files_properties(support/encoded_images.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-error")
target_compile_definitions(facet_test_support
  PUBLIC FACET_TEST_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/conformance/shaders"
  PRIVATE FACET_TEST_BUILD_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(facet_test_support PUBLIC facet Catch2::Catch2 PRIVATE PkgConfig::STB)

# Rendering whole scenes, for the tests of the renderer.
add_library(facet_test_rendering STATIC support/scene_rendering.cpp)
target_compile_definitions(facet_test_rendering PRIVATE FACET_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(facet_test_rendering PUBLIC facet_test_support facet_renderer)

if(FACET_SANITIZED)
  # The asan test preset preloads this into every test process; keep_loaded.c says why.
  add_library(facet-keep-loaded SHARED sanitizers/keep_loaded.c)
  target_compile_options(facet-keep-loaded PRIVATE -fno-sanitize=all)
  target_link_options(facet-keep-loaded PRIVATE -fno-sanitize=all)
  target_link_libraries(facet-keep-loaded PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(facet-keep-loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()

add_subdirectory(unit)
add_subdirectory(conformance)
add_subdirectory(vulkan)
add_subdirectory(opengl)
add_subdirectory(cross_backend)
add_subdirectory(renderer)
add_subdirectory(assets)
add_subdirectory(renderer_gpu)
add_subdirectory(stability)
add_subdirectory(tools)
add_subdirectory(ui)
add_subdirectory(native_surface)
