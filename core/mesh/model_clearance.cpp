#include "core/mesh/model_clearance.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <parallel/algorithm>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using Tetrahedron = K::Tetrahedron_3;

Point P(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

// A model triangle as the floating-point filter sees it: corners, box, box diagonal, plane
// normal (the unnormalised cross product of two edges) and that product's error scale.
struct FilterTriangle {
  Vec3 corner[3], lo, hi, normal;
  double size;          // |hi - lo|
  double normal_scale;  // |e0| |e1|
};

bool boxes_overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return !(alo.x() > bhi.x() || alo.y() > bhi.y() || alo.z() > bhi.z() || ahi.x() < blo.x() || ahi.y() < blo.y() ||
           ahi.z() < blo.z());
}

// x rounded to a float towards -infinity (down) or +infinity.
float float_down(double x) {
  const float f = float(x);
  return double(f) > x ? std::nextafter(f, -HUGE_VALF) : f;
}
float float_up(double x) {
  const float f = float(x);
  return double(f) < x ? std::nextafter(f, HUGE_VALF) : f;
}

// A triangle's entry in a grid cell: its box rounded outwards to floats, so that the first
// test of a query needs no access to the triangle itself.
struct CellItem {
  float lo[3], hi[3];
  uint32_t triangle;
  bool overlaps(const float* qlo, const float* qhi) const {
    return !(lo[0] > qhi[0] || lo[1] > qhi[1] || lo[2] > qhi[2] || hi[0] < qlo[0] || hi[1] < qlo[1] ||
             hi[2] < qlo[2]);
  }
};

// Marks of the triangles one query has already seen, per thread (queries are const and may
// run concurrently).
class Seen {
 public:
  void begin(size_t n) {
    if (mark_.size() < n) mark_.resize(n, 0);
    if (++epoch_ == 0) std::fill(mark_.begin(), mark_.end(), 0), epoch_ = 1;
  }
  bool first(uint32_t i) {
    if (mark_[i] == epoch_) return false;
    mark_[i] = epoch_;
    return true;
  }

 private:
  std::vector<uint32_t> mark_;
  uint32_t epoch_ = 0;
};

// Separating planes of a closed tetrahedron, computed once and tested against many triangles
// and grid cells. Margins are far above floating-point error: `scale` must bound the distance
// between any tetrahedron point and any point tested against it. A "clearly" test returning
// false means "maybe not" (the exact test decides).
class TetSeparator {
 public:
  explicit TetSeparator(const Vec3* tet) {
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    for (int i = 0; i < 4; ++i) tet_[i] = tet[i];
    lo_ = tet[0].cwiseMin(tet[1]).cwiseMin(tet[2]).cwiseMin(tet[3]);
    hi_ = tet[0].cwiseMax(tet[1]).cwiseMax(tet[2]).cwiseMax(tet[3]);
    size_ = (hi_ - lo_).norm();
    slack_ = 1e-6 * std::max(lo_.cwiseAbs().maxCoeff(), hi_.cwiseAbs().maxCoeff());
    for (int i = 0; i < 4; ++i) {
      const Vec3 &a = tet[face[i][0]], &b = tet[face[i][1]], &c = tet[face[i][2]];
      const Vec3 e0 = b - a, e1 = c - a;
      const Vec3 n = e0.cross(e1);
      const double unit = 1e-9 * e0.norm() * e1.norm();
      const double inside = n.dot(tet[i] - a);
      if (std::abs(inside) <= unit * size_) continue;
      planes_[planes_count_++] = {inside > 0.0 ? Vec3(-n) : n, n.cwiseAbs(), a, unit};
    }
  }

  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }
  double size() const { return size_; }

  // The box [lo, hi] (which overlaps the tetrahedron's box, up to rounding to floats) lies
  // clearly outside a face plane.
  bool box_clearly_outside(const Vec3& lo, const Vec3& hi) const {
    const Vec3 c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
    const double scale = size_ + slack_ + 2.0 * (e.x() + e.y() + e.z());
    for (int i = 0; i < planes_count_; ++i) {
      const Plane& pl = planes_[i];
      const double d = pl.normal.dot(c - pl.point) - pl.abs_normal.dot(e);
      if (d > pl.unit * scale) return true;
    }
    return false;
  }

  // A face plane of the tetrahedron, the triangle's plane, or an axis across a tetrahedron
  // edge and a triangle edge separates the two (the triangle's box overlaps the tetrahedron's).
  bool clearly_disjoint(const FilterTriangle& t) const {
    const double scale = size_ + t.size;
    for (int i = 0; i < planes_count_; ++i) {
      const Plane& pl = planes_[i];
      const double margin = pl.unit * scale;
      if (pl.normal.dot(t.corner[0] - pl.point) > margin && pl.normal.dot(t.corner[1] - pl.point) > margin &&
          pl.normal.dot(t.corner[2] - pl.point) > margin)
        return true;
    }
    const double margin = 1e-9 * t.normal_scale * scale;
    int above = 0, below = 0;
    for (int k = 0; k < 4; ++k) {
      const double d = t.normal.dot(tet_[k] - t.corner[0]);
      above += d > margin;
      below += d < -margin;
    }
    if (above == 4 || below == 4) return true;
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& te : edge) {
      const Vec3 d = tet_[te[1]] - tet_[te[0]];
      for (int k = 0; k < 3; ++k) {
        const Vec3 e = t.corner[(k + 1) % 3] - t.corner[k];
        const Vec3 axis = d.cross(e);
        const double m = 1e-9 * d.norm() * e.norm() * scale;
        double tlo = 1e300, thi = -1e300, rlo = 1e300, rhi = -1e300;
        for (int i = 0; i < 4; ++i) {
          const double x = axis.dot(tet_[i] - t.corner[0]);
          tlo = std::min(tlo, x), thi = std::max(thi, x);
        }
        for (int i = 0; i < 3; ++i) {
          const double x = axis.dot(t.corner[i] - t.corner[0]);
          rlo = std::min(rlo, x), rhi = std::max(rhi, x);
        }
        if (tlo > rhi + 2.0 * m || rlo > thi + 2.0 * m) return true;
      }
    }
    return false;
  }

 private:
  struct Plane {
    Vec3 normal, abs_normal, point;  // outward normal, its absolute values, a point of the plane
    double unit;         // error margin per unit of `scale`
  };
  Vec3 tet_[4], lo_, hi_;
  double size_;
  double slack_;  // bound on the rounding of boxes to floats near the tetrahedron
  Plane planes_[4];
  int planes_count_ = 0;
};

