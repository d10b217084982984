// Unit sphere as a subdivided icosahedron: a closed, outward, 2-manifold test and asset primitive.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

// Icosahedron subdivided `levels` times (each triangle into four), vertices on the unit sphere:
// 10 * 4^levels + 2 vertices, 20 * 4^levels faces.
Mesh icosphere(int levels);

}  // namespace cagekit
