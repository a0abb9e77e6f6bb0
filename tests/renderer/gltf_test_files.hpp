// What the glTF import tests share: a byte buffer built field by field, and the message a file's import fails
// with.
#pragma once

#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace facet::test {

// A little-endian byte buffer built field by field.
struct Bytes {
    std::vector<uint8_t> data;
    template <class T>
    Bytes& put(T v) {
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        data.insert(data.end(), p, p + sizeof(T));
        return *this;
    }
};

// A 1x1 PNG, for the textures a test file's materials name.
inline void writePixelPng(const std::filesystem::path& file) {
    const uint8_t png[] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48,
                           0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
                           0x00, 0x90, 0x77, 0x53, 0xDE, 0x00, 0x00, 0x00, 0x0C, 0x49, 0x44, 0x41, 0x54, 0x08,
                           0xD7, 0x63, 0xF8, 0xCF, 0xC0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18, 0xDD, 0x8D,
                           0xB0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
}

// loadGltf's error message for `file`, or "loaded" when it loads.
inline std::string gltfError(const std::filesystem::path& file) {
    try {
        renderer::loadGltf(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "loaded";
}

} // namespace facet::test
