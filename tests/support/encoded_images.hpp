// Small PNG and JPEG files made in memory, for tests that embed or damage images.
#pragma once

#include <cstdint>
#include <vector>

namespace facet::test {

// A width x height RGBA8 gradient, encoded.
std::vector<uint8_t> encodedPng(int width, int height);
std::vector<uint8_t> encodedJpeg(int width, int height);

} // namespace facet::test
