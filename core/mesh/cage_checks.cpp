#include "core/mesh/cage_checks.hpp"
#include "core/mesh/unit_scale.hpp"

#include <algorithm>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "core/mesh/mesh_topology.hpp"
#include "core/mesh/model_clearance.hpp"

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

K::Point_3 P(const Mesh& m, int i) { return K::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2)); }

SurfaceMesh to_surface_mesh(const Mesh& m) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vi.push_back(sm.add_vertex(P(m, int(i))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (sm.add_face(vi[m.F(f, 0)], vi[m.F(f, 1)], vi[m.F(f, 2)]) == SurfaceMesh::null_face())
      return SurfaceMesh();  // not manifold: callers treat an empty mesh as failing
  return sm;
}

int64_t count_points_not_inside(const SurfaceMesh& sm, const Points& points) {
  if (sm.number_of_faces() == 0) return points.rows();
  // Each thread owns its query object (it builds an AABB tree on first use).
  int64_t outside = 0;
#pragma omp parallel reduction(+ : outside)
  {
    CGAL::Side_of_triangle_mesh<SurfaceMesh, K> inside(sm);
#pragma omp for schedule(static)
    for (Eigen::Index v = 0; v < points.rows(); ++v)
      if (inside(K::Point_3(points(v, 0), points(v, 1), points(v, 2))) != CGAL::ON_BOUNDED_SIDE) ++outside;
  }
  return outside;
}

}  // namespace

bool is_outward_oriented(const Mesh& model) {
  return model.F.rows() == 0 || (consistently_oriented(model) && signed_volume(model) >= 0.0);
}

Mesh outward_oriented(const Mesh& model) {
  if (is_outward_oriented(model)) return model;
  namespace PMP = CGAL::Polygon_mesh_processing;
  try {
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    for (Eigen::Index i = 0; i < model.V.rows(); ++i) points.push_back(P(model, int(i)));
    for (Eigen::Index f = 0; f < model.F.rows(); ++f)
      polygons.push_back({std::size_t(model.F(f, 0)), std::size_t(model.F(f, 1)), std::size_t(model.F(f, 2))});
    if (!PMP::orient_polygon_soup(points, polygons)) return model;  // it had to duplicate points
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    // orient_to_bound_a_volume needs a valid, closed mesh free of self-intersections (found by
    // the fuzzer: a self-intersecting soup crashed it).
    if (!CGAL::is_valid_polygon_mesh(sm) || !CGAL::is_closed(sm) || PMP::does_self_intersect(sm)) return model;
    PMP::orient_to_bound_a_volume(sm);
    Mesh out;
    out.V.resize(Eigen::Index(sm.number_of_vertices()), 3);
    for (auto v : sm.vertices()) {
      const auto& p = sm.point(v);
      out.V.row(v.idx()) << p.x(), p.y(), p.z();
    }
    out.F.resize(Eigen::Index(sm.number_of_faces()), 3);
    for (auto f : sm.faces()) {
      int k = 0;
      for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) out.F(f.idx(), k++) = int(v.idx());
    }
    return out;
  } catch (const std::exception&) {
    return model;
  }
}

int64_t count_points_not_inside(const Mesh& closed_mesh, const Points& points) {
  return count_points_not_inside(to_surface_mesh(closed_mesh), points);
}

std::string CageChecks::failures() const {
  std::string s;
  auto add = [&](bool failed, const char* name) {
    if (failed) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(!closed, "not closed");
  add(!manifold, "not manifold");
  add(!oriented_outward, "not oriented outward");
  add(self_intersecting, "self-intersecting");
  add(vertices_outside != 0, "model vertices outside");
  add(surfaces_intersect, "surfaces intersect");
  return s;
}

bool self_intersects(const Mesh& closed_mesh) {
  return CGAL::Polygon_mesh_processing::does_self_intersect(to_surface_mesh(closed_mesh));
}

std::vector<int> self_intersecting_faces(const Mesh& closed_mesh) {
  const SurfaceMesh sm = to_surface_mesh(closed_mesh);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::vector<int> faces;
  for (const auto& [a, b] : pairs) faces.push_back(int(a.idx())), faces.push_back(int(b.idx()));
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

CageChecks check_cage(const Mesh& world_cage, const Mesh& world_model) {
  // At the unit scale (exact, see unit_scale.hpp): the same answers without overflow.
  const double unit = unit_scale(world_cage.V, world_model.V);
  if (unit != 1.0) return check_cage(scaled_down(world_cage, unit), scaled_down(world_model, unit));
  const Mesh &cage = world_cage, &model = world_model;
  CageChecks c;
  const TopologyReport topo = check_topology(cage);
  c.closed = topo.closed;
  c.manifold = topo.manifold;
  c.oriented_outward = topo.oriented && signed_volume(cage) > 0.0;
  if (!c.closed || !c.manifold || !topo.oriented) return c;

  const SurfaceMesh sm = to_surface_mesh(cage);
  if (sm.number_of_faces() == 0) return c;
  c.self_intersecting = CGAL::Polygon_mesh_processing::does_self_intersect(sm);

  // Surfaces disjoint: no model triangle meets a cage triangle (exact, closed sets), each model
  // triangle tested against a grid of the cage's (a tree of a million model triangles per call
  // was most of the check's time).
  {
    const ModelClearance cage_grid(cage, bounding_diagonal(cage.V) / 64.0);  // cells near a model triangle's size
    bool meets = false;
#pragma omp parallel for schedule(dynamic, 4096) reduction(|| : meets)
    for (Eigen::Index f = 0; f < model.F.rows(); ++f)
      if (!meets && !cage_grid.triangle_is_clear(vertex(model, model.F(f, 0)), vertex(model, model.F(f, 1)),
                                                 vertex(model, model.F(f, 2))))
        meets = true;
    c.surfaces_intersect = meets;
  }
  // Then each connected piece of the model (a loose vertex is one) lies on one side of the cage:
  // one vertex of each is tested, and stands for all of its piece's.
  if (c.surfaces_intersect) {
    c.vertices_outside = count_points_not_inside(sm, model.V);
  } else {
    const MeshPieces pieces = vertex_pieces(model);
    c.vertices_outside = 0;
    CGAL::Side_of_triangle_mesh<SurfaceMesh, K> inside(sm);
    for (size_t i = 0; i < pieces.representative.size(); ++i)
      if (inside(P(model, pieces.representative[i])) != CGAL::ON_BOUNDED_SIDE) c.vertices_outside += pieces.size[i];
  }
  c.encloses = c.closed && c.manifold && c.oriented_outward && !c.self_intersecting &&
               c.vertices_outside == 0 && !c.surfaces_intersect;
  return c;
}

}  // namespace cagekit
