#include "refine.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <vector>

namespace cagekit {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
using HH = OMesh::HalfedgeHandle;
using VH = OMesh::VertexHandle;

Vec3 pos(const OMesh& m, VH v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

OMesh to_openmesh(const Mesh& in) {
  OMesh m;
  std::vector<VH> vh;
  for (Eigen::Index i = 0; i < in.V.rows(); ++i) vh.push_back(m.add_vertex({in.V(i, 0), in.V(i, 1), in.V(i, 2)}));
  for (Eigen::Index f = 0; f < in.F.rows(); ++f)
    if (!m.add_face(vh[in.F(f, 0)], vh[in.F(f, 1)], vh[in.F(f, 2)]).is_valid())
      throw Error("refinement needs a 2-manifold cage; face " + std::to_string(f) + " breaks it");
  return m;
}

Mesh from_openmesh(OMesh& m) {
  m.garbage_collection();
  Mesh out;
  out.V.resize(Eigen::Index(m.n_vertices()), 3);
  for (auto v : m.vertices()) out.V.row(v.idx()) = pos(m, v).transpose();
  out.F.resize(Eigen::Index(m.n_faces()), 3);
  for (auto f : m.faces()) {
    int k = 0;
    for (auto v : m.fv_range(f)) out.F(f.idx(), k++) = v.idx();
  }
  return out;
}

// The faces around v0 that survive moving v0 (onto v1 by a collapse, or, with v1 invalid,
// anywhere), as their other corners (a, b) in order: face (v0, a, b) becomes (v1 or v0', a, b).
struct Fan {
  std::vector<std::array<VH, 2>> moved;
};

Fan fan_of(const OMesh& m, VH v0, VH v1) {
  Fan fan;
  for (auto h : m.voh_range(v0)) {
    if (!m.face_handle(h).is_valid()) continue;
    const VH a = m.to_vertex_handle(h);
    const VH b = m.to_vertex_handle(m.next_halfedge_handle(h));
    if (v1.is_valid() && (a == v1 || b == v1)) continue;  // vanishes
    fan.moved.push_back({a, b});
  }
  return fan;
}

bool topology_allows(OMesh& m, HH v0v1) {
  if (!m.is_collapse_ok(v0v1)) return false;
  const VH vl = m.to_vertex_handle(m.next_halfedge_handle(v0v1));
  const VH vr = m.to_vertex_handle(m.next_halfedge_handle(m.opposite_halfedge_handle(v0v1)));
  // Collapsing would leave two valence-3 vertices joined twice (a degenerate tetrahedron).
  if (m.find_halfedge(vl, vr).is_valid() && m.valence(vl) == 3 && m.valence(vr) == 3) return false;
  return m.n_vertices() > 4;
}

// Faces of the fan keep their orientation and do not degenerate after v0 moves to p1.
bool fan_keeps_orientation(const OMesh& m, const Fan& fan, const Vec3& p0, const Vec3& p1,
                           double min_area2) {
  for (const auto& [a, b] : fan.moved) {
    const Vec3 pa = pos(m, a), pb = pos(m, b);
    const Vec3 n_old = (pa - p0).cross(pb - p0), n_new = (pa - p1).cross(pb - p1);
    if (n_new.squaredNorm() <= min_area2 || n_old.dot(n_new) <= 0.0) return false;
  }
  return true;
}

template <class Accept>
int collapse_edges(OMesh& m, double max_length, Accept accept) {
  int collapses = 0;
  for (bool progress = true; progress;) {
    progress = false;
    std::vector<std::pair<double, HH>> candidates;
    for (auto h : m.halfedges()) {
      if (m.status(h).deleted()) continue;
      const double len = (pos(m, m.to_vertex_handle(h)) - pos(m, m.from_vertex_handle(h))).norm();
      if (len <= max_length) candidates.emplace_back(len, h);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [len0, h] : candidates) {
      if (m.status(h).deleted() || m.status(m.edge_handle(h)).deleted()) continue;
      const double len = (pos(m, m.to_vertex_handle(h)) - pos(m, m.from_vertex_handle(h))).norm();
      if (len > max_length || !topology_allows(m, h) || !accept(h)) continue;
      m.collapse(h);
      ++collapses;
      progress = true;
    }
  }
  return collapses;
}

}  // namespace

Mesh merge_coplanar_faces(const Mesh& closed_mesh, double plane_tolerance, RefineStats* stats) {
  OMesh m = to_openmesh(closed_mesh);
  const double diag = bounding_diagonal(closed_mesh.V);
  const double min_area2 = std::pow(1e-12 * diag * diag, 2);
  const int n = collapse_edges(m, std::numeric_limits<double>::infinity(), [&](HH h) {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    const Vec3 p0 = pos(m, v0), p1 = pos(m, v1);
    // p1 on the plane of every face around v0 (including the two that vanish).
    for (auto f : m.vf_range(v0)) {
      Vec3 c[3];
      int k = 0;
      for (auto v : m.fv_range(f)) c[k++] = pos(m, v);
      const Vec3 normal = (c[1] - c[0]).cross(c[2] - c[0]);
      const double len = normal.norm();
      if (len == 0.0) return false;
      if (std::abs(normal.dot(p1 - c[0])) > plane_tolerance * len) return false;
    }
    return fan_keeps_orientation(m, fan_of(m, v0, v1), p0, p1, min_area2);
  });
  if (stats) stats->coplanar_merges += n;
  return from_openmesh(m);
}

namespace {

bool bbox_disjoint(const Vec3* t, const Vec3* u) {
  for (int k = 0; k < 3; ++k) {
    const double t_lo = std::min({t[0][k], t[1][k], t[2][k]}), t_hi = std::max({t[0][k], t[1][k], t[2][k]});
    const double u_lo = std::min({u[0][k], u[1][k], u[2][k]}), u_hi = std::max({u[0][k], u[1][k], u[2][k]});
    if (t_lo > u_hi || u_lo > t_hi) return true;
  }
  return false;
}

// Triangles t and u (vertex ids ti, ui) meet anywhere but in the corners or edge they share.
bool improper_contact(const Vec3* t, const int* ti, const Vec3* u, const int* ui) {
  if (bbox_disjoint(t, u)) return false;
  int shared_t[3], shared_u[3], n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ti[i] == ui[j]) shared_t[n] = i, shared_u[n] = j, ++n;
  if (n == 0) return triangles_intersect(t[0], t[1], t[2], u[0], u[1], u[2]);
  if (n == 1) {
    const int i = shared_t[0], j = shared_u[0];
    return segment_meets_triangle(t[(i + 1) % 3], t[(i + 2) % 3], u[0], u[1], u[2]) ||
           segment_meets_triangle(u[(j + 1) % 3], u[(j + 2) % 3], t[0], t[1], t[2]);
  }
  if (n == 2) {  // share an edge: a fold if both opposite corners lie in one half-plane
    const int ta = 3 - shared_t[0] - shared_t[1], ua = 3 - shared_u[0] - shared_u[1];
    const Vec3 &a = t[shared_t[0]], &b = t[shared_t[1]];
    if (orientation(a, b, t[ta], u[ua]) != 0) return false;
    return (b - a).cross(t[ta] - a).dot((b - a).cross(u[ua] - a)) > 0.0;
  }
  return false;  // the same face
}

// Moves of one cage vertex (to a new position, or onto a neighbour by an edge collapse) that
// keep the cage enclosing and free of self-intersections. Caches face bounding boxes.
class SafeCageEditor {
 public:
  SafeCageEditor(OMesh& m, const ModelClearance& model, double min_area2)
      : m_(m), model_(model), min_area2_(min_area2) {}

