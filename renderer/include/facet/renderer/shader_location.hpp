// Where the renderer's shaders are, found without the program having to say.
//
// Linking Facet::renderer (in Facet's build, through add_subdirectory or from an installed package) defines
// FACET_RENDERER_SHADER_DIR for the program's own code: the shaders in Facet's build folder, or in the
// installed package's share/facet/shaders, computed from where the package was installed to. That is why
// defaultShaderDir() is inline: it is compiled in the program, which knows which Facet it linked; the
// renderer's library never calls it.
#pragma once

#include <filesystem>

namespace facet::renderer {

// The first of: $FACET_SHADER_DIR; share/facet/shaders beside the executable's folder (an installed program's
// layout, wherever the prefix moved); `configuredDir`. Error(Io) naming each folder tried when none holds
// the renderer's shaders.
std::filesystem::path findShaderDir(const std::filesystem::path& configuredDir);

#ifdef FACET_RENDERER_SHADER_DIR
inline std::filesystem::path defaultShaderDir() {
    return findShaderDir(FACET_RENDERER_SHADER_DIR);
}
#endif

} // namespace facet::renderer