// The point sets a (na points) and b (nb points) project onto `axis` in intervals apart by
// more than a margin far above rounding error (magnitude: the product of the lengths the axis
// was computed from; scale: a bound on the distance between any two of the points).
bool separated_along(const Vec3& axis, double magnitude, const Vec3* a, int na, const Vec3* b, int nb,
                     double scale) {
  const double margin = 1e-9 * magnitude * scale;
  double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
  for (int i = 0; i < na; ++i) {
    const double x = axis.dot(a[i] - a[0]);
    alo = std::min(alo, x), ahi = std::max(ahi, x);
  }
  for (int i = 0; i < nb; ++i) {
    const double y = axis.dot(b[i] - a[0]);
    blo = std::min(blo, y), bhi = std::max(bhi, y);
  }
  return alo > bhi + 2.0 * margin || blo > ahi + 2.0 * margin;
}

// Closed triangles a and b are certainly disjoint: separated along a normal, an edge-edge
// axis, or an in-plane axis (for coplanar pairs), by more than a wide floating-point margin
// (scale: an upper bound on the distance between their points).
bool triangles_clearly_disjoint(const Vec3* a, const Vec3* b, double scale) {
  Vec3 ea[3], eb[3];
  for (int i = 0; i < 3; ++i) ea[i] = a[(i + 1) % 3] - a[i], eb[i] = b[(i + 1) % 3] - b[i];
  const Vec3 na = ea[0].cross(ea[1]), nb = eb[0].cross(eb[1]);
  const double ma = ea[0].norm() * ea[1].norm(), mb = eb[0].norm() * eb[1].norm();
  auto separated = [&](const Vec3& axis, double magnitude) { return separated_along(axis, magnitude, a, 3, b, 3, scale); };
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

// The closed segment s (two points) and the closed triangle t are certainly disjoint, as above.
bool segment_triangle_clearly_disjoint(const Vec3* s, const Vec3* t, double scale) {
  const Vec3 d = s[1] - s[0];
  Vec3 e[3];
  for (int i = 0; i < 3; ++i) e[i] = t[(i + 1) % 3] - t[i];
  const Vec3 n = e[0].cross(e[1]);
  const double mn = e[0].norm() * e[1].norm(), md = d.norm();
  auto separated = [&](const Vec3& axis, double magnitude) { return separated_along(axis, magnitude, s, 2, t, 3, scale); };
  if (separated(n, mn) || separated(n.cross(d), mn * md)) return true;
  for (int i = 0; i < 3; ++i)
    if (separated(d.cross(e[i]), md * e[i].norm()) || separated(n.cross(e[i]), mn * e[i].norm())) return true;
  return false;
}

// Diagonal of the box of n points: a bound on the distance between any two of them.
double spread(const Vec3* points, int n) {
  Vec3 lo = points[0], hi = lo;
  for (int i = 1; i < n; ++i) lo = lo.cwiseMin(points[i]), hi = hi.cwiseMax(points[i]);
  return (hi - lo).norm();
}

// Spreads the low 21 bits of x to every third bit (for a Morton code).
uint64_t spread_bits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

// The order of the given faces along a Morton curve through their centroids, so that faces
// close in space are close in memory (queries touch a few cache lines instead of many).
std::vector<uint32_t> order_along_curve(const Mesh& model, const std::vector<uint32_t>& faces) {
  std::vector<Vec3> centroid(faces.size());
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Index f = faces[i];
    const Vec3 a = vertex(model, model.F(f, 0)), b = vertex(model, model.F(f, 1)), c = vertex(model, model.F(f, 2));
    centroid[i] = Vec3(a.x() + b.x() + c.x(), a.y() + b.y() + c.y(), a.z() + b.z() + c.z()) / 3.0;
  }
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = -lo;  // min and max: exact in any order
  for (const Vec3& c : centroid) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  const double scale = double(0x1fffff) / std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::pair<uint64_t, uint32_t>> key(faces.size());
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < faces.size(); ++i) {
    uint64_t code = 0;
    for (int k = 0; k < 3; ++k) code |= spread_bits(uint64_t((centroid[i][k] - lo[k]) * scale)) << k;
    key[i] = {code, faces[i]};
  }
  __gnu_parallel::sort(key.begin(), key.end());  // the keys are distinct: one order for any thread count
  std::vector<uint32_t> order(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) order[i] = key[i].second;
  return order;
}

}  // namespace

