# Shared support for the samples: public headers and GLFW only.
add_library(facet_sample_support STATIC common/sample_support.cpp)
target_include_directories(facet_sample_support PUBLIC common)
target_compile_definitions(facet_sample_support PRIVATE FACET_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(facet_sample_support PUBLIC facet PRIVATE glfw)

# The shaders travel beside bin/ so that a build folder works on its own.
add_custom_target(facet_shaders ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders
  COMMENT "Copying shaders next to bin/")

add_subdirectory(triangle)
add_subdirectory(particles)
add_subdirectory(viewer)
add_subdirectory(bench)
