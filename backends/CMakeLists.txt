# facet: the RHI with the backends this build contains (FACET_WITH_OPENGL, FACET_WITH_VULKAN). Applications
# link this target (Facet::rhi). registry.cpp is the one file that knows which backends are in; it also
# defines Device::create, so facet_core never calls back into this library.
add_library(facet STATIC registry.cpp)
target_link_libraries(facet PUBLIC facet_core PRIVATE glfw)
set_target_properties(facet PROPERTIES EXPORT_NAME rhi)
add_library(Facet::rhi ALIAS facet)

if(FACET_WITH_VULKAN)
  target_sources(facet PRIVATE
    vulkan/vk_command_list.cpp
    vulkan/vk_common.cpp
    vulkan/vk_device.cpp
    vulkan/vk_memory.cpp
    vulkan/vk_objects.cpp
    vulkan/vk_swapchain.cpp
    vulkan/vk_sync.cpp)
  target_link_libraries(facet PRIVATE Vulkan::Vulkan)
  target_compile_definitions(facet PRIVATE FACET_WITH_VULKAN=1)
endif()
if(FACET_WITH_OPENGL)
  target_sources(facet PRIVATE
    opengl/gl_command_list.cpp
    opengl/gl_context_egl.cpp
    opengl/gl_context_glfw.cpp
    opengl/gl_context_native.cpp
    opengl/gl_device.cpp
    opengl/gl_formats.cpp
    opengl/gl_objects.cpp
    opengl/gl_program_cache.cpp)
  target_link_libraries(facet PRIVATE facet_glad)
  target_compile_definitions(facet PRIVATE FACET_WITH_OPENGL=1)
endif()
