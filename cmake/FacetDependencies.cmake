# The Debian packages Facet builds on (scripts/install-deps installs them all). The optional ones each say at
# configure time what is lost without them. cmake/FacetConfig.cmake.in finds the same ones for a consumer of
# the installed package.

# Debian's glslang package refers to Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
if(FACET_WITH_VULKAN)
  find_package(Vulkan REQUIRED)
endif()
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# The command lines of the samples and tools, facet-shaderc's included (Debian: libcli11-dev, header-only).
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SPIRV_CROSS_C REQUIRED spirv-cross-c-shared)

# OpenEXR reads .exr environments (DWAA/DWAB-compressed ones too, which tinyexr cannot); without it Facet
# still reads Radiance .hdr files and says why an .exr cannot be loaded.
find_package(OpenEXR CONFIG QUIET)
if(NOT OpenEXR_FOUND)
  message(WARNING "OpenEXR not found (Debian: libopenexr-dev, which scripts/install-deps installs): "
                  "OpenEXR (.exr) environments cannot be loaded; Radiance (.hdr) ones can")
endif()
# libdraco decodes KHR_draco_mesh_compression; without it such files load only when they carry uncompressed
# data as well.
find_package(draco CONFIG QUIET)
if(NOT draco_FOUND)
  message(WARNING "draco not found (Debian: libdraco-dev, which scripts/install-deps installs): "
                  "KHR_draco_mesh_compression files cannot be decoded")
endif()
# libmeshoptimizer decodes EXT_meshopt_compression; without it such files load only when they carry
# uncompressed data as well.
find_package(meshoptimizer CONFIG QUIET)
if(NOT meshoptimizer_FOUND)
  message(WARNING "meshoptimizer not found (Debian: libmeshoptimizer-dev, which scripts/install-deps installs): "
                  "EXT_meshopt_compression files cannot be decoded")
endif()
# Dear ImGui (Debian's libimgui-dev, with its GLFW backend) for Facet::ui, which draws it through the RHI, and
# the viewer's panel; without it the viewer has no panel.
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  message(WARNING "Dear ImGui not found (Debian: libimgui-dev, which scripts/install-deps installs): "
                  "Facet::ui is not built and facet-viewer has no panel")
endif()
