// Safe edits of a cage held as an OpenMesh mesh, shared by refinement and tightening: edge
// collapses from a priority queue, and the exact test that a vertex move or collapse keeps the
// cage enclosing the model and free of self-intersections (SafeCageEditor).
// Internal to core/ (namespace detail).
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "core/mesh/mesh.hpp"
#include "core/mesh/model_clearance.hpp"

namespace cagekit::detail {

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

inline Vec3 pos(const OMesh& m, VH v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

inline OMesh to_openmesh(const Mesh& in) {
  OMesh m;
  std::vector<VH> vh;
  for (Eigen::Index i = 0; i < in.V.rows(); ++i) vh.push_back(m.add_vertex({in.V(i, 0), in.V(i, 1), in.V(i, 2)}));
  for (Eigen::Index f = 0; f < in.F.rows(); ++f)
    if (!m.add_face(vh[in.F(f, 0)], vh[in.F(f, 1)], vh[in.F(f, 2)]).is_valid())
      throw Error("refinement needs a 2-manifold cage; face " + std::to_string(f) + " breaks it");
  return m;
}

inline Mesh from_openmesh(OMesh& m) {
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

// Fills `fan` (its storage reused: this runs for every candidate).
inline void fan_of(const OMesh& m, VH v0, VH v1, Fan& fan) {
  fan.moved.clear();
  for (auto h : m.voh_range(v0)) {
    if (!m.face_handle(h).is_valid()) continue;
    const VH a = m.to_vertex_handle(h);
    const VH b = m.to_vertex_handle(m.next_halfedge_handle(h));
    if (v1.is_valid() && (a == v1 || b == v1)) continue;  // vanishes
    fan.moved.push_back({a, b});
  }
}

inline bool topology_allows(OMesh& m, HH v0v1) {
  if (!m.is_collapse_ok(v0v1)) return false;
  const VH vl = m.to_vertex_handle(m.next_halfedge_handle(v0v1));
  const VH vr = m.to_vertex_handle(m.next_halfedge_handle(m.opposite_halfedge_handle(v0v1)));
  // Collapsing would leave two valence-3 vertices joined twice (a degenerate tetrahedron).
  if (m.find_halfedge(vl, vr).is_valid() && m.valence(vl) == 3 && m.valence(vr) == 3) return false;
  return m.n_vertices() > 4;
}

// Faces of the fan keep their orientation and do not degenerate after v0 moves to p1: each
// turns by less than 90 degrees (by a margin: on the voxel lattice a face turning by exactly 90
// degrees is common, and rounding, which differs with the model's pose, decided it).
inline bool fan_keeps_orientation(const OMesh& m, const Fan& fan, const Vec3& p0, const Vec3& p1,
                           double min_area2) {
  for (const auto& [a, b] : fan.moved) {
    const Vec3 pa = pos(m, a), pb = pos(m, b);
    const Vec3 n_old = (pa - p0).cross(pb - p0), n_new = (pa - p1).cross(pb - p1);
    const double new2 = n_new.squaredNorm();
    if (new2 <= min_area2 || n_old.dot(n_new) <= 1e-6 * std::sqrt(n_old.squaredNorm() * new2)) return false;
  }
  return true;
}

// A binary min-heap of collapse candidates with at most one entry per halfedge: pushing a
// halfedge that has an entry replaces it. Ties in cost go to the smaller halfedge index.
class CandidateHeap {
 public:
  struct Item {
    double cost;
    int h;
    int from, to;  // the halfedge's endpoints when pushed (collapses re-point halfedges)
    uint32_t v0;   // the from-vertex's version when pushed
  };

  explicit CandidateHeap(size_t halfedges) : slot_(halfedges, -1) {}
  bool empty() const { return items_.empty(); }

  void push(const Item& it) {
    int& s = slot_[size_t(it.h)];
    if (s < 0) {
      s = int(items_.size());
      items_.push_back(it);
      up(size_t(s));
    } else {
      const bool lower = before(it, items_[size_t(s)]);
      items_[size_t(s)] = it;
      lower ? up(size_t(s)) : down(size_t(s));
    }
  }

  Item pop() {
    const Item top = items_[0];
    slot_[size_t(top.h)] = -1;
    items_[0] = items_.back();
    items_.pop_back();
    if (!items_.empty()) slot_[size_t(items_[0].h)] = 0, down(0);
    return top;
  }

 private:
  static bool before(const Item& a, const Item& b) { return a.cost < b.cost || (a.cost == b.cost && a.h < b.h); }
  void place(size_t i, const Item& it) {
    items_[i] = it;
    slot_[size_t(it.h)] = int(i);
  }
  void up(size_t i) {
    const Item it = items_[i];
    while (i > 0 && before(it, items_[(i - 1) / 2])) place(i, items_[(i - 1) / 2]), i = (i - 1) / 2;
    place(i, it);
  }
  void down(size_t i) {
    const Item it = items_[i];
    for (;;) {
      size_t c = 2 * i + 1;
      if (c >= items_.size()) break;
      if (c + 1 < items_.size() && before(items_[c + 1], items_[c])) ++c;
      if (!before(items_[c], it)) break;
      place(i, items_[c]), i = c;
    }
    place(i, it);
  }

  std::vector<Item> items_;
  std::vector<int> slot_;  // per halfedge: its entry's index in items_, or -1
};

// Edge collapses in order of increasing cost(h) (h: v0 -> v1, v0 merges into v1), up to
// max_cost, from a priority queue. A collapse onto v1 changes the fans of v1 and its
// neighbours (the ring) and v1's data: the outgoing halfedges of the ring get new entries and
// their old ones go stale (a version per vertex; an entry holds its from-vertex's version).
// Halfedges into the ring from outside keep their fans and targets, so their entries stay.
// A refused edge is tried again only when its neighbourhood changes. cost(h) may depend only on
// both endpoints' positions and data that a collapse changes only at the vertex it collapses
// onto. accept(h) decides a candidate, topology_allows included.
// before(v0, v1) runs just before the collapse, after(v0, v1) just after it. Costs are rounded
// to multiples of tie_step, so that costs equal but for rounding (a voxel staircase is full of
// them, and a moved model rounds differently) tie exactly and go in halfedge order.
template <class Cost, class Accept, class Before, class After>
int queue_collapse(OMesh& m, double max_cost, double tie_step, Cost cost, Accept accept, Before before, After after) {
  std::vector<uint32_t> version(m.n_vertices(), 0);
  CandidateHeap heap(m.n_halfedges());
  // Costs kept per halfedge: a collapse onto v1 changes only those of halfedges at v1 (their
  // endpoints' data); the ring's other halfedges are pushed again with the cost they had.
  std::vector<double> known_cost(m.n_halfedges());
  std::vector<uint8_t> cost_known(m.n_halfedges(), 0);
  auto push = [&](HH h) {
    if (m.status(m.edge_handle(h)).deleted()) return;
    if (!cost_known[size_t(h.idx())]) known_cost[size_t(h.idx())] = cost(h), cost_known[size_t(h.idx())] = 1;
    double c = known_cost[size_t(h.idx())];
    if (!(c <= max_cost)) return;
    c = std::round(c / tie_step) * tie_step;
    const int from = m.from_vertex_handle(h).idx(), to = m.to_vertex_handle(h).idx();
    heap.push({c, h.idx(), from, to, version[size_t(from)]});
  };
  for (auto h : m.halfedges()) push(h);
  int collapses = 0;
  std::vector<VH> ring;
  std::vector<int> halfedges;
  while (!heap.empty()) {
    const CandidateHeap::Item it = heap.pop();
    const HH h = m.halfedge_handle(it.h);
    if (m.status(m.edge_handle(h)).deleted()) continue;
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    if (v0.idx() != it.from || v1.idx() != it.to || version[size_t(v0.idx())] != it.v0) continue;
    if (!accept(h)) continue;
    before(v0, v1);
    m.collapse(h);
    after(v0, v1);
    ++collapses;
    for (auto g : m.voh_range(v1)) cost_known[size_t(g.idx())] = cost_known[size_t(m.opposite_halfedge_handle(g).idx())] = 0;
    ring.assign(1, v1);
    for (auto u : m.vv_range(v1)) ring.push_back(u);
    halfedges.clear();
    for (VH u : ring) {
      ++version[size_t(u.idx())];
      for (auto g : m.voh_range(u)) halfedges.push_back(g.idx());
    }
    std::sort(halfedges.begin(), halfedges.end());
    halfedges.erase(std::unique(halfedges.begin(), halfedges.end()), halfedges.end());
    for (int g : halfedges) push(m.halfedge_handle(g));
  }
  return collapses;
}

inline double edge_length(const OMesh& m, HH h) {
  return (pos(m, m.to_vertex_handle(h)) - pos(m, m.from_vertex_handle(h))).norm();
}

inline bool bbox_disjoint(const Vec3* t, const Vec3* u) {
  for (int k = 0; k < 3; ++k) {
    const double t_lo = std::min({t[0][k], t[1][k], t[2][k]}), t_hi = std::max({t[0][k], t[1][k], t[2][k]});
    const double u_lo = std::min({u[0][k], u[1][k], u[2][k]}), u_hi = std::max({u[0][k], u[1][k], u[2][k]});
    if (t_lo > u_hi || u_lo > t_hi) return true;
  }
  return false;
}

// Triangles t and u (vertex ids ti, ui) meet anywhere but in the corners or edge they share.
inline bool improper_contact(const Vec3* t, const int* ti, const Vec3* u, const int* ui) {
  if (bbox_disjoint(t, u)) return false;
  int shared_t[3], shared_u[3], n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ti[i] == ui[j]) shared_t[n] = i, shared_u[n] = j, ++n;
  if (n == 0) return triangles_intersect(t[0], t[1], t[2], u[0], u[1], u[2]);
  if (n == 1) {
    const int i = shared_t[0], j = shared_u[0];
    // The far corners of one strictly on one side of the other's plane (by a margin far above
    // rounding, as the filters of model_clearance.hpp): they meet only in the shared corner.
    // Most pairs of a fan and its neighbours are decided here.
    const Vec3& s = t[i];
    auto one_side = [&s](const Vec3* plane, int k, const Vec3* other, int m) {
      const Vec3 e0 = plane[(k + 1) % 3] - s, e1 = plane[(k + 2) % 3] - s;
      const Vec3 a = other[(m + 1) % 3] - s, b = other[(m + 2) % 3] - s;
      const Vec3 normal = e0.cross(e1);
      const double margin =
          1e-9 * std::sqrt(e0.squaredNorm() * e1.squaredNorm() * std::max(a.squaredNorm(), b.squaredNorm()));
      const double da = normal.dot(a), db = normal.dot(b);
      return (da > margin && db > margin) || (da < -margin && db < -margin);
    };
    if (one_side(u, j, t, i) || one_side(t, i, u, j)) return false;
    return segment_meets_triangle(t[(i + 1) % 3], t[(i + 2) % 3], u[0], u[1], u[2]) ||
           segment_meets_triangle(u[(j + 1) % 3], u[(j + 2) % 3], t[0], t[1], t[2]);
  }
  if (n == 2) {  // share an edge: a fold if both opposite corners lie in one half-plane
    const int ta = 3 - shared_t[0] - shared_t[1], ua = 3 - shared_u[0] - shared_u[1];
    const Vec3 &a = t[shared_t[0]], &b = t[shared_t[1]];
    if (!((b - a).cross(t[ta] - a).dot((b - a).cross(u[ua] - a)) > 0.0)) return false;
    return orientation(a, b, t[ta], u[ua]) == 0;
  }
  return false;  // the same face
}

// A uniform grid over the cage's bounding box holding each face in the cells its bounding box
// overlaps (faces spanning many cells go to a short list that every query scans). Positions
// outside the box clamp to the border cells, so queries stay exact supersets.
class FaceGrid {
 public:
  FaceGrid(const OMesh& m) {
    Vec3 lo = Vec3::Constant(1e300), hi = -lo;
    for (auto v : m.vertices()) lo = lo.cwiseMin(pos(m, v)), hi = hi.cwiseMax(pos(m, v));
    const Vec3 ext = (hi - lo).cwiseMax(Vec3::Constant(1e-12 * ((hi - lo).norm() + 1.0)));
    const double cells = std::max(1.0, 2.0 * double(m.n_faces()));
    double h = std::cbrt(ext.prod() / cells);
    h = std::max(h, ext.maxCoeff() / 64.0);
    origin_ = lo;
    inv_h_ = 1.0 / h;
    for (int k = 0; k < 3; ++k) dims_[k] = std::clamp(int(std::ceil(ext[k] * inv_h_)), 1, 64);
    cells_.resize(size_t(dims_[0]) * dims_[1] * dims_[2]);
    boxes_.resize(m.n_faces());
    where_.assign(m.n_faces(), Absent);
    stamp_.assign(m.n_faces(), 0);
  }

  struct Box {
    Vec3 lo, hi;
  };

  void insert(int f, const Box& b) {
    if (where_[size_t(f)] != Absent) return;
    boxes_[size_t(f)] = b;
    const auto [c0, c1] = cell_range(b);
    const long n = long(c1[0] - c0[0] + 1) * (c1[1] - c0[1] + 1) * (c1[2] - c0[2] + 1);
    if (n > 64) {
      where_[size_t(f)] = Big;
      big_.push_back(f);
      return;
    }
    where_[size_t(f)] = InCells;
    for (int z = c0[2]; z <= c1[2]; ++z)
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int x = c0[0]; x <= c1[0]; ++x) cells_[index(x, y, z)].push_back(f);
  }

  void remove(int f) {
    const int w = where_[size_t(f)];
    if (w == Absent) return;
    where_[size_t(f)] = Absent;
    auto erase = [f](std::vector<int>& list) {
      auto it = std::find(list.begin(), list.end(), f);
      if (it != list.end()) *it = list.back(), list.pop_back();
    };
    if (w == Big) return erase(big_);
    const auto [c0, c1] = cell_range(boxes_[size_t(f)]);
    for (int z = c0[2]; z <= c1[2]; ++z)
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int x = c0[0]; x <= c1[0]; ++x) erase(cells_[index(x, y, z)]);
  }

