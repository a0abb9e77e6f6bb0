add_executable(facet-particles main.cpp)
target_link_libraries(facet-particles PRIVATE facet facet_sample_support facet_window glm::glm)
target_compile_definitions(facet-particles PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE)
facet_add_shaders(facet-particles FILES particles.glsl particles_draw.glsl)
