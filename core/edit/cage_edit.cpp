#include "core/edit/cage_edit.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "core/mesh/mesh_topology.hpp"

namespace cagekit {
namespace {

void check_vertex(const Mesh& cage, int v) {
  if (v < 0 || v >= cage.V.rows())
    throw EditRefused("vertex " + std::to_string(v) + " does not exist (the cage has " +
                          std::to_string(cage.V.rows()) + " vertices, 0 to " + std::to_string(cage.V.rows() - 1) + ")",
                      true);
}

void check_editable(const Mesh& cage) {
  const TopologyReport t = check_topology(cage);
  if (!t.closed || !t.manifold || !t.oriented)
    throw EditRefused("the cage is not a closed, 2-manifold, consistently oriented triangle mesh: edits need one",
                      false);
}

// The corner of face f that is neither a nor b.
int third(const Mesh& cage, int f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (cage.F(f, k) != a && cage.F(f, k) != b) return cage.F(f, k);
  return -1;
}

std::set<int> neighbours(const Mesh& cage, int v) {
  std::set<int> out;
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (cage.F(f, k) == v) {
        out.insert(cage.F(f, (k + 1) % 3));
        out.insert(cage.F(f, (k + 2) % 3));
      }
  return out;
}

Vec3 face_normal(const Points& V, int a, int b, int c) {
  const Vec3 pa = V.row(a).transpose();
  return (Vec3(V.row(b).transpose()) - pa).cross(Vec3(V.row(c).transpose()) - pa);
}

// The cage with vertex `removed` taken out (faces renumbered) and the map that says so.
EditResult without_vertex(const Mesh& cage, int removed, std::vector<Eigen::Vector3i> faces) {
  EditResult r;
  const int n = int(cage.V.rows());
  r.map.new_of_old.resize(size_t(n));
  for (int i = 0; i < n; ++i) r.map.new_of_old[size_t(i)] = i < removed ? i : i == removed ? -1 : i - 1;
  r.cage.V.resize(n - 1, 3);
  for (int i = 0; i < n; ++i)
    if (i != removed) r.cage.V.row(r.map.new_of_old[size_t(i)]) = cage.V.row(i);
  r.cage.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) r.cage.F(Eigen::Index(f), k) = r.map.new_of_old[size_t(faces[f][k])];
  return r;
}

std::vector<Eigen::Vector3i> face_list(const Mesh& cage) {
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) faces.push_back(cage.F.row(f).transpose());
  return faces;
}

// The faces after merging j into i (the two beside the edge dropped), after the link check.
std::vector<Eigen::Vector3i> collapsed_faces(const Mesh& cage, int i, int j) {
  const auto [fij, fji] = edge_faces(cage, i, j);
  if (cage.V.rows() <= 4)
    throw EditRefused("collapsing edge (" + std::to_string(i) + ", " + std::to_string(j) +
                      ") would leave fewer than four vertices: a closed cage needs at least four", false);
  const int a = third(cage, fij, i, j), b = third(cage, fji, i, j);
  const std::set<int> ni = neighbours(cage, i), nj = neighbours(cage, j);
  for (int common : ni)
    if (common != a && common != b && nj.count(common))
      throw EditRefused("collapsing edge (" + std::to_string(i) + ", " + std::to_string(j) +
                        ") would make a non-manifold edge: both vertices are joined to vertex " +
                        std::to_string(common) + " too", false);
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) {
    if (f == fij || f == fji) continue;
    Eigen::Vector3i face = cage.F.row(f).transpose();
    for (int k = 0; k < 3; ++k)
      if (face[k] == j) face[k] = i;
    faces.push_back(face);
  }
  return faces;
}

}  // namespace

int VertexMap::new_count() const {
  return int(std::count_if(new_of_old.begin(), new_of_old.end(), [](int v) { return v >= 0; })) +
         int(appended.size());
}

VertexMap VertexMap::identity(int vertices) {
  VertexMap m;
  m.new_of_old.resize(size_t(vertices));
  std::iota(m.new_of_old.begin(), m.new_of_old.end(), 0);
  return m;
}

