add_executable(facet-reference main.cpp)
target_link_libraries(facet-reference PRIVATE facet_reference facet_sample_support)
