// Midpoint subdivision: every triangle into four, through its edges' midpoints. The surface is
// the same point set (so a cage stays a cage), with about four times the vertices.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

// Triangle mesh in, triangle mesh out: the original vertices first, in their order, then one
// per edge; each face (a, b, c) becomes (a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca).
Mesh subdivide_midpoints(const Mesh& m);

}  // namespace cagekit
