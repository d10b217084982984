#include "convex_hull_cage.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <vector>

namespace cagekit {

Mesh inflated_convex_hull(const Mesh& model, double growth) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  std::vector<K::Point_3> points;
  points.reserve(size_t(model.V.rows()));
  for (Eigen::Index i = 0; i < model.V.rows(); ++i) points.emplace_back(model.V(i, 0), model.V(i, 1), model.V(i, 2));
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
