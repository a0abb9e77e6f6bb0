add_executable(facet-viewer main.cpp)
target_link_libraries(facet-viewer PRIVATE facet_sample_support facet_renderer glfw)
add_dependencies(facet-viewer facet_shaders)