// The model's triangles in a uniform grid over their bounding box: each triangle is listed in
// every cell its box overlaps (cells in CSR form: cell c holds items[start[c] .. start[c+1])),
// and its box is a superset of the triangle's (rounded outwards to floats).
struct ModelClearance::Impl {
  std::vector<FilterTriangle> filter;  // the non-degenerate triangles, with what the filter uses
  std::vector<Point> points;           // loose points (point clouds, degenerate triangles)
  std::vector<Vec3> point_coords;      // the same points
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // box of the triangles
  double h = 1.0, inv_h = 1.0;                // cell edge
  double cell_pad = 0.0;  // rounding bound of a point's cell: cell boxes are grown by this
  int dims[3] = {0, 0, 0};
  std::vector<uint32_t> start;
  std::vector<CellItem> items;

  int cell(double x, int k) const {
    return int(std::clamp(std::floor((x - lo[k]) * inv_h), 0.0, double(dims[k] - 1)));
  }

  void build_grid(double mean_edge, double cell_size) {
    const size_t n = filter.size();
    if (n == 0) return;
    lo = filter[0].lo, hi = filter[0].hi;
    for (const FilterTriangle& t : filter) lo = lo.cwiseMin(t.lo), hi = hi.cwiseMax(t.hi);
    const Vec3 ext = hi - lo;
    // Cells about four mean edges wide, at most 4 per triangle and 2^22 in all (or as asked).
    const double cap = cell_size > 0.0 ? double(1 << 22) : std::min(4.0 * double(n), double(1 << 22));
    h = std::max({cell_size > 0.0 ? cell_size : 4.0 * mean_edge, ext.maxCoeff() / 1024.0, 1e-300});
    auto count = [&](double e) { return std::ceil(e / h); };
    while (std::max(1.0, count(ext.x())) * std::max(1.0, count(ext.y())) * std::max(1.0, count(ext.z())) > cap)
      h *= 1.25;
    inv_h = 1.0 / h;
    for (int k = 0; k < 3; ++k) dims[k] = std::max(1, int(std::ceil(ext[k] * inv_h)));
    cell_pad = 1e-9 * (lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff() + h);
    const size_t cells = size_t(dims[0]) * dims[1] * dims[2];
    start.assign(cells + 1, 0);
    // Each triangle's cell range, computed once (dims are at most 1025 along an axis).
    std::vector<std::array<uint16_t, 6>> range(n);
#pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      const FilterTriangle& t = filter[i];
      range[i] = {uint16_t(cell(t.lo.x(), 0)), uint16_t(cell(t.hi.x(), 0)), uint16_t(cell(t.lo.y(), 1)),
                  uint16_t(cell(t.hi.y(), 1)), uint16_t(cell(t.lo.z(), 2)), uint16_t(cell(t.hi.z(), 2))};
    }
    auto for_cells = [&](size_t i, auto f) {
      const std::array<uint16_t, 6>& r = range[i];
      for (int z = r[4]; z <= r[5]; ++z)
        for (int y = r[2]; y <= r[3]; ++y)
          for (int x = r[0]; x <= r[1]; ++x) f(index(x, y, z));
    };
    // Counts, then starts (start[c] the first item of cell c), advanced while filling to the
    // next cell's start, then shifted back.
    for (size_t i = 0; i < n; ++i) for_cells(i, [&](size_t c) { ++start[c]; });
    uint32_t total = 0;
    for (size_t c = 0; c < cells; ++c) {
      const uint32_t k = start[c];
      start[c] = total;
      total += k;
    }
    items.resize(total);
    for (size_t i = 0; i < n; ++i) {
      const FilterTriangle& t = filter[i];
      const CellItem item{{float_down(t.lo.x()), float_down(t.lo.y()), float_down(t.lo.z())},
                          {float_up(t.hi.x()), float_up(t.hi.y()), float_up(t.hi.z())},
                          uint32_t(i)};
      for_cells(i, [&](size_t c) { items[start[c]++] = item; });
    }
    for (size_t c = cells; c > 0; --c) start[c] = start[c - 1];
    start[0] = 0;
  }

  size_t index(int x, int y, int z) const { return (size_t(z) * dims[1] + y) * dims[0] + x; }

  // Calls visit(i) once for every triangle i whose box overlaps [qlo, qhi], except where
  // skip(box_lo, box_hi) is true for its (float) box or for the boxes of all cells listing it;
  // stops when visit returns false. skip may be true only for a box of which no point meets
  // the query region: every point of a triangle lies in its box and in a cell listing it, so
  // a triangle meeting the region is visited.
  template <class Skip, class Visit>
  bool for_each_near(const Vec3& qlo, const Vec3& qhi, Skip skip, Visit visit) const {
    if (filter.empty() || !boxes_overlap(qlo, qhi, lo, hi)) return true;
    thread_local Seen seen;
    seen.begin(filter.size());
    const float flo[3] = {float_down(qlo.x()), float_down(qlo.y()), float_down(qlo.z())};
    const float fhi[3] = {float_up(qhi.x()), float_up(qhi.y()), float_up(qhi.z())};
    int c0[3], c1[3];
    for (int k = 0; k < 3; ++k) c0[k] = cell(qlo[k], k), c1[k] = cell(qhi[k], k);
    auto edge = [&](int i, int k, bool upper) {
      if (!upper) return i == 0 ? lo[k] - cell_pad : lo[k] + i * h - cell_pad;
      return i == dims[k] - 1 ? std::max(hi[k], lo[k] + (i + 1) * h) + cell_pad : lo[k] + (i + 1) * h + cell_pad;
    };
    for (int z = c0[2]; z <= c1[2]; ++z)
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int x = c0[0]; x <= c1[0]; ++x) {
          const size_t c = index(x, y, z);
          if (start[c] == start[c + 1]) continue;
          const Vec3 clo(edge(x, 0, false), edge(y, 1, false), edge(z, 2, false));
          const Vec3 chi(edge(x, 0, true), edge(y, 1, true), edge(z, 2, true));
          if (skip(clo, chi)) continue;
          for (uint32_t j = start[c]; j < start[c + 1]; ++j) {
            const CellItem& item = items[j];
            // An item's box is its triangle's in every cell: one skip test per triangle.
            if (!item.overlaps(flo, fhi) || !seen.first(item.triangle) ||
                skip(Vec3(item.lo[0], item.lo[1], item.lo[2]), Vec3(item.hi[0], item.hi[1], item.hi[2])))
              continue;
            const FilterTriangle& t = filter[item.triangle];
            if (boxes_overlap(t.lo, t.hi, qlo, qhi) && !visit(item.triangle)) return false;
          }
        }
    return true;
  }

  Triangle triangle(uint32_t i) const {  // exact
    const Vec3* c = filter[i].corner;
    return Triangle(P(c[0]), P(c[1]), P(c[2]));
  }

  // The closed, non-flat tetrahedron meets triangle i.
  bool tetrahedron_meets(const TetSeparator& sep, const Tetrahedron& exact, uint32_t i) const {
    return !sep.clearly_disjoint(filter[i]) && CGAL::do_intersect(exact, triangle(i));
  }

  // The closed, non-flat tetrahedron meets no triangle and holds no point. A refusing
  // triangle's index goes to *hit, if given.
  bool tetrahedron_is_clear(const Vec3* tet, uint32_t* hit = nullptr) const {
    const TetSeparator sep(tet);
    const double pad = 1e-9 * sep.size();  // closed sets: keep touching candidates
    const Vec3 qlo = sep.lo().array() - pad, qhi = sep.hi().array() + pad;
    const Tetrahedron exact(P(tet[0]), P(tet[1]), P(tet[2]), P(tet[3]));
    const bool clear = for_each_near(
        qlo, qhi, [&](const Vec3& clo, const Vec3& chi) { return sep.box_clearly_outside(clo, chi); },
        [&](uint32_t i) {
          if (!tetrahedron_meets(sep, exact, i)) return true;
          if (hit) *hit = i;
          return false;
        });
    if (!clear) return false;
    for (size_t i = 0; i < points.size(); ++i)
      if (boxes_overlap(point_coords[i], point_coords[i], qlo, qhi) && !exact.has_on_unbounded_side(points[i]))
        return false;
    return true;
  }

  // The closed, non-degenerate triangle t meets no model triangle and holds no point.
  bool triangle_is_clear(const Vec3* t) const {
    const Vec3 tlo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), thi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
    const double size = (thi - tlo).norm(), pad = 1e-9 * size;
    const Triangle exact(P(t[0]), P(t[1]), P(t[2]));
    const bool clear = for_each_near(
        tlo.array() - pad, thi.array() + pad, [](const Vec3&, const Vec3&) { return false; },
        [&](uint32_t i) {
          return triangles_clearly_disjoint(t, filter[i].corner, size + filter[i].size) ||
                 !CGAL::do_intersect(exact, triangle(i));
        });
    if (!clear) return false;
    for (const Point& p : points)
      if (exact.has_on(p)) return false;
    return true;
  }

  // The closed, non-degenerate segment ab meets no model triangle and holds no point.
  bool segment_is_clear(const Vec3& a, const Vec3& b) const {
    const Vec3 slo = a.cwiseMin(b), shi = a.cwiseMax(b);
    const double pad = 1e-9 * (shi - slo).norm();
    const Segment exact(P(a), P(b));
    const bool clear = for_each_near(
        slo.array() - pad, shi.array() + pad, [](const Vec3&, const Vec3&) { return false; },
        [&](uint32_t i) { return !CGAL::do_intersect(exact, triangle(i)); });
    if (!clear) return false;
    for (const Point& p : points)
      if (exact.has_on(p)) return false;
    return true;
  }
};

