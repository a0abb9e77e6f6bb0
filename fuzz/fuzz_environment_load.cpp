// libFuzzer target: the environment loader on arbitrary bytes, through the file API applications use. Beyond
// crashes, it fails on an error that does not name the file, an exception that is not facet::Error, and a
// panorama whose shape or texels break what the renderer relies on (finite, non-negative, at most
// kMaxRadiance, one texel per width x height).
#include "facet/error.hpp"
#include "facet/renderer/environment.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

std::filesystem::path folderPath() {
    return std::filesystem::temp_directory_path() / ("facet-fuzz-environment-" + std::to_string(::getpid()));
}

void removeFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(folderPath(), ignored);
}

const std::filesystem::path& inputFile() {
    static const std::filesystem::path file = [] {
        std::filesystem::create_directories(folderPath());
        std::atexit(removeFolder);
        return folderPath() / "input.hdr";
    }();
    return file;
}

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "fuzz_environment_load: %s\n", what.c_str());
    std::abort();
}

void checkPanorama(const facet::renderer::Panorama& p) {
    using facet::renderer::kMaxRadiance;
    if (p.width == 0 || p.height == 0 || p.texels.size() != size_t(p.width) * p.height)
        broken("a panorama of " + std::to_string(p.width) + "x" + std::to_string(p.height) + " with " +
               std::to_string(p.texels.size()) + " texels");
    for (const auto& t : p.texels)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(t[c]) || t[c] < 0.0f || t[c] > kMaxRadiance)
                broken("a texel channel of " + std::to_string(t[c]));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::filesystem::path& file = inputFile();
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try {
        checkPanorama(facet::renderer::loadPanorama(file).panorama);
    } catch (const facet::Error& e) {
        const std::string message = e.what();
        if (message.rfind(file.string() + ": ", 0) != 0)
            broken("an error that does not name the file: " + message);
    }
    return 0;
}
