#include "mesh_topology.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <vector>

namespace cagekit {

TopologyReport check_topology(const Mesh& mesh) {
  TopologyReport r;
  const int nf = int(mesh.F.rows()), nv = int(mesh.V.rows());
  if (nf == 0) return r;
  // Directed edges, sorted so that both directions of an undirected edge are adjacent.
  struct Half { int lo, hi, face; bool forward; };
  std::vector<Half> halves;
  halves.reserve(size_t(nf) * 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      halves.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  std::vector<int> parent(static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  bool oriented = true;
  for (size_t i = 0; i < halves.size();) {
    size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    const size_t n = j - i;
    if (n == 1) ++r.border_edges;
    else if (n > 2) ++r.nonmanifold_edges;
    else {
      if (halves[i].forward == halves[i + 1].forward) oriented = false;
      parent[find(halves[i].face)] = find(halves[i + 1].face);
    }
    i = j;
  }
  // Vertex fans: the faces around a vertex must form one cycle (closed) or one path.
  std::vector<std::vector<int>> faces_of(static_cast<size_t>(nv));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) faces_of[size_t(mesh.F(f, k))].push_back(f);
  for (int v = 0; v < nv; ++v) {
    const auto& fs = faces_of[size_t(v)];
    if (fs.empty()) continue;
    // Link edges (the opposite edge of each face); the link must be connected.
    std::map<int, int> link_parent;
    std::function<int(int)> lfind = [&](int x) {
      auto it = link_parent.find(x);
      if (it == link_parent.end()) { link_parent[x] = x; return x; }
      if (it->second == x) return x;
      return it->second = lfind(it->second);
    };
    for (int f : fs) {
      int others[2], n = 0;
      for (int k = 0; k < 3; ++k)
        if (mesh.F(f, k) != v) others[n++] = mesh.F(f, k);
      if (n != 2) continue;
      link_parent[lfind(others[0])] = lfind(others[1]);
    }
    int roots = 0;
    for (auto& [x, p] : link_parent) roots += (lfind(x) == x);
    if (roots > 1) ++r.nonmanifold_vertices;
  }
  for (int f = 0; f < nf; ++f) r.components += (find(f) == f);
  r.closed = r.border_edges == 0 && r.nonmanifold_edges == 0;
  r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0;
  r.oriented = oriented && r.nonmanifold_edges == 0;
  return r;
}

double signed_volume(const Mesh& mesh) {
  if (mesh.F.rows() == 0) return 0.0;
  // Relative to a vertex of the mesh, so that a model far from the origin keeps its precision.
  const Vec3 o = vertex(mesh, mesh.F(0, 0));
  double v = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 a = vertex(mesh, mesh.F(f, 0)) - o, b = vertex(mesh, mesh.F(f, 1)) - o,
               c = vertex(mesh, mesh.F(f, 2)) - o;
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

}  // namespace cagekit
