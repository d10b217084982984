#include "core/generate/wrap_model.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <array>

#include "core/mesh/from_surface_mesh.hpp"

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
    throw Error("the alpha wrap of the model is empty or open");
  return from_surface_mesh(wrap);
}

}  // namespace cagekit
