#include "model_clearance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
  std::vector<Point> points;  // point cloud only
  Tree tree;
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
  if (model.F.rows() == 0)
    for (Eigen::Index v = 0; v < model.V.rows(); ++v) impl_->points.push_back(P(vertex(model, int(v))));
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
