add_subdirectory(shaderc)
