// Mirrored editing (issue 24): which cage vertex is which one's mirror image across a plane, so
// that an edit of one is repeated on its partner.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct MirrorPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();  // unit length
  Vec3 reflect(const Vec3& p) const { return p - 2.0 * (p - point).dot(normal) * normal; }
  Vec3 reflect_direction(const Vec3& v) const { return v - 2.0 * v.dot(normal) * normal; }  // a motion's image
};

// The plane normal to world axis `axis` (0, 1, 2: x, y, z) through the centre of the model's
// axis-aligned bounding box.
MirrorPlane axis_mirror_plane(const Points& model, int axis);

// Per cage vertex, its partner: the vertex nearest its reflection, when that lies within
// `tolerance` (model units) and the pairing is mutual (each the other's nearest); a vertex within
// `tolerance` of the plane whose nearest is itself is its own partner; else -1 (unmatched).
std::vector<int> mirror_partners(const Points& cage, const MirrorPlane& plane, double tolerance);

// "auto": the axis (0, 1, 2) whose plane through the model box's centre pairs the most cage
// vertices (ties: the lower axis). Until the symmetry issue gives models their own planes.
int best_mirror_axis(const Points& cage, const Points& model, double tolerance);

}  // namespace cagekit
