# The renderer without a GPU: glTF import, material variants, the scene model.
add_executable(facet-renderer-tests ../unit/main.cpp test_gltf_import.cpp test_gltf_corruption.cpp
  test_materials_and_scene.cpp)
target_link_libraries(facet-renderer-tests PRIVATE facet_test_support facet_renderer)
catch_discover_tests(facet-renderer-tests TEST_PREFIX "renderer." EXTRA_ARGS --warn NoTests PROPERTIES LABELS renderer)
