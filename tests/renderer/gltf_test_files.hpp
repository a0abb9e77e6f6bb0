// What the glTF import tests share: a byte buffer built field by field, and the message a file's import fails
// with.
#pragma once

#include "facet/error.hpp"
#include "facet/renderer/gltf_loader.hpp"

#include <cstdint>
#include <filesystem>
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
