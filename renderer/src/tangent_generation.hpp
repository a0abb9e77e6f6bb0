// Tangent frames for primitives that have a normal map but no TANGENT, as the glTF specification asks clients
// to make them: by the MikkTSpace algorithm (M. Mikkelsen, "Simulation of Wrinkled Surfaces Revisited",
// 2008), written here from its published description.
#pragma once

#include "facet/renderer/scene.hpp"

#include <cstdint>

namespace facet::renderer::detail {

struct TangentGeneration {
    bool generated = false;     // false: no triangle has a usable texture mapping; tangents stay empty
    uint32_t splitVertices = 0; // vertices copied because their triangles' frames disagree (mirrored UVs)
    uint32_t fallbackVertices =
        0; // vertices touched only by degenerate triangles: any tangent of their plane
};

// Fills p.tangents from its positions, normals and texture coordinate set `texCoord` (0 or 1), splitting the
// vertices where MikkTSpace's frames disagree. A primitive whose mapping is degenerate everywhere is left
// without tangents, for the shader's screen-space frame.
TangentGeneration generateTangents(Primitive& p, uint32_t texCoord);

// Appends a copy of vertex `v` (every stream, skin and morph target) and returns its index.
uint32_t appendVertexCopy(Primitive& p, uint32_t v);

} // namespace facet::renderer::detail