Points apply_vertex_map(const Points& old_positions, const VertexMap& map) {
  if (old_positions.rows() != Eigen::Index(map.new_of_old.size()))
    throw Error("a pose of " + std::to_string(old_positions.rows()) + " vertices given for an edit of a cage of " +
                std::to_string(map.new_of_old.size()));
  Points out(map.new_count(), 3);
  for (size_t i = 0; i < map.new_of_old.size(); ++i)
    if (map.new_of_old[i] >= 0) out.row(map.new_of_old[i]) = old_positions.row(Eigen::Index(i));
  const int kept = map.new_count() - int(map.appended.size());
  for (size_t k = 0; k < map.appended.size(); ++k) {
    Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
    for (size_t s = 0; s < map.appended[k].from.size(); ++s)
      p += map.appended[k].weights[s] * old_positions.row(map.appended[k].from[s]);
    out.row(kept + Eigen::Index(k)) = p;
  }
  return out;
}

VertexMap compose(const VertexMap& first, const VertexMap& second) {
  if (int(second.new_of_old.size()) != first.new_count())
    throw Error("vertex maps that do not follow each other cannot be composed");
  VertexMap both;
  both.new_of_old.resize(first.new_of_old.size());
  for (size_t i = 0; i < both.new_of_old.size(); ++i) {
    const int mid = first.new_of_old[i];
    both.new_of_old[i] = mid < 0 ? -1 : second.new_of_old[size_t(mid)];
  }
  const int kept_first = first.new_count() - int(first.appended.size());
  std::vector<int> old_of_mid(size_t(kept_first), -1);
  for (size_t i = 0; i < first.new_of_old.size(); ++i)
    if (first.new_of_old[i] >= 0) old_of_mid[size_t(first.new_of_old[i])] = int(i);
  auto old_blend = [&](int mid) {  // vertex `mid` between the two, as a blend of old ones
    if (mid >= kept_first) return first.appended[size_t(mid - kept_first)];
    return VertexMap::Blend{{old_of_mid[size_t(mid)]}, {1.0}};
  };
  // First's new vertices that second keeps come first among the appended (second keeps order).
  for (size_t k = 0; k < first.appended.size(); ++k)
    if (second.new_of_old[size_t(kept_first) + k] >= 0) both.appended.push_back(first.appended[k]);
  for (const VertexMap::Blend& blend : second.appended) {
    VertexMap::Blend b;
    for (size_t s = 0; s < blend.from.size(); ++s) {
      const VertexMap::Blend inner = old_blend(blend.from[s]);
      for (size_t t = 0; t < inner.from.size(); ++t) {
        b.from.push_back(inner.from[t]);
        b.weights.push_back(blend.weights[s] * inner.weights[t]);
      }
    }
    both.appended.push_back(b);
  }
  return both;
}

std::pair<int, int> edge_faces(const Mesh& cage, int i, int j) {
  check_vertex(cage, i);
  check_vertex(cage, j);
  int fij = -1, fji = -1;
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = cage.F(f, k), b = cage.F(f, (k + 1) % 3);
      if (a == i && b == j) fij = int(f);
      if (a == j && b == i) fji = int(f);
    }
  if (fij < 0 || fji < 0)
    throw EditRefused("(" + std::to_string(i) + ", " + std::to_string(j) + ") is not an edge of the cage", true);
  return {fij, fji};
}

EditResult move_vertex(const Mesh& cage, int v, const Vec3& to) {
  check_vertex(cage, v);
  if (!to.allFinite()) throw EditRefused("a vertex cannot move to a NaN or infinite position", true);
  EditResult r{cage, VertexMap::identity(int(cage.V.rows()))};
  r.cage.V.row(v) = to.transpose();
  return r;
}

EditResult split_edge(const Mesh& cage, int i, int j) {
  check_editable(cage);
  const auto [fij, fji] = edge_faces(cage, i, j);
  const int a = third(cage, fij, i, j), b = third(cage, fji, i, j), n = int(cage.V.rows());
  EditResult r{cage, VertexMap::identity(n)};
  r.map.appended.push_back({{i, j}, {0.5, 0.5}});
  r.cage.V = apply_vertex_map(cage.V, r.map);
  r.cage.F.conservativeResize(cage.F.rows() + 2, 3);
  r.cage.F.row(fij) << i, n, a;
  r.cage.F.row(fji) << j, n, b;
  r.cage.F.row(cage.F.rows()) << n, j, a;
  r.cage.F.row(cage.F.rows() + 1) << n, i, b;
  return r;
}

