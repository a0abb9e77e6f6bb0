// Folders a program can predict, for the files it ships with (shaders above all), from any working folder.
#pragma once

#include <filesystem>

namespace facet {

// The folder of the running executable (Linux: /proc/self/exe). facet_add_shaders puts a program's shaders in
// its `shaders/` subfolder: `executableDir() / "shaders" / "cube.glsl"`. Error(Io) when the system cannot
// say.
std::filesystem::path executableDir();

// Facet's own shaders (the renderer's and the UI's, installed to share/facet/shaders): the first of
// $FACET_SHADER_DIR; share/facet/shaders (CMake's data folder) beside the executable's folder (an installed
// program's layout, wherever the prefix moved); `configuredDir`. Error(Io) naming each folder tried when none
// holds them.
std::filesystem::path findShaderDir(const std::filesystem::path& configuredDir);

// Linking Facet (in Facet's build, through add_subdirectory or from an installed package) defines
// FACET_SHADER_DIR_DEFAULT for the program's own code: the shaders in Facet's build folder, or the installed
// package's share/facet/shaders, computed from where it was installed to. That is why this one is inline: it
// is compiled in the program, which knows which Facet it linked; Facet's libraries never call it.
#ifdef FACET_SHADER_DIR_DEFAULT
inline std::filesystem::path defaultShaderDir() {
    return findShaderDir(FACET_SHADER_DIR_DEFAULT);
}
#endif

} // namespace facet
