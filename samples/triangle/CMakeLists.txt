add_executable(facet-triangle main.cpp)
target_link_libraries(facet-triangle PRIVATE facet facet_sample_support facet_window)
facet_add_shaders(facet-triangle FILES triangle.glsl)
