// A cage from the model's convex hull: the fallback candidate for convex or nearly convex models
// (a ball, a box with rounded edges), where the voxel hull's staircase costs more vertices than
// the shape needs.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

// The convex hull of the model's vertices (CGAL convex_hull_3), triangulated, outward oriented,
// scaled by (1 + growth) about its vertex centroid, which lies inside it: every point of the
// model lies strictly inside the result when growth is well above 1e-7 (the vertices are
// snapped to 2^-24 of the model's size first). Throws Error when the vertices span no volume.
Mesh inflated_convex_hull(const Mesh& model, double growth);

}  // namespace cagekit
