#include "cage_union.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

ExactMesh to_exact(const Mesh& m) {
  ExactMesh sm;
  std::vector<ExactMesh::Vertex_index> vi;
  vi.reserve(size_t(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vi.push_back(sm.add_vertex(K::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (sm.add_face(vi[m.F(f, 0)], vi[m.F(f, 1)], vi[m.F(f, 2)]) == ExactMesh::null_face())
      throw Error("union input is not a manifold mesh");
  return sm;
}

Mesh to_double(const ExactMesh& sm) {
  Mesh m;
  m.V.resize(Eigen::Index(sm.number_of_vertices()), 3);
  std::vector<int> id(sm.num_vertices(), -1);
  int n = 0;
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    m.V.row(n) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
    id[v.idx()] = n++;
  }
  std::vector<std::array<int, 3>> tris;
  for (auto f : sm.faces()) {
    std::vector<int> ring;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) ring.push_back(id[v.idx()]);
    for (size_t k = 1; k + 1 < ring.size(); ++k) tris.push_back({ring[0], ring[k], ring[k + 1]});
  }
  m.F.resize(Eigen::Index(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) m.F.row(Eigen::Index(i)) << tris[i][0], tris[i][1], tris[i][2];
  return m;
}

Mesh union_corefine(const std::vector<Mesh>& parts) {
  ExactMesh result = to_exact(parts[0]);
  for (size_t i = 1; i < parts.size(); ++i) {
    ExactMesh next = to_exact(parts[i]);
    if (!PMP::corefine_and_compute_union(result, next, result))
      throw Error("corefinement could not compute the union of part " + std::to_string(i));
  }
  return to_double(result);
}

Mesh union_nef(const std::vector<Mesh>& parts) {
  using Nef = CGAL::Nef_polyhedron_3<K>;
  Nef result(to_exact(parts[0]));
  for (size_t i = 1; i < parts.size(); ++i) result += Nef(to_exact(parts[i]));
  if (!result.is_simple()) throw Error("Nef union is not a 2-manifold");
  ExactMesh sm;
  CGAL::convert_nef_polyhedron_to_polygon_mesh(result, sm, /*triangulate_all_faces=*/true);
  return to_double(sm);
}

}  // namespace

const char* to_string(UnionMethod m) { return m == UnionMethod::Corefine ? "corefine" : "nef"; }

UnionResult union_meshes(const std::vector<Mesh>& parts, UnionMethod preferred) {
  if (parts.empty()) throw Error("nothing to unite: the decomposition gave no partial cage");
  auto run = [&](UnionMethod m) {
    return m == UnionMethod::Corefine ? union_corefine(parts) : union_nef(parts);
  };
  UnionResult r;
  try {
    r.mesh = run(preferred);
    r.path = to_string(preferred);
    return r;
  } catch (const std::exception& e) {
    r.fallback_reason = e.what();
  }
  const UnionMethod other = preferred == UnionMethod::Corefine ? UnionMethod::Nef : UnionMethod::Corefine;
  try {
    r.mesh = run(other);
  } catch (const std::exception& e) {
    throw Error(std::string("union failed with both methods: ") + r.fallback_reason + "; " + e.what());
  }
  r.path = std::string(to_string(preferred)) + "->" + to_string(other);
  return r;
}

}  // namespace cagekit
