# What `cmake --install` puts under the prefix (docs/architecture.md, "The installed package"):
#   include/facet/...                 the public headers (core, window, renderer, ui)
#   lib/libfacet*.a                   the libraries, static
#   bin/facet-shaderc, facet-info, facet-reference, facet-viewer
#   share/facet/shaders/              Facet's shaders (renderer, UI), found by facet::defaultShaderDir()
#   lib/cmake/Facet/                  FacetConfig.cmake, its version file, the targets, facet_add_shaders
#   lib/pkgconfig/facet.pc
include(CMakePackageConfigHelpers)

set(FACET_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Facet)
set(facet_libraries facet_core facet facet_window facet_renderer)
if(TARGET facet_ui)
  list(APPEND facet_libraries facet_ui)
endif()
if(FACET_WITH_OPENGL)
  # Built by Facet and linked privately by facet; a static link needs it too.
  list(APPEND facet_libraries facet_glad)
endif()
install(TARGETS ${facet_libraries} EXPORT FacetTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(facet_programs facet-shaderc)
if(FACET_BUILD_TOOLS)
  list(APPEND facet_programs facet-info facet-reference)
endif()
if(FACET_BUILD_SAMPLES)
  list(APPEND facet_programs facet-viewer)
endif()
install(TARGETS ${facet_programs} EXPORT FacetTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY core/include/facet window/include/facet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET facet_ui)
  install(DIRECTORY ui/include/facet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
# The CPU reference renderer's headers belong to facet_reference, which stays in Facet's build.
install(DIRECTORY renderer/include/facet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN "reference_*" EXCLUDE)
install(DIRECTORY shaders/ DESTINATION ${FACET_SHADER_INSTALL_DIR})

install(EXPORT FacetTargets NAMESPACE Facet:: DESTINATION ${FACET_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/FacetConfig.cmake.in ${PROJECT_BINARY_DIR}/FacetConfig.cmake
                              INSTALL_DESTINATION ${FACET_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FacetConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FacetConfig.cmake ${PROJECT_BINARY_DIR}/FacetConfigVersion.cmake
              cmake/FacetShaders.cmake
        DESTINATION ${FACET_CMAKE_INSTALL_DIR})

# facet.pc lists every library a static link needs, Debian 12's names; its prefix is relative to the file, so
# the installed tree can move.
file(RELATIVE_PATH FACET_PC_PREFIX_FROM_PCFILEDIR
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
set(FACET_PC_REQUIRES "glfw3 glm stb")
set(FACET_PC_LIBS "-lfacet_renderer -lfacet_window -lfacet -lfacet_core")
if(TARGET facet_ui)
  set(FACET_PC_LIBS "-lfacet_ui ${FACET_PC_LIBS}")
  string(APPEND FACET_PC_REQUIRES " imgui")
endif()
if(FACET_WITH_OPENGL)
  string(APPEND FACET_PC_LIBS " -lfacet_glad")
endif()
if(FACET_WITH_VULKAN)
  string(APPEND FACET_PC_REQUIRES " vulkan")
endif()
string(APPEND FACET_PC_LIBS " -lSPIRV -lglslang -lMachineIndependent -lOGLCompiler -lOSDependent -lGenericCodeGen"
       " -lSPIRV-Tools-opt -lSPIRV-Tools -lglslang-default-resource-limits -lspirv-cross-glsl -lspirv-cross-core"
       " -lpthread -ldl")
if(draco_FOUND)
  string(APPEND FACET_PC_LIBS " -ldraco")
endif()
if(meshoptimizer_FOUND)
  string(APPEND FACET_PC_LIBS " -lmeshoptimizer")
endif()
if(OpenEXR_FOUND)
  string(APPEND FACET_PC_REQUIRES " OpenEXR")
endif()
configure_file(cmake/facet.pc.in ${PROJECT_BINARY_DIR}/facet.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/facet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
