#include "encoded_images.hpp"

// A private copy of the encoder: the importer's copy (inside tinygltf) is not part of any interface.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace facet::test {
namespace {

std::vector<uint8_t> gradient(int width, int height) {
    std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint8_t* p = &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
            p[0] = uint8_t(x * 255 / width);
            p[1] = uint8_t(y * 255 / height);
            p[2] = 128;
            p[3] = 255;
        }
    return rgba;
}

void append(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* bytes = static_cast<const uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

} // namespace

std::vector<uint8_t> encodedPng(int width, int height) {
    std::vector<uint8_t> out;
    stbi_write_png_to_func(append, &out, width, height, 4, gradient(width, height).data(), width * 4);
    return out;
}

std::vector<uint8_t> encodedJpeg(int width, int height) {
    std::vector<uint8_t> out;
    stbi_write_jpg_to_func(append, &out, width, height, 4, gradient(width, height).data(), 90);
    return out;
}

} // namespace facet::test
