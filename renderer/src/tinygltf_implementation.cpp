// tinygltf's implementation, alone in its translation unit: it is third-party code, built with its warnings
// left to its authors, so that Facet's own glTF code is held to the project's warnings.
#define TINYGLTF_IMPLEMENTATION
#include "tinygltf_config.hpp"
