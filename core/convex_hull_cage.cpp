#include "convex_hull_cage.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <vector>

namespace cagekit {

Mesh inflated_convex_hull(const Mesh& model, double growth) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  // The points snapped to multiples of 2^-24 of the model's size (a power of two): a rotated or
  // moved copy, the same in the box frame but for rounding, gets the same points and so the same
  // hull, where rounding decided which near-coplanar points (flat faces) are hull vertices and
  // how a flat face is triangulated. The growth (about a voxel) dwarfs the snap (6e-8 of the size).
  const double size = (model.V.colwise().maxCoeff() - model.V.colwise().minCoeff()).maxCoeff();
  const double step = size > 0.0 ? std::ldexp(1.0, std::ilogb(size) - 24) : 1.0;
  auto snap = [step](double x) { return std::round(x / step) * step; };
  std::vector<K::Point_3> points;
  points.reserve(size_t(model.V.rows()));
  for (Eigen::Index i = 0; i < model.V.rows(); ++i)
    points.emplace_back(snap(model.V(i, 0)), snap(model.V(i, 1)), snap(model.V(i, 2)));
  SurfaceMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  if (hull.number_of_faces() < 4) throw Error("the model's vertices span no volume: no convex hull");
  Mesh m;
  m.V.resize(Eigen::Index(hull.number_of_vertices()), 3);
  std::vector<int> id(hull.num_vertices(), -1);
  int n = 0;
  for (auto v : hull.vertices()) {
    const auto& p = hull.point(v);
    m.V.row(n) << p.x(), p.y(), p.z();
    id[v.idx()] = n++;
  }
  m.F.resize(Eigen::Index(hull.number_of_faces()), 3);
  int f = 0;
  for (auto face : hull.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) m.F(f, k++) = id[v.idx()];
    ++f;
  }
  sort_canonically(m);  // the hull's order depends on memory addresses
  const Eigen::RowVector3d centre = m.V.colwise().mean();
  m.V = ((m.V.rowwise() - centre) * (1.0 + growth)).rowwise() + centre;
  return m;
}

}  // namespace cagekit
