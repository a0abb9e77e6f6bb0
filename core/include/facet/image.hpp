// CPU images for read-back results: conversion of any colour format to float RGBA, and PNG output.
#pragma once

#include "facet/resources.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace facet {

// Linear-memory float RGBA, rows from the top. sRGB data is kept as stored (not decoded).
struct ImageRGBA32F {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<std::array<float, 4>> pixels;

    const std::array<float, 4>& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// Any colour or depth format as float RGBA: unorm channels map to [0,1], missing channels read 0 (alpha 1),
// depth goes to red.
ImageRGBA32F toRGBA32F(const TextureData& data);

// Writes 8-bit RGBA; float channels are clamped to [0,1] and rounded. Throws Error(Io) on failure.
void writePng(const std::filesystem::path& path, const ImageRGBA32F& image);
void writePng(const std::filesystem::path& path, const TextureData& data);

} // namespace facet