ModelClearance::ModelClearance(const Mesh& model, double cell_size) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // The per-face work in parallel, everything order-dependent in file order: the structure is the
  // same for any thread count.
  std::vector<uint8_t> flat(size_t(model.F.rows()));
#pragma omp parallel for schedule(static)
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    flat[size_t(f)] = CGAL::collinear(P(vertex(model, model.F(f, 0))), P(vertex(model, model.F(f, 1))),
                                      P(vertex(model, model.F(f, 2))));
  std::vector<uint32_t> faces;
  faces.reserve(size_t(model.F.rows()));
  for (Eigen::Index f = 0; f < model.F.rows(); ++f) {
    if (flat[size_t(f)]) {
      // Kept as its corner points: a degenerate triangle lies in the model's other faces or
      // is a sliver whose points must still be avoided.
      for (int k = 0; k < 3; ++k) m.points.push_back(P(vertex(model, model.F(f, k))));
    } else {
      faces.push_back(uint32_t(f));
    }
  }
  for (int v : loose_vertices(model)) m.points.push_back(P(vertex(model, v)));
  for (const Point& p : m.points) m.point_coords.emplace_back(p.x(), p.y(), p.z());
  double edges = 0.0;
  m.filter.resize(faces.size());
  const std::vector<uint32_t> order = order_along_curve(model, faces);
  std::vector<double> perimeter(order.size());
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < order.size(); ++i) {
    FilterTriangle& f = m.filter[i];
    for (int k = 0; k < 3; ++k) f.corner[k] = vertex(model, model.F(order[i], k));
    const Vec3 e0 = f.corner[1] - f.corner[0], e1 = f.corner[2] - f.corner[0];
    f.lo = f.corner[0].cwiseMin(f.corner[1]).cwiseMin(f.corner[2]);
    f.hi = f.corner[0].cwiseMax(f.corner[1]).cwiseMax(f.corner[2]);
    f.size = (f.hi - f.lo).norm();
    f.normal = e0.cross(e1);
    f.normal_scale = e0.norm() * e1.norm();
    perimeter[i] = e0.norm() + e1.norm() + (f.corner[2] - f.corner[1]).norm();
  }
  for (const double p : perimeter) edges += p;  // in order: the cell size must not depend on threads
  m.build_grid(m.filter.empty() ? 0.0 : edges / (3.0 * double(m.filter.size())), cell_size);
}

