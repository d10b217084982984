#include "core/edit/snap_to_model.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

#include "core/mesh/cage_checks.hpp"

namespace cagekit {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Points& v, Eigen::Index i) { return {v(i, 0), v(i, 1), v(i, 2)}; }
}  // namespace

Points snap_to_model(const Mesh& model, const Points& points, double clearance) {
  if (model.F.rows() == 0) throw Error("snapping needs a model with faces (a point cloud has no surface)");
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) throw Error("the snap clearance must be 0 or more");
  const Mesh oriented = outward_oriented(model);
  std::vector<Triangle> triangles;
  triangles.reserve(size_t(oriented.F.rows()));
  for (Eigen::Index f = 0; f < oriented.F.rows(); ++f)
    triangles.emplace_back(point(oriented.V, oriented.F(f, 0)), point(oriented.V, oriented.F(f, 1)),
                           point(oriented.V, oriented.F(f, 2)));
  const Tree tree(triangles.begin(), triangles.end());
  Points out = points;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const auto [q, face] = tree.closest_point_and_primitive(point(points, i));
    const K::Vector_3 n = face->supporting_plane().orthogonal_vector();
    const double len = std::sqrt(CGAL::to_double(n.squared_length()));
    Vec3 at(q.x(), q.y(), q.z());
    if (len > 0.0) at += clearance * Vec3(n.x(), n.y(), n.z()) / len;
    out.row(i) = at.transpose();
  }
  return out;
}

}  // namespace cagekit
