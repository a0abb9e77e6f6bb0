# facet_ui (Facet::ui): Dear ImGui drawn through the public RHI. Built where Debian's libimgui-dev is installed.
if(NOT IMGUI_FOUND)
  return()
endif()
add_library(facet_ui STATIC src/imgui_renderer.cpp)
target_include_directories(facet_ui PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# ImGui's own headers and library are the program's as well: it builds its UI with them.
target_link_libraries(facet_ui PUBLIC facet_core PkgConfig::IMGUI)
set_target_properties(facet_ui PROPERTIES EXPORT_NAME ui)
add_library(Facet::ui ALIAS facet_ui)
