# The renderer without a GPU: glTF import, material variants, the scene model.
add_executable(facet-renderer-tests ../unit/main.cpp test_gltf_import.cpp test_gltf_corruption.cpp
  test_materials_and_scene.cpp test_environment.cpp test_shadow_planning.cpp test_animation.cpp test_skin.cpp
  test_tangents.cpp test_material_extensions.cpp test_draco_json.cpp test_framing.cpp test_gpu_layouts.cpp)
target_link_libraries(facet-renderer-tests PRIVATE facet_test_support facet_renderer)
# The shadow-planning, tangent and layout tests reach the renderer's own headers: pure, tested on their own.
target_include_directories(facet-renderer-tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
target_compile_definitions(facet-renderer-tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The environment tests write OpenEXR files of their own when the library is there.
if(OpenEXR_FOUND)
  target_link_libraries(facet-renderer-tests PRIVATE OpenEXR::OpenEXR)
  target_compile_definitions(facet-renderer-tests PRIVATE FACET_HAS_OPENEXR=1)
endif()
# The EXT_meshopt_compression tests make their files with the library's encoder.
if(meshoptimizer_FOUND)
  target_sources(facet-renderer-tests PRIVATE test_meshopt.cpp)
  target_link_libraries(facet-renderer-tests PRIVATE meshoptimizer::meshoptimizer)
endif()
catch_discover_tests(facet-renderer-tests TEST_PREFIX "renderer." EXTRA_ARGS --warn NoTests PROPERTIES LABELS renderer)
