// Symmetric cages (issue 26): a cage exactly mirror-symmetric across a plane. Everything here
// works in a frame where the plane is a coordinate plane through 0 and mirroring negates that
// coordinate (exact, so a vertex and its partner are each other's images bit for bit there).
// generate_cage maps to and from it.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/edit/mirror_pairs.hpp"
#include "core/generate/oriented_box.hpp"
#include "core/mesh/mesh.hpp"

namespace cagekit {

// The plane's frame as a box (for world_to_box / box_to_world): centre the plane's point, first
// axis its normal, the axes right-handed; extents zero.
OrientedBox mirror_plane_frame(const MirrorPlane& plane);

// The model and its mirror image across x = 0 as one triangle soup (the image's faces reversed,
// so both stay outward oriented). The soup overlaps itself; the voxels, the wrap and the checks
// take soups.
Mesh with_mirror_image(const Mesh& model);

// Below, the plane is where coordinate `axis` is 0, and mirroring negates that coordinate.
struct MirroredCage {
  Mesh cage;
  std::vector<std::array<int, 2>> pairs;  // (i, j): vertex j is vertex i mirrored
  std::vector<int> on_plane;              // vertices on the plane (their own images)
};

// The half of `cage` (closed) on side `side` (+1 or -1), cut at the plane by CGAL's clip, and
// its mirror image, stitched along the cut: a closed mesh whose faces map to faces. nullopt when
// the cut leaves nothing or a half that does not stitch (an open border off the plane, a piece
// lying in the plane); the caller checks the result (a half touching the plane away from the
// cut gives a self-touching cage).
std::optional<MirroredCage> mirrored_half(const Mesh& cage, int side, int axis = 0);

// The pairing of a cage that is exactly its own mirror image (every vertex's image is a vertex,
// bit for bit, and every face's image a face); nullopt when it is not.
std::optional<MirroredCage> exact_mirror_pairing(const Mesh& cage, int axis = 0);

}  // namespace cagekit
