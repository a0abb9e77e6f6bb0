add_executable(facet-info main.cpp)
target_link_libraries(facet-info PRIVATE facet facet_sample_support)
