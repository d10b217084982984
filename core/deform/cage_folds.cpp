#include "core/deform/cage_folds.hpp"

#include <algorithm>
#include <iterator>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/unit_scale.hpp"

namespace cagekit {

CageFolds find_cage_folds(const Mesh& rest, const Points& deformed) {
  if (deformed.rows() != rest.V.rows())
    throw Error("the deformed cage has " + std::to_string(deformed.rows()) + " vertices, the cage " +
                std::to_string(rest.V.rows()));
  CageFolds folds;
  // Each at its unit scale (unit_scale.hpp): the answers are the same, without under- or overflow.
  const Mesh moved = scaled_down(Mesh{deformed, rest.F}, unit_scale(deformed));
  const Points rest_unit = rest.V / unit_scale(rest.V);
  folds.intersecting_faces = self_intersecting_faces(moved);
  folds.self_intersecting = !folds.intersecting_faces.empty();
  for (Eigen::Index f = 0; f < rest.F.rows(); ++f) {
    auto normal = [&](const Points& V) {
      const Vec3 a = V.row(rest.F(f, 0)).transpose(), b = V.row(rest.F(f, 1)).transpose(),
                 c = V.row(rest.F(f, 2)).transpose();
      return Vec3((b - a).cross(c - a));
    };
    if (!(normal(rest_unit).dot(normal(moved.V)) > 0.0)) folds.inverted_faces.push_back(int(f));
  }
  std::set_union(folds.intersecting_faces.begin(), folds.intersecting_faces.end(), folds.inverted_faces.begin(),
                 folds.inverted_faces.end(), std::back_inserter(folds.folded));
  return folds;
}

}  // namespace cagekit
