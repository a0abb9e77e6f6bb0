# facet_core: the RHI's public types, handle semantics and validation, and the shader pipeline.
# It knows no backend: backends implement detail/backend_interface.hpp.
add_library(facet_core STATIC
  src/backend.cpp
  src/backend_objects.cpp
  src/bound_resources.cpp
  src/cache_file.cpp
  src/capabilities.cpp
  src/command_list.cpp
  src/command_list_bindings.cpp
  src/command_list_transfers.cpp
  src/descriptions.cpp
  src/device.cpp
  src/error.cpp
  src/format.cpp
  src/frames_in_flight.cpp
  src/hazard_tracker.cpp
  src/image.cpp
  src/log.cpp
  src/program_paths.cpp
  src/resources.cpp
  src/shader/compiler.cpp
  src/shader/glsl_backend.cpp
  src/shader/glslang_frontend.cpp
  src/shader/preprocessor.cpp
  src/shader/reflection.cpp
  src/shader/serialization.cpp
  src/shader/shader_types.cpp)
target_include_directories(facet_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Facet's public headers are C++20.
target_compile_features(facet_core PUBLIC cxx_std_20)
set_target_properties(facet_core PROPERTIES EXPORT_NAME core)
add_library(Facet::core ALIAS facet_core)
# Where a program that links Facet finds Facet's shaders (facet::defaultShaderDir, program_paths.hpp): the copy
# in this build folder, or the installed one under the package's own prefix, wherever that was installed to.
target_compile_definitions(facet_core INTERFACE
  "$<BUILD_INTERFACE:FACET_SHADER_DIR_DEFAULT=\"${PROJECT_BINARY_DIR}/${FACET_SHADER_INSTALL_DIR}\">"
  "$<INSTALL_INTERFACE:FACET_SHADER_DIR_DEFAULT=\"$<INSTALL_PREFIX>/${FACET_SHADER_INSTALL_DIR}\">")
add_custom_target(facet_shaders ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders
          ${PROJECT_BINARY_DIR}/${FACET_SHADER_INSTALL_DIR}
  COMMENT "Copying Facet's shaders to ${FACET_SHADER_INSTALL_DIR}")
add_dependencies(facet_core facet_shaders)
target_compile_definitions(facet_core PRIVATE FACET_SPIRV_CROSS_VERSION="${SPIRV_CROSS_C_VERSION}"
  # The shaders' folder under an installed prefix, which an installed program finds beside its bin/.
  FACET_SHADER_INSTALL_DIR="${FACET_SHADER_INSTALL_DIR}")
target_link_libraries(facet_core
  PRIVATE PkgConfig::STB
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          spirv-cross-glsl spirv-cross-core)
