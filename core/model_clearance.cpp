#include "model_clearance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <iterator>
#include <vector>

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using Tetrahedron = K::Tetrahedron_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Point P(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

}  // namespace

struct ModelClearance::Impl {
  std::vector<Triangle> triangles;
  std::vector<std::array<Vec3, 3>> corners;  // the same triangles, for the floating-point filter
  std::vector<Point> points;  // point cloud only
  Tree tree;
  double mean_edge = 0.0;     // mean triangle edge length
};

ModelClearance::ModelClearance(const Mesh& model) : impl_(std::make_unique<Impl>()) {
  for (Eigen::Index f = 0; f < model.F.rows(); ++f) {
    Triangle t(P(vertex(model, model.F(f, 0))), P(vertex(model, model.F(f, 1))),
               P(vertex(model, model.F(f, 2))));
    if (t.is_degenerate()) {
      // Kept as its corner points: a degenerate triangle lies in the model's other faces or
      // is a sliver whose points must still be avoided.
      for (int k = 0; k < 3; ++k) impl_->points.push_back(t.vertex(k));
    } else {
      impl_->triangles.push_back(t);
    }
  }
  for (int v : loose_vertices(model)) impl_->points.push_back(P(vertex(model, v)));
  double edges = 0.0;
  for (const Triangle& t : impl_->triangles)
    edges += std::sqrt(CGAL::squared_distance(t[0], t[1])) + std::sqrt(CGAL::squared_distance(t[1], t[2])) +
             std::sqrt(CGAL::squared_distance(t[2], t[0]));
  if (!impl_->triangles.empty()) impl_->mean_edge = edges / (3.0 * double(impl_->triangles.size()));
  impl_->corners.reserve(impl_->triangles.size());
  for (const Triangle& t : impl_->triangles)
    impl_->corners.push_back({Vec3(t[0].x(), t[0].y(), t[0].z()), Vec3(t[1].x(), t[1].y(), t[1].z()),
                              Vec3(t[2].x(), t[2].y(), t[2].z())});
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.build();
}

ModelClearance::~ModelClearance() = default;

bool ModelClearance::hull_is_clear(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) const {
  const Point pa = P(a), pb = P(b), pc = P(c), pd = P(d);
  const bool has_tree = !impl_->triangles.empty();
  if (CGAL::orientation(pa, pb, pc, pd) != CGAL::COPLANAR) {
    const Tetrahedron tet(pa, pb, pc, pd);
    if (has_tree && impl_->tree.do_intersect(tet)) return false;
    for (const Point& p : impl_->points)
      if (!tet.has_on_unbounded_side(p)) return false;
    return true;
  }
  // Flat: the hull is covered by the four triangles on three of the points (some of which may
  // be segments or points themselves).
  const Point q[4] = {pa, pb, pc, pd};
  for (int skip = 0; skip < 4; ++skip) {
    Point t[3];
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != skip) t[n++] = q[i];
    const Triangle tri(t[0], t[1], t[2]);
    if (!tri.is_degenerate()) {
      if (has_tree && impl_->tree.do_intersect(tri)) return false;
      for (const Point& p : impl_->points)
        if (tri.has_on(p)) return false;
    } else {
      for (int e = 0; e < 3; ++e) {
        const Segment s(t[e], t[(e + 1) % 3]);
        if (s.is_degenerate()) continue;
        if (has_tree && impl_->tree.do_intersect(s)) return false;
        for (const Point& p : impl_->points)
          if (s.has_on(p)) return false;
      }
    }
  }
  return true;
}

