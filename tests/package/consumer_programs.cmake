# What both package consumers build once Facet's targets exist (found or added): the tutorial's program and a
# renderer program, as any user's project would.
add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/../../samples/tutorial tutorial)
add_executable(default-scene ${CMAKE_CURRENT_LIST_DIR}/default_scene.cpp)
target_compile_features(default-scene PRIVATE cxx_std_20)
target_link_libraries(default-scene PRIVATE Facet::renderer)
if(TARGET Facet::ui)
  target_link_libraries(default-scene PRIVATE Facet::ui)
  target_compile_definitions(default-scene PRIVATE FACET_CONSUMER_HAS_UI=1)
endif()
