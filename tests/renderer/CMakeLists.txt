# The renderer without a GPU: glTF import, material variants, the scene model.
add_executable(facet-renderer-tests ../unit/main.cpp test_gltf_import.cpp test_gltf_corruption.cpp
  test_materials_and_scene.cpp test_environment.cpp)
target_link_libraries(facet-renderer-tests PRIVATE facet_test_support facet_renderer)
target_compile_definitions(facet-renderer-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The environment tests write OpenEXR files of their own when the library is there.
if(OpenEXR_FOUND)
  target_link_libraries(facet-renderer-tests PRIVATE OpenEXR::OpenEXR)
  target_compile_definitions(facet-renderer-tests PRIVATE FACET_HAS_OPENEXR=1)
endif()
catch_discover_tests(facet-renderer-tests TEST_PREFIX "renderer." EXTRA_ARGS --warn NoTests PROPERTIES LABELS renderer)