namespace {

// The closed tetrahedron `tet` and the closed triangle `tri` are certainly disjoint: a face
// plane of the tetrahedron or the triangle's plane separates them by more than a margin far
// above floating-point error. False means "maybe not" (the exact test decides).
bool clearly_disjoint(const Vec3* tet, const Vec3* tri, double scale) {
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int i = 0; i < 4; ++i) {
    const Vec3 &a = tet[face[i][0]], &b = tet[face[i][1]], &c = tet[face[i][2]];
    const Vec3 e0 = b - a, e1 = c - a;
    const Vec3 n = e0.cross(e1);
    const double margin = 1e-9 * e0.norm() * e1.norm() * scale;
    const double inside = n.dot(tet[i] - a);
    if (std::abs(inside) <= margin) continue;
    const double sign = inside > 0.0 ? -1.0 : 1.0;  // sign * n points outwards
    if (sign * n.dot(tri[0] - a) > margin && sign * n.dot(tri[1] - a) > margin &&
        sign * n.dot(tri[2] - a) > margin)
      return true;
  }
  const Vec3 e0 = tri[1] - tri[0], e1 = tri[2] - tri[0];
  const Vec3 n = e0.cross(e1);
  const double margin = 1e-9 * e0.norm() * e1.norm() * scale;
  int above = 0, below = 0;
  for (int k = 0; k < 4; ++k) {
    const double d = n.dot(tet[k] - tri[0]);
    above += d > margin;
    below += d < -margin;
  }
  if (above == 4 || below == 4) return true;
  // Axes across a tetrahedron edge and a triangle edge.
  static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& te : edge) {
    const Vec3 d = tet[te[1]] - tet[te[0]];
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = tri[(k + 1) % 3] - tri[k];
      const Vec3 axis = d.cross(e);
      const double margin = 1e-9 * d.norm() * e.norm() * scale;
      double tlo = 1e300, thi = -1e300, rlo = 1e300, rhi = -1e300;
      for (int i = 0; i < 4; ++i) {
        const double x = axis.dot(tet[i] - tri[0]);
        tlo = std::min(tlo, x), thi = std::max(thi, x);
      }
      for (int i = 0; i < 3; ++i) {
        const double x = axis.dot(tri[i] - tri[0]);
        rlo = std::min(rlo, x), rhi = std::max(rhi, x);
      }
      if (tlo > rhi + 2.0 * margin || rlo > thi + 2.0 * margin) return true;
    }
  }
  return false;
}


// Closed triangles a and b are certainly disjoint: separated along a normal, an edge-edge
// axis, or an in-plane axis (for coplanar pairs), by more than a wide floating-point margin.
bool triangles_clearly_disjoint(const Vec3* a, const Vec3* b, double scale) {
  auto separated = [&](const Vec3& axis, double magnitude) {
    const double margin = 1e-9 * magnitude * scale;
    double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
    for (int i = 0; i < 3; ++i) {
      const double x = axis.dot(a[i] - a[0]), y = axis.dot(b[i] - a[0]);
      alo = std::min(alo, x), ahi = std::max(ahi, x), blo = std::min(blo, y), bhi = std::max(bhi, y);
    }
    return alo > bhi + 2.0 * margin || blo > ahi + 2.0 * margin;
  };
  Vec3 ea[3], eb[3];
  for (int i = 0; i < 3; ++i) ea[i] = a[(i + 1) % 3] - a[i], eb[i] = b[(i + 1) % 3] - b[i];
  const Vec3 na = ea[0].cross(ea[1]), nb = eb[0].cross(eb[1]);
  const double ma = ea[0].norm() * ea[1].norm(), mb = eb[0].norm() * eb[1].norm();
  if (separated(na, ma) || separated(nb, mb)) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separated(ea[i].cross(eb[j]), ea[i].norm() * eb[j].norm())) return true;
  for (int i = 0; i < 3; ++i) {
    if (separated(na.cross(ea[i]), ma * ea[i].norm())) return true;
    if (separated(nb.cross(eb[i]), mb * eb[i].norm())) return true;
  }
  return false;
}

}  // namespace

