// Pieces of a model far from the rest (issue 29): a stray triangle or an outlier of a scan. Caged
// with the model, it stretches the cage over the whole span (cow and one triangle 1e8 away: an
// 8-vertex box, E_c 0.000). Found here so that the user is told, and can cage the rest.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct FarPiece {
  int64_t vertices = 0;  // of the piece (a connected set of faces, or a loose vertex)
  double size = 0.0;     // its bounding-box diagonal, model units
  double distance = 0.0; // the gap between its box and the box of the body, model units
};

struct PieceSplit {
  std::vector<FarPiece> far;        // largest first
  std::vector<char> vertex_is_far;  // per model vertex
};

// The body is the piece with the most vertices and every piece whose box lies within the body's
// box diagonal of the body's box (taken in order of that gap, the body growing as pieces join).
// The other pieces are far: farther from the body than the body is large.
PieceSplit find_far_pieces(const Mesh& model);

// The model without the vertices marked far (and the faces using them), renumbered.
Mesh without_far_pieces(const Mesh& model, const PieceSplit& split);

// "1 piece far from the rest (3 vertices, size 0.012, 1e+08 away)" or "" without far pieces.
std::string far_pieces_text(const std::vector<FarPiece>& far);

}  // namespace cagekit
