add_subdirectory(shaderc)
add_subdirectory(info)
add_subdirectory(reference)
