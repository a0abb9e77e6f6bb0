// How Facet uses tinygltf, the same in every translation unit that includes it: images are decoded by Facet
// (stb_image, with its own checks), nothing is written, C++14 mode.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_USE_CPP14
#include <tiny_gltf.h>