  // Calls visit(f) once for every face whose box overlaps b; stops when visit returns false.
  template <class Visit>
  bool for_each_near(const Box& b, Visit visit) {
    ++query_;
    auto test = [&](int f) {
      if (stamp_[size_t(f)] == query_) return true;
      stamp_[size_t(f)] = query_;
      const Box& fb = boxes_[size_t(f)];
      if (fb.lo.x() > b.hi.x() || fb.lo.y() > b.hi.y() || fb.lo.z() > b.hi.z() || fb.hi.x() < b.lo.x() ||
          fb.hi.y() < b.lo.y() || fb.hi.z() < b.lo.z())
        return true;
      return visit(f);
    };
    for (int f : big_)
      if (!test(f)) return false;
    const auto [c0, c1] = cell_range(b);
    for (int z = c0[2]; z <= c1[2]; ++z)
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int x = c0[0]; x <= c1[0]; ++x)
          for (int f : cells_[index(x, y, z)])
            if (!test(f)) return false;
    return true;
  }

 private:
  enum : uint8_t { Absent, InCells, Big };
  std::pair<std::array<int, 3>, std::array<int, 3>> cell_range(const Box& b) const {
    std::array<int, 3> c0, c1;
    for (int k = 0; k < 3; ++k) {
      c0[k] = std::clamp(int(std::floor((b.lo[k] - origin_[k]) * inv_h_)), 0, dims_[k] - 1);
      c1[k] = std::clamp(int(std::floor((b.hi[k] - origin_[k]) * inv_h_)), 0, dims_[k] - 1);
    }
    return {c0, c1};
  }
  size_t index(int x, int y, int z) const { return (size_t(z) * dims_[1] + y) * dims_[0] + x; }

  Vec3 origin_;
  double inv_h_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<std::vector<int>> cells_;
  std::vector<int> big_;
  std::vector<Box> boxes_;
  std::vector<uint8_t> where_;
  std::vector<uint32_t> stamp_;
  uint32_t query_ = 0;
};

