#include "core/generate/cage_union.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <algorithm>

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

void append(ExactMesh& to, const Mesh& m) {
  std::vector<ExactMesh::Vertex_index> vi;
  vi.reserve(size_t(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vi.push_back(to.add_vertex(K::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (to.add_face(vi[m.F(f, 0)], vi[m.F(f, 1)], vi[m.F(f, 2)]) == ExactMesh::null_face())
      throw Error("union input is not a manifold mesh");
}

ExactMesh to_exact(const Mesh& m) {
  ExactMesh sm;
  append(sm, m);
  return sm;
}

Mesh to_double(const ExactMesh& sm) {
  Mesh m;
  m.V.resize(Eigen::Index(sm.number_of_vertices()), 3);
  std::vector<int> id(sm.num_vertices(), -1);
  int n = 0;
  // A coordinate's approximation is an interval, narrowed when a predicate needed the exact
  // value; which ones did depends on the order CGAL visited things in, which depends on memory
  // addresses. Its midpoint varied in the last bits from call to call (so did the cage): the
  // exact value is rounded instead, where the interval is not a single double already.
  auto coordinate = [](const K::FT& x) {
    const auto& range = x.approx();
    return range.inf() == range.sup() ? range.inf() : CGAL::to_double(x.exact());
  };
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    m.V.row(n) << coordinate(p.x()), coordinate(p.y()), coordinate(p.z());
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
  // CGAL's output order depends on memory addresses; refinement breaks ties by index.
  sort_canonically(m);
  return m;
}

// What the separation test needs of one part: its vertices, and its distinct face normals and
// edge directions (unit vectors; parallel ones kept once).
struct SeparationData {
  const Mesh* mesh;
  std::vector<Vec3> normals, edges;
  double scale;  // largest coordinate magnitude
};

SeparationData separation_data(const Mesh& m) {
  SeparationData d{&m, {}, {}, m.V.cwiseAbs().maxCoeff()};
  auto add = [](std::vector<Vec3>& dirs, const Vec3& v) {
    if (!(v.norm() > 0.0)) return;
    const Vec3 u = v.normalized();
    for (const Vec3& k : dirs)
      if (u.cross(k).squaredNorm() < 1e-18) return;
    dirs.push_back(u);
  };
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Vec3 c[3] = {vertex(m, m.F(f, 0)), vertex(m, m.F(f, 1)), vertex(m, m.F(f, 2))};
    add(d.normals, (c[1] - c[0]).cross(c[2] - c[0]));
    for (int k = 0; k < 3; ++k) add(d.edges, c[(k + 1) % 3] - c[k]);
  }
  return d;
}

// The vertex sets of a and b project onto some axis (a face normal of either, or a cross product
// of their edge directions) in intervals apart by far more than rounding error: their convex
// hulls, and so the solids, are disjoint.
bool clearly_separated(const SeparationData& a, const SeparationData& b) {
  constexpr size_t kMaxDirections = 32;  // a box has 9 (3 normals, 6 edges); others never group
  if (a.normals.size() + a.edges.size() > kMaxDirections || b.normals.size() + b.edges.size() > kMaxDirections)
    return false;
  const double margin = 1e-9 * std::max({a.scale, b.scale, 1.0});
  auto separated = [&](const Vec3& axis) {
    const Eigen::VectorXd pa = a.mesh->V * axis, pb = b.mesh->V * axis;
    return pa.minCoeff() > pb.maxCoeff() + margin || pb.minCoeff() > pa.maxCoeff() + margin;
  };
  for (const auto* dirs : {&a.normals, &b.normals})
    for (const Vec3& n : *dirs)
      if (separated(n)) return true;
  for (const Vec3& ea : a.edges)
    for (const Vec3& eb : b.edges) {
      const Vec3 axis = ea.cross(eb);
      if (axis.squaredNorm() > 1e-12 && separated(axis.normalized())) return true;
    }
  return false;
}

// parts[0], then parts[1..] in groups of pairwise clearly separated parts: a group is one mesh
// of disjoint closed components, whose union with the result is one corefinement. Cow's 15
// narrow boxes make 4 groups: 4 corefinements instead of 15, 26 -> 19 ms.
Mesh union_corefine(const std::vector<Mesh>& parts) {
  std::vector<SeparationData> data;
  for (size_t i = 1; i < parts.size(); ++i) data.push_back(separation_data(parts[i]));
  // Overlap graph, then greedy colouring, most overlapped parts first (Welsh and Powell).
  const size_t n = data.size();
  std::vector<std::vector<uint8_t>> overlaps(n, std::vector<uint8_t>(n, 0));
  std::vector<size_t> degree(n, 0), order(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (!clearly_separated(data[i], data[j])) overlaps[i][j] = overlaps[j][i] = 1, ++degree[i], ++degree[j];
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return degree[a] > degree[b]; });
  std::vector<std::vector<size_t>> groups;
  for (size_t i : order) {
    auto fits = [&](const std::vector<size_t>& g) {
      return std::none_of(g.begin(), g.end(), [&](size_t j) { return overlaps[i][j]; });
    };
    auto g = std::find_if(groups.begin(), groups.end(), fits);
    if (g == groups.end()) groups.push_back({i});
    else g->push_back(i);
  }
  // The groups of the most overlapped parts last: measured over six models, 137 -> 128 ms
  // in all (elephant 34 -> 25 ms).
  std::reverse(groups.begin(), groups.end());
  ExactMesh result = to_exact(parts[0]);
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    ExactMesh next;
    for (size_t j : groups[gi]) append(next, parts[j + 1]);
    if (!PMP::corefine_and_compute_union(result, next, result))
      throw Error("corefinement could not compute the union of part group " + std::to_string(gi + 1));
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
