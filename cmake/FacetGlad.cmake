# Generates the OpenGL 4.5 core and EGL 1.5 loaders with the glad command (python3-glad) into the build tree.
find_program(GLAD_EXECUTABLE glad REQUIRED)

set(FACET_GLAD_DIR ${PROJECT_BINARY_DIR}/glad)
set(FACET_GL_EXTENSIONS
    GL_ARB_texture_filter_anisotropic,GL_EXT_texture_filter_anisotropic,GL_ARB_indirect_parameters,GL_ARB_shader_draw_parameters,GL_ARB_polygon_offset_clamp)
set(FACET_EGL_EXTENSIONS
    EGL_EXT_platform_base,EGL_MESA_platform_surfaceless,EGL_KHR_no_config_context,EGL_KHR_create_context,EGL_KHR_create_context_no_error,EGL_KHR_surfaceless_context)
add_custom_command(
  OUTPUT ${FACET_GLAD_DIR}/src/gl.c ${FACET_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --extensions ${FACET_GL_EXTENSIONS}
          --out-path ${FACET_GLAD_DIR} c --loader
  COMMENT "Generating the OpenGL 4.5 core loader with glad"
  VERBATIM)
add_custom_command(
  OUTPUT ${FACET_GLAD_DIR}/src/egl.c ${FACET_GLAD_DIR}/include/glad/egl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api egl=1.5 --extensions ${FACET_EGL_EXTENSIONS}
          --out-path ${FACET_GLAD_DIR} c --loader
  DEPENDS ${FACET_GLAD_DIR}/src/gl.c
  COMMENT "Generating the EGL 1.5 loader with glad"
  VERBATIM)

add_library(facet_glad STATIC ${FACET_GLAD_DIR}/src/gl.c ${FACET_GLAD_DIR}/src/egl.c)
target_include_directories(facet_glad SYSTEM PUBLIC $<BUILD_INTERFACE:${FACET_GLAD_DIR}/include>)
# Generated code: Facet's warning flags are not for it.
target_compile_options(facet_glad PRIVATE -w)
set_target_properties(facet_glad PROPERTIES EXPORT_NAME glad)
target_link_libraries(facet_glad PUBLIC ${CMAKE_DL_LIBS})