// Moves of one cage vertex (to a new position, or onto a neighbour by an edge collapse) that
// keep the cage enclosing and free of self-intersections. Keeps a grid of face boxes: call
// before_change(v) before moving v or collapsing it away, after_change(w) afterwards (w: the
// moved or surviving vertex).
class SafeCageEditor {
 public:
  SafeCageEditor(OMesh& m, const ModelClearance& model, double min_area2)
      : m_(m), model_(model), min_area2_(min_area2), grid_(m), face_stamp_(m.n_faces(), 0), witness_(m.n_vertices(), ModelClearance::kNoWitness) {
    for (auto f : m_.faces()) grid_.insert(f.idx(), box_of(f));
  }

  int refused = 0;
  // > 0: a moved or new face whose smallest angle has a smaller sine is refused (no slivers).
  double min_angle_sine = 0.0;
  const ModelClearance& model() const { return model_; }
  double min_area2() const { return min_area2_; }

  // v moves to `target`; `vanishing` is the collapsed halfedge (v -> w, target = w's position)
  // or invalid for a plain move. `probe` >= 1 tests the swept region as if v went probe times
  // as far (clearance for moves towards the model).
  bool allows(VH v, const Vec3& target, HH vanishing, double probe = 1.0) {
    const Vec3 p0 = pos(m_, v);
    VH w;  // the vertex v merges into, if any
    if (vanishing.is_valid()) w = m_.to_vertex_handle(vanishing);
    const Fan& fan = fan_;
    fan_of(m_, v, w, fan_);
    if (!fan_keeps_orientation(m_, fan, p0, target, min_area2_)) return false;
    if (min_angle_sine > 0.0)
      for (const auto& [a, b] : fan.moved)
        if (smallest_angle_sine(target, pos(m_, a), pos(m_, b)) < min_angle_sine) return false;
    // The model first: most refusals come from it (moves towards the model).
    const Vec3 far = p0 + probe * (target - p0);
    fan_points_.clear();
    for (const auto& [a, b] : fan.moved) fan_points_.push_back({pos(m_, a), pos(m_, b)});
    if (!model_.fan_is_clear(p0, far, fan_points_, &witness_[size_t(v.idx())])) return ++refused, false;
    // The moved faces against each other (each pair once; all share the moved vertex), then
    // against every other face near them (v's other faces vanish in the collapse).
    const int vid = w.is_valid() ? w.idx() : v.idx();
    moved_.clear();
    for (const auto& [a, b] : fan.moved) moved_.push_back({{target, pos(m_, a), pos(m_, b)}, {vid, a.idx(), b.idx()}});
    for (size_t i = 0; i < moved_.size(); ++i)
      for (size_t j = i + 1; j < moved_.size(); ++j)
        if (improper_contact(moved_[i].p, moved_[i].id, moved_[j].p, moved_[j].id)) return ++refused, false;
    ++stamp_;
    for (auto f : m_.vf_range(v)) face_stamp_[size_t(f.idx())] = stamp_;
    if (!moved_faces_clear()) return ++refused, false;
    return true;
  }

