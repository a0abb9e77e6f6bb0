// Folders a program can predict, for finding the files it ships with (shaders above all) from any working
// folder.
#pragma once

#include <filesystem>

namespace facet {

// The folder of the running executable (Linux: /proc/self/exe). facet_add_shaders puts a program's shaders in
// its `shaders/` subfolder: `executableDir() / "shaders" / "cube.glsl"`. Error(Io) when the system cannot
// say.
std::filesystem::path executableDir();

} // namespace facet
