// The stock recipe a user can write with CGAL alone, the reference cagekit's tightness is judged
// by (DESIGN.md, "Tightness"): alpha_wrap_3 of the model's triangles (alpha 0.05, offset 0.01 of
// the bounding-box diagonal), then Surface_mesh_simplification::edge_collapse with Lindstrom-Turk
// cost and placement down to 196 faces, refusing any collapse whose new triangles are degenerate
// or meet the model (AABB tree of the model's triangles).
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit::bench {

struct StockCage {
  Mesh cage;
  double wrap_ms = 0.0, simplify_ms = 0.0;
};

StockCage stock_cage(const Mesh& model, int target_faces = 196);

}  // namespace cagekit::bench