  // Collapsing h (v0 -> v1) with the merged vertex at x (not only at an endpoint) keeps the cage
  // enclosing and free of self-intersections: both fans move to x, the two vanishing faces
  // shrink to nothing (the solids swept meet no part of the model), and the new faces meet no
  // other face. Call before_change(v0), collapse, set v1 to x, after_change(v1) when it says yes.
  bool allows_collapse_to(HH h, const Vec3& x) {
    const VH v0 = m_.from_vertex_handle(h), v1 = m_.to_vertex_handle(h);
    const Vec3 p0 = pos(m_, v0), p1 = pos(m_, v1);
    Fan fan1;
    fan_of(m_, v0, v1, fan_);
    fan_of(m_, v1, v0, fan1);
    if (!fan_keeps_orientation(m_, fan_, p0, x, min_area2_) || !fan_keeps_orientation(m_, fan1, p1, x, min_area2_))
      return false;
    moved_.clear();
    for (const auto* fan : {&fan_, &fan1})
      for (const auto& [a, b] : fan->moved) {
        moved_.push_back({{x, pos(m_, a), pos(m_, b)}, {v1.idx(), a.idx(), b.idx()}});
        if (min_angle_sine > 0.0 && smallest_angle_sine(x, pos(m_, a), pos(m_, b)) < min_angle_sine) return false;
      }
    for (const auto& [fan, p, v] : {std::tuple{&fan_, p0, v0}, std::tuple{&fan1, p1, v1}}) {
      fan_points_.clear();
      for (const auto& [a, b] : fan->moved) fan_points_.push_back({pos(m_, a), pos(m_, b)});
      if (!model_.fan_is_clear(p, x, fan_points_, &witness_[size_t(v.idx())])) return ++refused, false;
    }
    for (const HH side : {h, m_.opposite_halfedge_handle(h)}) {
      if (!m_.face_handle(side).is_valid()) continue;
      const Vec3 c = pos(m_, m_.to_vertex_handle(m_.next_halfedge_handle(side)));
      if (!model_.hull_is_clear(p0, p1, x, c)) return ++refused, false;
    }
    for (size_t i = 0; i < moved_.size(); ++i)
      for (size_t j = i + 1; j < moved_.size(); ++j)
        if (improper_contact(moved_[i].p, moved_[i].id, moved_[j].p, moved_[j].id)) return ++refused, false;
    ++stamp_;
    for (const VH v : {v0, v1})
      for (auto f : m_.vf_range(v)) face_stamp_[size_t(f.idx())] = stamp_;
    if (!moved_faces_clear()) return ++refused, false;
    return true;
  }