  int refused = 0;

  // v moves to `target`; `vanishing` is the collapsed halfedge (v -> w, target = w's position)
  // or invalid for a plain move. `probe` >= 1 tests the swept region as if v went probe times
  // as far (clearance for moves towards the model).
  bool allows(VH v, const Vec3& target, HH vanishing, double probe = 1.0) {
    const Vec3 p0 = pos(m_, v);
    VH w;  // the vertex v merges into, if any
    if (vanishing.is_valid()) w = m_.to_vertex_handle(vanishing);
    const Fan fan = fan_of(m_, v, w);
    if (!fan_keeps_orientation(m_, fan, p0, target, min_area2_)) return false;
    const Vec3 far = p0 + probe * (target - p0);
    for (const auto& [a, b] : fan.moved)
      if (!model_.hull_is_clear(p0, far, pos(m_, a), pos(m_, b))) return ++refused, false;
    const int vid = w.is_valid() ? w.idx() : v.idx();
    std::vector<int> faces_of_v;
    for (auto f : m_.vf_range(v)) faces_of_v.push_back(f.idx());
    for (const auto& [a, b] : fan.moved) {
      const Vec3 t[3] = {target, pos(m_, a), pos(m_, b)};
      const int ti[3] = {vid, a.idx(), b.idx()};
      const Vec3 lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
      for (auto f : m_.faces()) {
        const auto& box = bbox(f);
        if ((box.first.array() > hi.array()).any() || (box.second.array() < lo.array()).any()) {
          // The face's old box misses the new face; only faces around v can have moved.
          if (std::find(faces_of_v.begin(), faces_of_v.end(), f.idx()) == faces_of_v.end()) continue;
        }
        Vec3 u[3];
        int ui[3], k = 0;
        bool touches_v = false;
        for (auto x : m_.fv_range(f)) {
          touches_v |= (x == v);
          u[k] = x == v ? target : pos(m_, x);
          ui[k++] = x == v ? vid : x.idx();
        }
        if (touches_v && (ui[0] == ui[1] || ui[1] == ui[2] || ui[0] == ui[2])) continue;  // vanishes
        if (improper_contact(t, ti, u, ui)) return ++refused, false;
      }
    }
    return true;
  }

