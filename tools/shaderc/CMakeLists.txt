# Without FACET_BUILD_TOOLS (or FACET_INSTALL, which installs it) facet-shaderc is built only when
# facet_add_shaders needs it.
if(FACET_BUILD_TOOLS OR FACET_INSTALL)
  add_executable(facet-shaderc main.cpp)
else()
  add_executable(facet-shaderc EXCLUDE_FROM_ALL main.cpp)
endif()
target_link_libraries(facet-shaderc PRIVATE facet_core facet_sample_support)
set_target_properties(facet-shaderc PROPERTIES EXPORT_NAME shaderc)
add_executable(Facet::shaderc ALIAS facet-shaderc)
