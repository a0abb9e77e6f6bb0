// The viewer's built-in scene, generated in code so that it needs no asset files: a 7x7 grid of spheres
// sweeping metallic (rows) against roughness (columns), a floor, a textured and normal-mapped sphere, two
// lights.
#pragma once

#include "facet/renderer/scene.hpp"

namespace facet::renderer {

Scene makeDefaultScene();

// A UV sphere with normals, tangents and texture coordinates.
Primitive makeSphere(float radius, uint32_t segments, uint32_t rings);

} // namespace facet::renderer