ModelClearance::~ModelClearance() = default;

bool ModelClearance::hull_clear(const Impl& m, const Vec3* q, uint32_t* hit) {
  if (CGAL::orientation(P(q[0]), P(q[1]), P(q[2]), P(q[3])) != CGAL::COPLANAR) return m.tetrahedron_is_clear(q, hit);
  // Flat: the hull is covered by the non-degenerate triangles on three of the points, or, when
  // all four are collinear, by the segments between them.
  bool covered = false;
  for (int skip = 0; skip < 4; ++skip) {
    Vec3 t[3];
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != skip) t[n++] = q[i];
    if (Triangle(P(t[0]), P(t[1]), P(t[2])).is_degenerate()) continue;
    covered = true;
    if (!m.triangle_is_clear(t)) return false;
  }
  if (covered) return true;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (q[i] != q[j] && !m.segment_is_clear(q[i], q[j])) return false;
  return true;
}

bool ModelClearance::hull_is_clear(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) const {
  const Vec3 q[4] = {a, b, c, d};
  return hull_clear(*impl_, q, nullptr);
}

bool ModelClearance::triangle_is_clear(const Vec3& a, const Vec3& b, const Vec3& c) const {
  const Vec3 q[4] = {a, b, c, c};
  if (Triangle(P(a), P(b), P(c)).is_degenerate()) return hull_clear(*impl_, q, nullptr);
  return impl_->triangle_is_clear(q);
}

