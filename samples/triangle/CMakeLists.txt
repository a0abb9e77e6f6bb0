add_executable(facet-triangle main.cpp)
target_link_libraries(facet-triangle PRIVATE facet_sample_support)
add_dependencies(facet-triangle facet_shaders)
