#include "stock_cage.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/alpha_wrap_3.h>

#include <array>
#include <vector>

#include "bench_support.hpp"
#include "core/mesh/from_surface_mesh.hpp"

namespace cagekit::bench {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SM>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
namespace SMS = CGAL::Surface_mesh_simplification;

// Refuses a collapse whose new triangles are degenerate or meet the model.
struct ModelFilter {
  const Tree* tree;
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile,
                                                      boost::optional<typename Profile::Point> op) const {
    if (!op) return op;
    const auto& vpm = profile.vertex_point_map();
    const auto& triangles = profile.triangles();
    auto it = triangles.begin();
    if (profile.left_face_exists()) ++it;
    if (profile.right_face_exists()) ++it;
    for (; it != triangles.end(); ++it) {
      const K::Triangle_3 t(get(vpm, it->v0), *op, get(vpm, it->v2));  // v1 is the placed vertex
      if (t.is_degenerate() || tree->do_intersect(t)) return boost::none;
    }
    return op;
  }
};

struct FaceCountStop {
  size_t faces;
  template <typename FT, typename Profile>
  bool operator()(const FT&, const Profile&, size_t, size_t current_edges) const {
    return current_edges * 2 <= faces * 3;  // closed triangle mesh: 2E = 3F
  }
};

}  // namespace

StockCage stock_cage(const Mesh& model, int target_faces) {
  StockCage out;
  const double t0 = now_ms();
  std::vector<Point> points;
  for (Eigen::Index i = 0; i < model.V.rows(); ++i) points.emplace_back(model.V(i, 0), model.V(i, 1), model.V(i, 2));
  std::vector<std::array<size_t, 3>> triangles;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    triangles.push_back({size_t(model.F(f, 0)), size_t(model.F(f, 1)), size_t(model.F(f, 2))});
  const double diag = bounding_diagonal(model.V);
  SM wrap;
  CGAL::alpha_wrap_3(points, triangles, 0.05 * diag, 0.01 * diag, wrap);
  out.wrap_ms = now_ms() - t0;

  // The AABB tree over the model's triangles, as a triangle soup (the model may not be a
  // valid halfedge mesh): one Surface_mesh face per triangle, vertices unshared.
  SM soup;
  for (const auto& f : triangles) {
    auto a = soup.add_vertex(points[f[0]]), b = soup.add_vertex(points[f[1]]), c = soup.add_vertex(points[f[2]]);
    soup.add_face(a, b, c);
  }
  Tree tree(faces(soup).first, faces(soup).second, soup);
  tree.accelerate_distance_queries();
  SMS::edge_collapse(wrap, FaceCountStop{size_t(target_faces)},
                     CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SM>())
                         .get_placement(SMS::LindstromTurk_placement<SM>())
                         .filter(ModelFilter{&tree}));
  out.cage = from_surface_mesh(wrap);
  out.simplify_ms = now_ms() - t0 - out.wrap_ms;
  return out;
}

}  // namespace cagekit::bench
