// libFuzzer target: the glTF importer on arbitrary bytes, through the file API applications use. Input
// starting with the GLB magic is written as a .glb, anything else as a .gltf. Beyond crashes, it fails on
// an error that does not name the file, an exception that is not facet::Error, and a scene that breaks the
// invariants the renderer relies on.
#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "scene_invariants.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

std::filesystem::path folderPath() {
    return std::filesystem::temp_directory_path() / ("facet-fuzz-gltf-" + std::to_string(::getpid()));
}

void removeFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(folderPath(), ignored);
}

const std::filesystem::path& inputFolder() {
    static const std::filesystem::path folder = [] {
        std::filesystem::create_directories(folderPath());
        std::atexit(removeFolder);
        return folderPath();
    }();
    return folder;
}

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "fuzz_gltf_import: %s\n", what.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
    const std::filesystem::path file = inputFolder() / (binary ? "input.glb" : "input.gltf");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try {
        const facet::renderer::GltfLoadResult result = facet::renderer::loadGltf(file);
        if (const std::string violation = facet::test::sceneInvariantViolation(result.scene); !violation.empty())
            broken("a loaded scene breaks an invariant: " + violation);
    } catch (const facet::Error& e) {
        const std::string message = e.what();
        if (message.rfind(file.string() + ": ", 0) != 0) broken("an error that does not name the file: " + message);
    }
    return 0;
}
