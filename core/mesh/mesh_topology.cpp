#include "core/mesh/mesh_topology.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace cagekit {

namespace {

// The edges' part of the report: border, non-manifold and consistently oriented edges, and the
// components of faces joined across manifold edges (r.oriented set, r.closed and r.manifold not).
void check_edges(const Mesh& mesh, TopologyReport& r) {
  const int nf = int(mesh.F.rows()), nv = int(mesh.V.rows());
  // Directed edges grouped by undirected edge: bucketed by their lower vertex (a counting sort),
  // each bucket sorted by the upper one. Linear in the mesh size but for the small buckets: a
  // general sort took most of a second on a million faces.
  struct Half { int lo, hi, face; bool forward; };
  std::vector<int> bucket(size_t(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++bucket[size_t(std::min(mesh.F(f, k), mesh.F(f, (k + 1) % 3))) + 1];
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<Half> halves(size_t(nf) * 3);
  {
    std::vector<int> fill(bucket.begin(), bucket.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
        halves[size_t(fill[size_t(std::min(a, b))]++)] = {std::min(a, b), std::max(a, b), f, a < b};
      }
  }
  for (int v = 0; v < nv; ++v)
    std::sort(halves.begin() + bucket[size_t(v)], halves.begin() + bucket[size_t(v) + 1],
              [](const Half& x, const Half& y) { return x.hi < y.hi; });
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
  for (int f = 0; f < nf; ++f) r.components += (find(f) == f);
  r.oriented = oriented && r.nonmanifold_edges == 0;
}

// Vertex fans: the faces around a vertex must form one cycle (closed) or one path, so its link
// (the edge opposite it in each face) must be connected. Counts the vertices where it is not.
int count_nonmanifold_vertices(const Mesh& mesh) {
  const int nf = int(mesh.F.rows()), nv = int(mesh.V.rows());
  int count = 0;
  // Faces per vertex in CSR form.
  std::vector<int> first(size_t(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++first[size_t(mesh.F(f, k)) + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<int> fan(static_cast<size_t>(first.back()));
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) fan[size_t(fill[size_t(mesh.F(f, k))]++)] = f;
  }
  std::vector<std::array<int, 2>> link;
  std::vector<int> ids, link_parent;
  for (int v = 0; v < nv; ++v) {
    link.clear();
    for (int i = first[size_t(v)]; i < first[size_t(v) + 1]; ++i) {
      const int f = fan[size_t(i)];
      int others[2], n = 0;
      for (int k = 0; k < 3; ++k)  // v is a corner of f: at most two others
        if (mesh.F(f, k) != v) others[n++] = mesh.F(f, k);
      if (n == 2) link.push_back({others[0], others[1]});
    }
    if (link.empty()) continue;
    ids.clear();
    for (const auto& e : link) ids.push_back(e[0]), ids.push_back(e[1]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    link_parent.resize(ids.size());
    std::iota(link_parent.begin(), link_parent.end(), 0);
    auto index = [&](int x) { return int(std::lower_bound(ids.begin(), ids.end(), x) - ids.begin()); };
    auto lfind = [&](int x) {
      while (link_parent[size_t(x)] != x) x = link_parent[size_t(x)] = link_parent[size_t(link_parent[size_t(x)])];
      return x;
    };
    int roots = int(ids.size());
    for (const auto& e : link) {
      const int a = lfind(index(e[0])), b = lfind(index(e[1]));
      if (a != b) link_parent[size_t(a)] = b, --roots;
    }
    if (roots > 1) ++count;
  }
  return count;
}

}  // namespace

TopologyReport check_topology(const Mesh& mesh) {
  TopologyReport r;
  if (mesh.F.rows() == 0) return r;
  check_edges(mesh, r);
  r.nonmanifold_vertices = count_nonmanifold_vertices(mesh);
  r.closed = r.border_edges == 0 && r.nonmanifold_edges == 0;
  r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0;
  return r;
}

bool consistently_oriented(const Mesh& mesh) {
  TopologyReport r;
  if (mesh.F.rows() > 0) check_edges(mesh, r);
  return r.oriented;
}

MeshPieces vertex_pieces(const Mesh& mesh) {
  std::vector<int> parent(size_t(mesh.V.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[size_t(v)] != v) v = parent[size_t(v)] = parent[size_t(parent[size_t(v)])];
    return v;
  };
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 1; k < 3; ++k) {
      const int a = find(mesh.F(f, 0)), b = find(mesh.F(f, k));
      if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
    }
  MeshPieces p;
  std::vector<int> piece_of(parent.size(), -1);
  for (int v = 0; v < int(parent.size()); ++v) {
    const int root = find(v);
    if (piece_of[size_t(root)] < 0) {
      piece_of[size_t(root)] = int(p.representative.size());
      p.representative.push_back(root);
      p.size.push_back(0);
    }
    ++p.size[size_t(piece_of[size_t(root)])];
  }
  p.piece_of_vertex.resize(parent.size());
  for (size_t v = 0; v < parent.size(); ++v) p.piece_of_vertex[v] = piece_of[size_t(find(int(v)))];
  return p;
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
