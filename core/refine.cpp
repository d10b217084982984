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

// The faces around v0 that survive collapsing v0 -> v1, as (v0-side corners a, b) in order,
// i.e. face (v0, a, b) becomes (v1, a, b).
struct Fan {
  std::vector<std::array<VH, 2>> moved;
};

Fan fan_of(const OMesh& m, HH v0v1) {
  Fan fan;
  const VH v0 = m.from_vertex_handle(v0v1), v1 = m.to_vertex_handle(v0v1);
  for (auto h : m.voh_range(v0)) {
    if (!m.face_handle(h).is_valid()) continue;
    const VH a = m.to_vertex_handle(h);
    const VH b = m.to_vertex_handle(m.next_halfedge_handle(h));
    if (a == v1 || b == v1) continue;  // vanishes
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
    return fan_keeps_orientation(m, fan_of(m, h), p0, p1, min_area2);
  });
  if (stats) stats->coplanar_merges += n;
  return from_openmesh(m);
}

Mesh merge_close_vertices(const Mesh& cage, double delta, const ModelClearance& model,
                          RefineStats* stats) {
  OMesh m = to_openmesh(cage);
  const double min_area2 = std::pow(1e-6 * delta * delta, 2);
  int refused = 0;

  auto bbox_disjoint = [](const Vec3* t, const Vec3* u) {
    for (int k = 0; k < 3; ++k) {
      const double t_lo = std::min({t[0][k], t[1][k], t[2][k]}), t_hi = std::max({t[0][k], t[1][k], t[2][k]});
      const double u_lo = std::min({u[0][k], u[1][k], u[2][k]}), u_hi = std::max({u[0][k], u[1][k], u[2][k]});
      if (t_lo > u_hi || u_lo > t_hi) return true;
    }
    return false;
  };
  // Triangles t and u (vertex ids ti, ui) meet anywhere but in what they share.
  auto improper_contact = [&](const Vec3* t, const int* ti, const Vec3* u, const int* ui) {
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
      const Vec3 &s = t[shared_t[0]], &e = t[shared_t[1]];
      if (orientation(s, e, t[ta], u[ua]) != 0) return false;
      return (e - s).cross(t[ta] - s).dot((e - s).cross(u[ua] - s)) > 0.0;
    }
    return false;  // the same face (itself, seen from another corner)
  };

  const int n = collapse_edges(m, delta, [&](HH h) {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    const Vec3 p0 = pos(m, v0), p1 = pos(m, v1);
    const Fan fan = fan_of(m, h);
    if (!fan_keeps_orientation(m, fan, p0, p1, min_area2)) return false;
    // The swept region: the union of tetrahedra (p0, p1, a, b) over the fan.
    for (const auto& [a, b] : fan.moved)
      if (!model.hull_is_clear(p0, p1, pos(m, a), pos(m, b))) {
        ++refused;
        return false;
      }
    // New faces against every face of the cage after the collapse.
    for (const auto& [a, b] : fan.moved) {
      const Vec3 t[3] = {p1, pos(m, a), pos(m, b)};
      const int ti[3] = {v1.idx(), a.idx(), b.idx()};
      for (auto f : m.faces()) {
        Vec3 u[3];
        int ui[3], k = 0;
        bool touches_v0 = false;
        for (auto v : m.fv_range(f)) {
          touches_v0 |= (v == v0);
          u[k] = v == v0 ? p1 : pos(m, v);
          ui[k++] = v == v0 ? v1.idx() : v.idx();
        }
        if (touches_v0 && (ui[0] == ui[1] || ui[1] == ui[2] || ui[0] == ui[2])) continue;  // vanishes
        if (improper_contact(t, ti, u, ui)) {
          ++refused;
          return false;
        }
      }
    }
    return true;
  });
  if (stats) {
    stats->close_merges += n;
    stats->refused += refused;
  }
  return from_openmesh(m);
}

}  // namespace cagekit
