add_executable(facet-bench main.cpp chart.cpp drawstress.cpp raw_gl.cpp)
target_link_libraries(facet-bench PRIVATE facet_sample_support facet_renderer facet_reference nlohmann_json::nlohmann_json facet_glad)
add_dependencies(facet-bench facet_shaders)
