add_executable(facet-shaderc main.cpp)
target_link_libraries(facet-shaderc PRIVATE facet_core)
