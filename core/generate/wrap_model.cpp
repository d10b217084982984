#include "core/generate/wrap_model.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <array>

namespace cagekit {

Mesh wrap_model(const Mesh& model, double alpha, double offset) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_3;
  using SM = CGAL::Surface_mesh<Point>;
  if (!(alpha > 0.0) || !(offset > 0.0)) throw Error("the wrap needs a positive alpha and offset");
  std::vector<Point> points;
  points.reserve(size_t(model.V.rows()));
  for (Eigen::Index i = 0; i < model.V.rows(); ++i) points.emplace_back(model.V(i, 0), model.V(i, 1), model.V(i, 2));
  SM wrap;
  if (model.F.rows() > 0) {
    std::vector<std::array<size_t, 3>> faces;
    faces.reserve(size_t(model.F.rows()));
    for (Eigen::Index f = 0; f < model.F.rows(); ++f)
      faces.push_back({size_t(model.F(f, 0)), size_t(model.F(f, 1)), size_t(model.F(f, 2))});
    CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  } else {
    CGAL::alpha_wrap_3(points, alpha, offset, wrap);
  }
  if (wrap.number_of_faces() == 0 || !CGAL::is_closed(wrap))
    throw Error("the alpha wrap of the model is empty or open; try a larger voxel size");
  Mesh out;
  out.V.resize(Eigen::Index(wrap.number_of_vertices()), 3);
  std::vector<int> index(wrap.num_vertices(), -1);
  int n = 0;
  for (auto v : wrap.vertices()) {
    const Point& p = wrap.point(v);
    out.V.row(n) << p.x(), p.y(), p.z();
    index[v.idx()] = n++;
  }
  out.F.resize(Eigen::Index(wrap.number_of_faces()), 3);
  int f = 0;
  for (auto face : wrap.faces()) {
    int k = 0;
    for (auto v : vertices_around_face(wrap.halfedge(face), wrap)) out.F(f, k++) = index[v.idx()];
    ++f;
  }
  return out;
}

}  // namespace cagekit