EditResult subdivide_face(const Mesh& cage, int i, int j, int k) {
  check_editable(cage);
  for (int v : {i, j, k}) check_vertex(cage, v);
  const std::set<int> corners{i, j, k};
  int face = -1;
  for (Eigen::Index f = 0; f < cage.F.rows() && face < 0; ++f)
    if (std::set<int>{cage.F(f, 0), cage.F(f, 1), cage.F(f, 2)} == corners) face = int(f);
  if (face < 0)
    throw EditRefused("(" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) +
                      ") is not a face of the cage", true);
  const int a = cage.F(face, 0), b = cage.F(face, 1), c = cage.F(face, 2), n = int(cage.V.rows());
  EditResult r{cage, VertexMap::identity(n)};
  r.map.appended.push_back({{a, b, c}, {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}});
  r.cage.V = apply_vertex_map(cage.V, r.map);
  r.cage.F.conservativeResize(cage.F.rows() + 2, 3);
  r.cage.F.row(face) << a, b, n;
  r.cage.F.row(cage.F.rows()) << b, c, n;
  r.cage.F.row(cage.F.rows() + 1) << c, a, n;
  return r;
}

EditResult collapse_edge(const Mesh& cage, int i, int j) {
  check_editable(cage);
  return without_vertex(cage, j, collapsed_faces(cage, i, j));
}

EditResult delete_vertex(const Mesh& cage, int v) {
  check_editable(cage);
  check_vertex(cage, v);
  const std::set<int> ring = neighbours(cage, v);
  std::vector<int> around(ring.begin(), ring.end());
  std::sort(around.begin(), around.end(), [&](int a, int b) {
    return (cage.V.row(a) - cage.V.row(v)).squaredNorm() < (cage.V.row(b) - cage.V.row(v)).squaredNorm();
  });
  std::string why;
  int fallback = -1;
  std::vector<Eigen::Vector3i> fallback_faces;
  for (int u : around) {
    std::vector<Eigen::Vector3i> faces;
    try {
      faces = collapsed_faces(cage, u, v);
    } catch (const EditRefused& e) {
      why = e.what();
      continue;
    }
    // The fan from u turns no face over: each face that had v keeps its normal's side.
    bool turned = false;
    Points moved = cage.V;
    moved.row(v) = cage.V.row(u);
    for (Eigen::Index f = 0; f < cage.F.rows() && !turned; ++f) {
      int corner = -1;
      for (int k = 0; k < 3; ++k)
        if (cage.F(f, k) == v) corner = k;
      if (corner < 0 || cage.F(f, (corner + 1) % 3) == u || cage.F(f, (corner + 2) % 3) == u) continue;
      const int a = cage.F(f, 0), b = cage.F(f, 1), c = cage.F(f, 2);
      turned = !(face_normal(cage.V, a, b, c).dot(face_normal(moved, a, b, c)) > 0.0);
    }
    if (!turned) return without_vertex(cage, v, faces);
    if (fallback < 0) fallback = u, fallback_faces = std::move(faces);
  }
  if (fallback >= 0) return without_vertex(cage, v, fallback_faces);
  throw EditRefused("deleting vertex " + std::to_string(v) + " would break the cage's topology whichever way its hole is filled (" +
                    why + ")", false);
}

EditResult flip_edge(const Mesh& cage, int i, int j) {
  check_editable(cage);
  const auto [fij, fji] = edge_faces(cage, i, j);
  const int a = third(cage, fij, i, j), b = third(cage, fji, i, j);
  if (neighbours(cage, a).count(b))
    throw EditRefused("flipping edge (" + std::to_string(i) + ", " + std::to_string(j) + ") would make edge (" +
                      std::to_string(a) + ", " + std::to_string(b) + ") twice: it is an edge already", false);
  EditResult r{cage, VertexMap::identity(int(cage.V.rows()))};
  r.cage.F.row(fij) << a, i, b;
  r.cage.F.row(fji) << b, j, a;
  return r;
}

}  // namespace cagekit
