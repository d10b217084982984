// Snap to the model (issue 24): cage vertices pulled onto the model's surface at a chosen
// clearance, for a cage fitted by hand around a part.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// Each of `points` goes to the point of the model's surface closest to it, then `clearance`
// (model units, >= 0) out along the normal of the model's face there (the faces oriented outward
// first, as for E_c; a model that cannot be oriented keeps its faces' own orientation). Error for
// a model without faces or a negative or non-finite clearance. CGAL's AABB tree: one query per
// point.
Points snap_to_model(const Mesh& model, const Points& points, double clearance);

}  // namespace cagekit