bool ModelClearance::fan_is_clear(const Vec3& p, const Vec3& q,
                                  const std::vector<std::array<Vec3, 2>>& fan) const {
  if (fan.empty()) return true;
  Vec3 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  for (const auto& ab : fan) lo = lo.cwiseMin(ab[0]).cwiseMin(ab[1]), hi = hi.cwiseMax(ab[0]).cwiseMax(ab[1]);
  const double scale = (hi - lo).norm() + 1e-300;
  // A fan spanning many model triangles (a dense model): gathering them all costs more than
  // one tree query per hull, which prunes with the hull itself.
  if (impl_->mean_edge > 0.0 && scale > 64.0 * impl_->mean_edge) {
    for (const auto& ab : fan)
      if (!hull_is_clear(p, q, ab[0], ab[1])) return false;
    return true;
  }
  const double pad = 1e-9 * scale;  // closed sets: keep touching candidates
  const CGAL::Bbox_3 box(lo.x() - pad, lo.y() - pad, lo.z() - pad, hi.x() + pad, hi.y() + pad, hi.z() + pad);
  std::vector<Primitive::Id> near;
  if (!impl_->triangles.empty()) impl_->tree.all_intersected_primitives(box, std::back_inserter(near));
  std::vector<const Point*> near_points;
  for (const Point& pt : impl_->points)
    if (CGAL::do_overlap(box, pt.bbox())) near_points.push_back(&pt);
  if (near.empty() && near_points.empty()) return true;
  // The candidates' corners and boxes, contiguous for the loops below.
  struct Candidate {
    Vec3 corner[3], lo, hi;
    const Triangle* exact;
  };
  std::vector<Candidate> cand(near.size());
  for (size_t i = 0; i < near.size(); ++i) {
    const auto& c = impl_->corners[size_t(near[i] - impl_->triangles.begin())];
    cand[i] = {{c[0], c[1], c[2]}, c[0].cwiseMin(c[1]).cwiseMin(c[2]), c[0].cwiseMax(c[1]).cwiseMax(c[2]), &*near[i]};
  }
  const Point pp = P(p), pq = P(q);
  for (const auto& ab : fan) {
    const Vec3 tet[4] = {p, q, ab[0], ab[1]};
    const Point pa = P(ab[0]), pb = P(ab[1]);
    if (CGAL::orientation(pp, pq, pa, pb) == CGAL::COPLANAR) {
      // Flat: the hull is covered by its non-degenerate triangles on three of the points.
      const Vec3 pts[4] = {p, q, ab[0], ab[1]};
      Vec3 cover[4][3];
      int covers = 0;
      for (int skip = 0; skip < 4; ++skip) {
        Vec3* t = cover[covers];
        for (int i = 0, k = 0; i < 4; ++i)
          if (i != skip) t[k++] = pts[i];
        if (!Triangle(P(t[0]), P(t[1]), P(t[2])).is_degenerate()) ++covers;
      }
      if (covers == 0 || !near_points.empty()) {
        if (!hull_is_clear(p, q, ab[0], ab[1])) return false;
        continue;
      }
      for (int c = 0; c < covers; ++c) {
        const Vec3* t = cover[c];
        const Vec3 clo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), chi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
        const Triangle ct(P(t[0]), P(t[1]), P(t[2]));
        for (const Candidate& k : cand) {
          if ((k.lo.array() > chi.array() + pad).any() || (k.hi.array() < clo.array() - pad).any()) continue;
          if (triangles_clearly_disjoint(t, k.corner, (chi.cwiseMax(k.hi) - clo.cwiseMin(k.lo)).norm())) continue;
          if (CGAL::do_intersect(ct, *k.exact)) return false;
        }
      }
      continue;
    }
    const Vec3 tlo = p.cwiseMin(q).cwiseMin(ab[0]).cwiseMin(ab[1]);
    const Vec3 thi = p.cwiseMax(q).cwiseMax(ab[0]).cwiseMax(ab[1]);
    const Tetrahedron tetra(pp, pq, pa, pb);
    for (const Candidate& k : cand) {
      if ((k.lo.array() > thi.array() + pad).any() || (k.hi.array() < tlo.array() - pad).any()) continue;
      if (clearly_disjoint(tet, k.corner, (thi.cwiseMax(k.hi) - tlo.cwiseMin(k.lo)).norm())) continue;
      if (CGAL::do_intersect(tetra, *k.exact)) return false;
    }
    for (const Point* pt : near_points)
      if (!tetra.has_on_unbounded_side(*pt)) return false;
  }
  return true;
}

int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return int(CGAL::orientation(P(a), P(b), P(c), P(d)));
}

bool segment_meets_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                            const Vec3& e) {
  const Triangle t(P(c), P(d), P(e));
  if (t.is_degenerate()) return false;
  if (a == b) return t.has_on(P(a));
  return CGAL::do_intersect(Segment(P(a), P(b)), t);
}

bool triangles_intersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                         const Vec3& e, const Vec3& f) {
  const Triangle t0(P(a), P(b), P(c)), t1(P(d), P(e), P(f));
  if (!t0.is_degenerate() && !t1.is_degenerate()) return CGAL::do_intersect(t0, t1);
  if (t0.is_degenerate() && t1.is_degenerate()) return false;  // refinement never creates these
  const Triangle& t = t0.is_degenerate() ? t1 : t0;
  const Triangle& s = t0.is_degenerate() ? t0 : t1;
  for (int k = 0; k < 3; ++k) {
    const Segment seg(s.vertex(k), s.vertex((k + 1) % 3));
    if (!seg.is_degenerate() && CGAL::do_intersect(seg, t)) return true;
  }
  return false;
}

}  // namespace cagekit
