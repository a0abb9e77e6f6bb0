# Facet presenting into a window of the application's own windowing library (NativeSurface), on both backends.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(facet-native-surface-app native_surface_app.cpp)
target_link_libraries(facet-native-surface-app PRIVATE facet glfw Vulkan::Vulkan)
foreach(backend opengl vulkan)
  add_test(NAME native-surface.${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/native_surface.py
            $<TARGET_FILE:facet-native-surface-app> ${backend})
  set_tests_properties(native-surface.${backend} PROPERTIES LABELS "window;native-surface" TIMEOUT 120
    ENVIRONMENT "XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/test-runtime")
endforeach()