bool ModelClearance::fan_is_clear(const Vec3& p, const Vec3& q, const std::vector<std::array<Vec3, 2>>& fan,
                                  uint32_t* witness) const {
  const Impl& m = *impl_;
  if (witness && *witness < m.filter.size())
    for (const auto& ab : fan) {
      const Vec3 tet[4] = {p, q, ab[0], ab[1]};
      if (CGAL::orientation(P(p), P(q), P(ab[0]), P(ab[1])) == CGAL::COPLANAR) continue;
      const Tetrahedron exact(P(p), P(q), P(ab[0]), P(ab[1]));
      if (m.tetrahedron_meets(TetSeparator(tet), exact, *witness)) return false;
    }
  for (const auto& ab : fan) {
    const Vec3 hull[4] = {p, q, ab[0], ab[1]};
    if (!hull_clear(m, hull, witness)) return false;
  }
  return true;
}

int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return int(CGAL::orientation(P(a), P(b), P(c), P(d)));
}

bool segment_meets_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                            const Vec3& e) {
  const Vec3 pts[5] = {a, b, c, d, e};
  if (segment_triangle_clearly_disjoint(pts, pts + 2, spread(pts, 5))) return false;
  const Triangle t(P(c), P(d), P(e));
  if (t.is_degenerate()) return false;
  if (a == b) return t.has_on(P(a));
  return CGAL::do_intersect(Segment(P(a), P(b)), t);
}

bool triangles_intersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                         const Vec3& e, const Vec3& f) {
  const Vec3 pts[6] = {a, b, c, d, e, f};
  if (triangles_clearly_disjoint(pts, pts + 3, spread(pts, 6))) return false;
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
