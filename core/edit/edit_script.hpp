// A list of cage edits applied in order, as `cagekit-cli edit --ops OPS.json` takes it (issue 24).
//
// OPS.json: a JSON array; each element one edit, by vertex numbers of the cage as it is at that
// step (new vertices are appended, in op order; a removed vertex renumbers those after it):
//   {"op": "move", "vertex": i, "to": [x, y, z]}
//   {"op": "split_edge", "edge": [i, j]}           a new vertex at the midpoint
//   {"op": "subdivide_face", "face": [i, j, k]}    a new vertex at the centroid
//   {"op": "collapse_edge", "edge": [i, j]}        j into i
//   {"op": "delete_vertex", "vertex": i}           its hole filled (delete_vertex, cage_edit.hpp)
//   {"op": "flip_edge", "edge": [i, j]}
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/edit/cage_edit.hpp"
#include "core/edit/mirror_pairs.hpp"

namespace cagekit {

struct EditOp {
  enum class Kind { Move, SplitEdge, SubdivideFace, CollapseEdge, DeleteVertex, FlipEdge };
  Kind kind = Kind::Move;
  std::array<int, 3> v{-1, -1, -1};  // the vertex, the edge's two or the face's three
  Vec3 to = Vec3::Zero();            // Move
};
const char* edit_op_name(EditOp::Kind kind);  // as the file spells it

// Parses OPS.json's text (`shown` names it). Error naming the op's position (from 1) for broken
// JSON, a value that is not an array, an unknown op, a missing or malformed field.
std::vector<EditOp> parse_edit_ops(const std::string& text, const std::string& shown);

// One op applied, and with `mirror` repeated on the mirror partners (mirror_partners of the cage
// before the op, `tolerance` in model units): a move's partner goes to the reflected position; an
// edge's, face's or vertex's partner gets the same edit, unless it is the same element (it lies
// across the plane) or some corner has no partner (then `*mirrored` stays false). EditRefused
// (nothing changed) when the op or its mirror image is refused.
EditResult apply_edit_op(const Mesh& cage, const EditOp& op, const std::optional<MirrorPlane>& mirror = std::nullopt,
                         double tolerance = 0.0, bool* mirrored = nullptr);

}  // namespace cagekit