  void moved(VH v) {
    for (auto f : m_.vf_range(v)) cache_valid_[size_t(f.idx())] = 0;
  }

 private:
  const std::pair<Vec3, Vec3>& bbox(OMesh::FaceHandle f) {
    const size_t i = size_t(f.idx());
    if (cache_.size() < m_.n_faces()) cache_.resize(m_.n_faces()), cache_valid_.resize(m_.n_faces(), 0);
    if (!cache_valid_[i]) {
      Vec3 lo = Vec3::Constant(1e300), hi = -lo;
      for (auto x : m_.fv_range(f)) lo = lo.cwiseMin(pos(m_, x)), hi = hi.cwiseMax(pos(m_, x));
      cache_[i] = {lo, hi};
      cache_valid_[i] = 1;
    }
    return cache_[i];
  }

  OMesh& m_;
  const ModelClearance& model_;
  double min_area2_;
  std::vector<std::pair<Vec3, Vec3>> cache_;
  std::vector<uint8_t> cache_valid_;
};

}  // namespace

Mesh merge_close_vertices(const Mesh& cage, double delta, const ModelClearance& model,
                          RefineStats* stats) {
  OMesh m = to_openmesh(cage);
  SafeCageEditor editor(m, model, std::pow(1e-6 * delta * delta, 2));
  const int n = collapse_edges(m, delta, [&](HH h) {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    if (!editor.allows(v0, pos(m, v1), h)) return false;
    editor.moved(v0);
    editor.moved(v1);
    return true;
  });
  if (stats) {
    stats->close_merges += n;
    stats->refused += editor.refused;
  }
  return from_openmesh(m);
}

Mesh shrink_toward_model(const Mesh& cage, double step, const ModelClearance& model,
                         RefineStats* stats) {
  OMesh m = to_openmesh(cage);
  SafeCageEditor editor(m, model, std::pow(1e-6 * step * step, 2));
  int moves = 0;
  for (int round = 0; round < 4; ++round) {
    int moved_this_round = 0;
    for (auto v : m.vertices()) {
      Vec3 normal = Vec3::Zero();
      for (auto f : m.vf_range(v)) {
        Vec3 c[3];
        int k = 0;
        for (auto x : m.fv_range(f)) c[k++] = pos(m, x);
        normal += (c[1] - c[0]).cross(c[2] - c[0]);
      }
      if (normal.norm() == 0.0) continue;
      normal.normalize();
      for (double t : {step, 0.5 * step, 0.25 * step}) {
        const Vec3 target = pos(m, v) - t * normal;
        if (editor.allows(v, target, HH(), 1.25)) {
          m.set_point(v, {target.x(), target.y(), target.z()});
          editor.moved(v);
          ++moved_this_round;
          break;
        }
      }
    }
    moves += moved_this_round;
    if (moved_this_round == 0) break;
  }
  if (stats) stats->shrink_moves += moves;
  return from_openmesh(m);
}

}  // namespace cagekit
