# facet_window (Facet::window): a GLFW window made the way a device on either backend needs it.
add_library(facet_window STATIC src/window.cpp)
target_include_directories(facet_window PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(facet_window PUBLIC facet_core PRIVATE glfw)
set_target_properties(facet_window PROPERTIES EXPORT_NAME window)
add_library(Facet::window ALIAS facet_window)
