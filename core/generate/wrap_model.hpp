// The start surface of tightening: CGAL's alpha wrap of the model (Portaneri et al. 2022), a
// closed, 2-manifold, self-intersection-free surface strictly outside the model at about
// `offset` from it, that enters cavities wider than about `alpha`.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

// alpha, offset: model units, > 0. Wraps the triangles (a soup: no manifold or closed input
// needed), or the points of a point cloud (no faces); a mesh's loose vertices are not wrapped. Throws Error when the wrap fails or is not a closed mesh.
Mesh wrap_model(const Mesh& model, double alpha, double offset);

}  // namespace cagekit
