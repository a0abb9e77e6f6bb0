# facet_renderer: scenes, materials, glTF import and the PBR forward pass, written against the public RHI only.
add_library(facet_renderer STATIC
  src/animator.cpp
  src/default_scene.cpp
  src/draw_list.cpp
  src/environment.cpp
  src/environment_exr.cpp
  src/forward_targets.cpp
  src/gltf_draco_json.cpp
  src/gltf_meshopt_json.cpp
  src/gltf_loader.cpp
  src/gpu_scene.cpp
  src/gltf_prechecks.cpp
  src/gpu_culling.cpp
  src/image_based_lighting.cpp
  src/material_variant.cpp
  src/mesh_deformer.cpp
  src/mip_chain.cpp
  src/scene.cpp
  src/scene_lights.cpp
  src/scene_pipelines.cpp
  src/scene_renderer.cpp
  src/tinygltf_implementation.cpp
  src/shadow_maps.cpp
  src/sheen_albedo.cpp
  src/tangent_generation.cpp
  src/visible_set.cpp)
target_include_directories(facet_renderer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(facet_renderer PROPERTIES EXPORT_NAME renderer)
add_library(Facet::renderer ALIAS facet_renderer)

# The CPU ground truth: the BRDF from its formulas, independent of the shaders. No RHI. For Facet's own tools,
# benchmarks and tests only: not installed.
if(FACET_BUILD_TOOLS OR FACET_BUILD_SAMPLES OR FACET_BUILD_TESTS)
  add_library(facet_reference STATIC src/reference_brdf.cpp src/reference_environment.cpp src/reference_renderer.cpp)
  target_include_directories(facet_reference PUBLIC include)
  target_link_libraries(facet_reference PUBLIC facet_renderer glm::glm)
endif()
target_compile_definitions(facet_renderer PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE)
target_link_libraries(facet_renderer PUBLIC facet glm::glm
                                     PRIVATE PkgConfig::STB $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
if(draco_FOUND)
  target_sources(facet_renderer PRIVATE src/draco_decoding.cpp)
  target_link_libraries(facet_renderer PRIVATE draco::draco)
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_DRACO=1)
else()
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_DRACO=0)
endif()
if(meshoptimizer_FOUND)
  target_sources(facet_renderer PRIVATE src/meshopt_decoding.cpp)
  target_link_libraries(facet_renderer PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_MESHOPT=1)
else()
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_MESHOPT=0)
endif()
if(OpenEXR_FOUND)
  target_link_libraries(facet_renderer PRIVATE OpenEXR::OpenEXR)
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_OPENEXR=1)
else()
  target_compile_definitions(facet_renderer PRIVATE FACET_HAS_OPENEXR=0)
endif()
# tinygltf's implementation is third-party code: its warnings are not ours to fix. Facet's glTF code is not
# exempt: it includes only tinygltf's declarations, from a system header.
set_source_files_properties(src/tinygltf_implementation.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-error")
