# facet: the RHI with every backend built in. Applications link this target.
add_library(facet STATIC
  registry.cpp
  vulkan/vk_command_list.cpp
  vulkan/vk_common.cpp
  vulkan/vk_device.cpp
  vulkan/vk_memory.cpp
  vulkan/vk_objects.cpp
  vulkan/vk_swapchain.cpp
  vulkan/vk_sync.cpp
  opengl/gl_command_list.cpp
  opengl/gl_context_egl.cpp
  opengl/gl_context_glfw.cpp
  opengl/gl_device.cpp
  opengl/gl_formats.cpp
  opengl/gl_objects.cpp
  opengl/gl_program_cache.cpp)
target_link_libraries(facet PUBLIC facet_core PRIVATE facet_glad glfw Vulkan::Vulkan)

# facet_core's Device::create calls detail::createBackend, defined here: the two static libraries resolve
# each other, and CMake repeats them on the link line.
target_link_libraries(facet_core INTERFACE facet)
