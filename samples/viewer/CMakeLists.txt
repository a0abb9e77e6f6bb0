add_executable(facet-viewer main.cpp)
target_link_libraries(facet-viewer PRIVATE facet_sample_support facet_renderer facet_window glfw)