  // Flipping edge e (faces (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c)) keeps the
  // cage enclosing and free of self-intersections: the solid (a, b, c, d) it sweeps meets no
  // part of the model, the new faces do not fold and meet no other face.
  bool allows_flip(OMesh::EdgeHandle e) {
    if (!m_.is_flip_ok(e)) return false;
    const HH h = m_.halfedge_handle(e, 0), o = m_.halfedge_handle(e, 1);
    const VH a = m_.from_vertex_handle(h), b = m_.to_vertex_handle(h);
    const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h)), d = m_.to_vertex_handle(m_.next_halfedge_handle(o));
    const Vec3 pa = pos(m_, a), pb = pos(m_, b), pc = pos(m_, c), pd = pos(m_, d);
    moved_.clear();
    moved_.push_back({{pa, pd, pc}, {a.idx(), d.idx(), c.idx()}});
    moved_.push_back({{pd, pb, pc}, {d.idx(), b.idx(), c.idx()}});
    for (const MovedFace& t : moved_) {
      if ((t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]).squaredNorm() <= min_area2_) return false;
      if (min_angle_sine > 0.0 && smallest_angle_sine(t.p[0], t.p[1], t.p[2]) < min_angle_sine) return false;
    }
    if (improper_contact(moved_[0].p, moved_[0].id, moved_[1].p, moved_[1].id)) return false;
    if (!model_.hull_is_clear(pa, pb, pc, pd)) return ++refused, false;
    ++stamp_;
    face_stamp_[size_t(m_.face_handle(h).idx())] = face_stamp_[size_t(m_.face_handle(o).idx())] = stamp_;
    if (!moved_faces_clear()) return ++refused, false;
    return true;
  }

  // Flips e (allows_flip said yes), keeping the face grid.
  void flip(OMesh::EdgeHandle e) {
    const auto f0 = m_.face_handle(m_.halfedge_handle(e, 0)), f1 = m_.face_handle(m_.halfedge_handle(e, 1));
    grid_.remove(f0.idx()), grid_.remove(f1.idx());
    m_.flip(e);
    grid_.insert(f0.idx(), box_of(f0)), grid_.insert(f1.idx(), box_of(f1));
  }

  // Sine of the smallest angle of triangle (p, q, r) (0 when degenerate).
  static double smallest_angle_sine(const Vec3& p, const Vec3& q, const Vec3& r) {
    const double a2 = (q - r).squaredNorm(), b2 = (r - p).squaredNorm(), c2 = (p - q).squaredNorm();
    const double twice_area = (q - p).cross(r - p).norm();
    // sin(angle at p) = 2A / (|pq| |pr|); the smallest angle is opposite the shortest side.
    const double longest_pair = std::max({b2 * c2, a2 * c2, a2 * b2});
    return longest_pair > 0.0 ? twice_area / std::sqrt(longest_pair) : 0.0;
  }

 private:
  // The faces in moved_ meet no face of the cage but those stamped (the ones they replace).
  bool moved_faces_clear() {
    for (const MovedFace& t : moved_) {
      const FaceGrid::Box tb{t.p[0].cwiseMin(t.p[1]).cwiseMin(t.p[2]), t.p[0].cwiseMax(t.p[1]).cwiseMax(t.p[2])};
      const bool clear = grid_.for_each_near(tb, [&](int fi) {
        if (face_stamp_[size_t(fi)] == stamp_) return true;
        Vec3 u[3];
        int ui[3], k = 0;
        for (auto x : m_.fv_range(OMesh::FaceHandle(fi))) u[k] = pos(m_, x), ui[k++] = x.idx();
        return !improper_contact(t.p, t.id, u, ui);
      });
      if (!clear) return false;
    }
    return true;
  }

 public:
  void before_change(VH v) {
    for (auto f : m_.vf_range(v)) grid_.remove(f.idx());
  }
  void after_change(VH w) {
    for (auto f : m_.vf_range(w)) {
      grid_.remove(f.idx());
      grid_.insert(f.idx(), box_of(f));
    }
  }

 private:
  FaceGrid::Box box_of(OMesh::FaceHandle f) const {
    Vec3 lo = Vec3::Constant(1e300), hi = -lo;
    for (auto x : m_.fv_range(f)) lo = lo.cwiseMin(pos(m_, x)), hi = hi.cwiseMax(pos(m_, x));
    return {lo, hi};
  }

  OMesh& m_;
  const ModelClearance& model_;
  double min_area2_;
  FaceGrid grid_;
  struct MovedFace {
    Vec3 p[3];
    int id[3];
  };
  Fan fan_;                          // the moving vertex's fan
  std::vector<MovedFace> moved_;     // the faces around the moving vertex, at their new place
  std::vector<uint32_t> face_stamp_;  // == stamp_: a face around the moving vertex
  uint32_t stamp_ = 0;
  std::vector<std::array<Vec3, 2>> fan_points_;
  std::vector<uint32_t> witness_;  // per vertex: the model triangle that last refused moving it
};

}  // namespace cagekit::detail
