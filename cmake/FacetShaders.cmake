# facet_add_shaders(TARGET FILES shader.glsl... [INCLUDES header.glsl...] [INCLUDE_DIRS dir...])
#
# Compiles each of FILES with facet-shaderc when TARGET builds (every variant it declares, for both backends),
# so a shader error fails the build at FILE:LINE in the build log, and copies FILES and INCLUDES into the
# `shaders/` folder beside TARGET's executable, where facet::executableDir() / "shaders" finds them. INCLUDES
# are files the shaders #include: copied and watched, not compiled on their own. Shipped in Facet's CMake
# package; Facet's own samples use it too.
function(facet_add_shaders target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "FILES;INCLUDES;INCLUDE_DIRS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "facet_add_shaders(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_FILES)
    message(FATAL_ERROR "facet_add_shaders(${target}): no FILES given")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "facet_add_shaders(${target}): no such target")
  endif()

  set(sources)
  foreach(file IN LISTS arg_FILES arg_INCLUDES)
    cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE absolute)
    if(NOT EXISTS ${absolute})
      message(FATAL_ERROR "facet_add_shaders(${target}): ${absolute} does not exist")
    endif()
    list(APPEND sources ${absolute})
  endforeach()
  set(compiled)
  foreach(file IN LISTS arg_FILES)
    cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE absolute)
    list(APPEND compiled ${absolute})
  endforeach()
  set(include_flags)
  foreach(dir IN LISTS arg_INCLUDE_DIRS)
    cmake_path(ABSOLUTE_PATH dir BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE absolute)
    list(APPEND include_flags -I ${absolute})
  endforeach()

  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.facet-shaders.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND Facet::shaderc --no-cache ${include_flags} ${compiled}
    COMMAND ${CMAKE_COMMAND} -E make_directory $<TARGET_FILE_DIR:${target}>/shaders
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${sources} $<TARGET_FILE_DIR:${target}>/shaders
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${sources} Facet::shaderc
    COMMENT "Compiling and copying the shaders of ${target}"
    VERBATIM)
  add_custom_target(${target}_facet_shaders DEPENDS ${stamp})
  add_dependencies(${target} ${target}_facet_shaders)
endfunction()
