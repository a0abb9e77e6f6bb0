add_executable(facet-bench main.cpp accuracy.cpp overhead.cpp skip.cpp drawstress.cpp raw_gl.cpp raw_vk.cpp
  compute_bench.cpp raw_gl_compute.cpp raw_vk_compute.cpp renderer_bench.cpp skinning_bench.cpp soak.cpp)
target_link_libraries(facet-bench PRIVATE facet_sample_support facet_renderer facet_reference facet_window
                                          nlohmann_json::nlohmann_json facet_glad Vulkan::Vulkan)
facet_add_shaders(facet-bench FILES shaders/drawstress.glsl shaders/bench_chain.glsl shaders/bench_chain_draw.glsl
                                    shaders/bench_dispatch.glsl)
