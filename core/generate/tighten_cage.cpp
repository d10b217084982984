#include "core/generate/tighten_cage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/generate/cage_editing.hpp"
#include "core/generate/linear_program.hpp"
#include "core/generate/symmetric_cage.hpp"
#include "core/mesh/subdivide.hpp"

namespace cagekit {
namespace {

using namespace detail;

// The corners of face f, in order.
void corners(const OMesh& m, OMesh::FaceHandle f, Vec3* c) {
  int k = 0;
  for (auto v : m.fv_range(f)) c[k++] = pos(m, v);
}

// Mirror mode (TightenOptions::mirror_axis): the cage stays exactly symmetric across the plane
// where coordinate `axis` is 0. Every edit is followed by its mirror image (partner vertices,
// the partner edge), tested after the first one is made; a refused image undoes the first (moves
// and flips), or, for collapses, the image is tried first on a copy. Plane vertices move in the
// plane; an edit that is its own image (a plane vertex's move, a collapse along a plane edge or
// of a vertex into its partner, a flip of an edge that is its own image) is made once.
struct Mirror {
  int axis = -1;             // < 0: off
  std::vector<int> partner;  // per vertex: its mirror image (itself on the plane)
  bool on() const { return axis >= 0; }
  Vec3 image(Vec3 p) const {
    p[axis] = -p[axis];
    return p;
  }
  VH partner_of(VH v) const { return VH(partner[size_t(v.idx())]); }
  bool on_plane(const OMesh& m, VH v) const { return m.point(v)[axis] == 0.0; }
  // A collapse into a plane vertex or into v0's partner puts the merged vertex on the plane.
  bool pins(const OMesh& m, HH h) const {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    return on() && (on_plane(m, v1) || partner_of(v0) == v1);
  }
  // The collapse h with the merged vertex at x is one a symmetric cage can make: no plane vertex
  // into one off it, and a merged vertex on the plane when pinned, else on v1's side.
  bool collapse_ok(const OMesh& m, HH h, const Vec3& x) const {
    if (!on()) return true;
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    if (pins(m, h)) return x[axis] == 0.0;
    if (on_plane(m, v0)) return false;
    return (x[axis] > 0.0) == (m.point(v1)[axis] > 0.0) && x[axis] != 0.0;
  }
  // The collapse h needs its image made too (not its own image).
  bool needs_image(const OMesh& m, HH h) const {
    return on() && !(on_plane(m, m.from_vertex_handle(h)) || partner_of(m.from_vertex_handle(h)) == m.to_vertex_handle(h));
  }
  bool keeps_side(const OMesh& m, VH v, const Vec3& target) const {
    if (!on()) return true;
    const double c = m.point(v)[axis];
    return c == 0.0 ? target[axis] == 0.0 : (target[axis] > 0.0) == (c > 0.0) && target[axis] != 0.0;
  }
};

// Minus the gradient of the cage's volume with respect to v's position (sum of the areas times
// normals of its faces, over 2): the direction in which moving v removes the most volume.
Vec3 inward_direction(const OMesh& m, VH v) {
  Vec3 g = Vec3::Zero();
  for (auto f : m.vf_range(v)) {
    Vec3 c[3];
    corners(m, f, c);
    g += (c[1] - c[0]).cross(c[2] - c[0]);
  }
  const double len = g.norm();
  return len > 0.0 ? Vec3(-g / len) : Vec3::Zero();
}

// Moves v along `dir` as far as the editor allows, up to `reach`: the shortest step first (most
// vertices already rest on the model), then bisection between the longest step allowed and the
// shortest refused. Every tested position keeps `margin` more room. Returns whether v moved.
bool move_inward(OMesh& m, SafeCageEditor& editor, const Mirror& mirror, VH v, const Vec3& dir, double reach,
                 double margin) {
  const Vec3 p0 = pos(m, v);
  auto allowed = [&](double t) {
    return mirror.keeps_side(m, v, p0 + t * dir) && editor.allows(v, p0 + t * dir, HH(), (t + margin) / t);
  };
  double good = reach / 64.0, bad = reach;
  if (!allowed(good)) return false;
  if (allowed(bad)) good = bad;
  else
    for (int i = 0; i < 6; ++i) {
      const double t = 0.5 * (good + bad);
      (allowed(t) ? good : bad) = t;
    }
  const Vec3 target = p0 + good * dir;
  editor.before_change(v);
  m.set_point(v, {target.x(), target.y(), target.z()});
  editor.after_change(v);
  return true;
}

// A uniform grid of the model's vertices over their bounding box (cells in one array, points
// sorted by cell), for the points under a fan. Keeps at most `per_cell` points of each cell: a
// dense model's points say the same thing. At most 256 cells along an axis (larger cells then).
class PointGrid {
 public:
  PointGrid(const Points& p, double cell, int per_cell) {
    lo_ = p.colwise().minCoeff().transpose();
    const Vec3 extent = p.colwise().maxCoeff().transpose() - lo_;
    cell = std::max({cell, extent.maxCoeff() / 255.0, 1e-300});
    inv_ = 1.0 / cell;
    for (int k = 0; k < 3; ++k) dims_[k] = int(extent[k] * inv_) + 1;
    std::vector<int> count(size_t(dims_[0]) * dims_[1] * dims_[2] + 1, 0), cell_of(size_t(p.rows()));
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      const size_t c = index(clamped(p.row(i).transpose()));
      cell_of[size_t(i)] = int(c);
      if (count[c + 1] < per_cell) ++count[c + 1];
      else cell_of[size_t(i)] = -1;
    }
    for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    start_ = count;
    points_.resize(size_t(count.back()));
    for (Eigen::Index i = 0; i < p.rows(); ++i)
      if (cell_of[size_t(i)] >= 0) points_[size_t(count[size_t(cell_of[size_t(i)])]++)] = p.row(i).transpose();
  }

  // Calls visit(q) for every kept point q in the box [lo, hi].
  template <class Visit>
  void for_each_in(const Vec3& lo, const Vec3& hi, Visit visit) const {
    const Eigen::Vector3i a = clamped(lo), b = clamped(hi);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y) {
        const size_t row = index({a.x(), y, z});
        for (int i = start_[row]; i < start_[row + size_t(b.x() - a.x()) + 1]; ++i) {
          const Vec3& q = points_[size_t(i)];
          if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) visit(q);
        }
      }
  }

 private:
  Eigen::Vector3i clamped(const Vec3& q) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k) c[k] = int(std::clamp(std::floor((q[k] - lo_[k]) * inv_), 0.0, double(dims_[k] - 1)));
    return c;
  }
  size_t index(const Eigen::Vector3i& c) const { return (size_t(c.z()) * dims_[1] + c.y()) * dims_[0] + c.x(); }

  Vec3 lo_;
  double inv_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<int> start_;  // per cell (x fastest): where its points begin in points_
  std::vector<Vec3> points_;
};

using FanEdges = std::vector<std::array<Vec3, 2>>;  // faces (p, a, b) around a point p, as (a, b)

// Where p should go to remove the most volume with the fan's other corners fixed and the
// model's vertices kept behind its faces: a linear program over x in p's box of half-size
// `reach`. Each model vertex q under a face (p, a, b) (its projection inside the face, a
// little grown, and behind it) must stay behind (x, a, b) by `margin`: det(a - q, b - q, x - q)
// is linear in x. Returns p when the program has no solution.
Vec3 volume_optimal_position(const Vec3& p, const FanEdges& fan, double reach, double margin,
                             const PointGrid& points, std::vector<double>& rows, std::vector<double>& rhs) {
  rows.clear();
  rhs.clear();
  Vec3 gradient = Vec3::Zero();
  Vec3 lo = p - Vec3::Constant(reach), hi = p + Vec3::Constant(reach);
  struct Face {
    Vec3 a, b, n;
    double inv_len, area2;
  };
  Face faces[32];
  int n_faces = 0;
  if (fan.size() > 32) return p;  // a vertex this busy is left alone
  for (const auto& [a, b] : fan) {
    const Vec3 n = (a - p).cross(b - p);
    gradient += n;
    lo = lo.cwiseMin(a.cwiseMin(b)), hi = hi.cwiseMax(a.cwiseMax(b));
    const double area2 = n.squaredNorm();
    if (area2 > 0.0) faces[n_faces++] = {a, b, n, 1.0 / std::sqrt(area2), area2};
  }
  points.for_each_in(lo - Vec3::Constant(reach), hi + Vec3::Constant(reach), [&](const Vec3& q) {
    for (int f = 0; f < n_faces; ++f) {
      const Face& t = faces[f];
      const double depth = t.n.dot(p - q) * t.inv_len;  // > 0: q behind the face
      if (depth < 0.0 || depth > 2.0 * reach) continue;
      // Barycentric coordinates of q's projection, each at least -0.1.
      const Vec3 aq = t.a - q, bq = t.b - q, pq = p - q;
      const Vec3 row = aq.cross(bq);
      if (t.n.dot(row) < -0.1 * t.area2 || t.n.dot(bq.cross(pq)) < -0.1 * t.area2 ||
          t.n.dot(pq.cross(aq)) < -0.1 * t.area2)
        continue;
      const double len = row.norm();
      if (len == 0.0) continue;
      // q behind (x, a, b): row . (x - q) >= 0, with room: row . x >= row . q + margin |row|.
      for (int k = 0; k < 3; ++k) rows.push_back(row[k] / len);
      rhs.push_back(row.dot(q) / len + margin);
    }
  });
  // About p, for conditioning.
  for (size_t r = 0; r < rhs.size(); ++r) rhs[r] -= rows[3 * r] * p.x() + rows[3 * r + 1] * p.y() + rows[3 * r + 2] * p.z();
  double x[3];
  const Vec3 box_lo = Vec3::Constant(-reach), box_hi = Vec3::Constant(reach);
  if (!minimize_linear(3, rows, rhs, gradient.data(), box_lo.data(), box_hi.data(), x)) return p;
  return p + Vec3(x[0], x[1], x[2]);
}

FanEdges fan_edges(const OMesh& m, VH v) {
  FanEdges fan;
  for (auto h : m.voh_range(v))
    fan.push_back({pos(m, m.to_vertex_handle(h)), pos(m, m.to_vertex_handle(m.next_halfedge_handle(h)))});
  return fan;
}

// Where to put the vertex that collapsing h (v0 -> v1) leaves, and the volume the collapse adds.
struct Placement {
  bool feasible = false;
  Vec3 x = Vec3::Zero();
  double added_volume = 0.0;
};

// Progressive-hull placement: minimise the volume of the new faces around x subject to x lying
// on or outside the plane of every face around v0 and v1 (then the new surface stays outside
// the old one near the edge), within a box of the two stars grown by half its size. Volumes are
// taken relative to the edge's midpoint (the LP in coordinates about it: better conditioned).
// `pin_axis` >= 0: x on the plane where that coordinate is 0 (mirror mode).
Placement place_collapse(const OMesh& m, HH h, std::vector<double>& rows, std::vector<double>& rhs, int pin_axis = -1) {
  const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
  const Vec3 mid = 0.5 * (pos(m, v0) + pos(m, v1));
  rows.clear();
  rhs.clear();
  Vec3 gradient = Vec3::Zero(), lo = Vec3::Constant(1e300), hi = -lo;
  double old_volume = 0.0;
  for (const VH v : {v0, v1})
    for (auto f : m.vf_range(v)) {
      Vec3 c[3];
      corners(m, f, c);
      for (Vec3& p : c) p -= mid, lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]);
      const double len = n.norm();
      bool shared = false;  // a face around both endpoints: counted once, vanishes
      for (auto g : m.vf_range(v == v0 ? v1 : v0)) shared |= g == f;
      if (!(v == v1 && shared)) old_volume += c[0].dot(c[1].cross(c[2])) / 6.0;
      if (len > 0.0) {
        for (int k = 0; k < 3; ++k) rows.push_back(n[k] / len);
        rhs.push_back(n.dot(c[0]) / len);
      }
      if (shared) continue;
      // The face (v, a, b) becomes (x, a, b): volume x . (a x b) / 6 about the midpoint.
      Vec3 a, b;
      for (auto hh : m.fh_range(f))
        if (m.from_vertex_handle(hh) == v) {
          a = pos(m, m.to_vertex_handle(hh)) - mid;
          b = pos(m, m.to_vertex_handle(m.next_halfedge_handle(hh))) - mid;
        }
      gradient += a.cross(b) / 6.0;
    }
  const Vec3 grow = 0.5 * (hi - lo);
  lo -= grow, hi += grow;
  if (pin_axis >= 0) lo[pin_axis] = hi[pin_axis] = -mid[pin_axis];
  Placement p;
  double x[3];
  p.feasible = minimize_linear(3, rows, rhs, gradient.data(), lo.data(), hi.data(), x);
  if (!p.feasible) return p;
  p.x = mid + Vec3(x[0], x[1], x[2]);
  if (pin_axis >= 0) p.x[pin_axis] = 0.0;
  p.added_volume = gradient.dot(p.x - mid) - old_volume;
  return p;
}

// Moves v towards `goal`, as far along the segment as the editor allows: the whole way, or the
// farthest of its halvings down to a sixteenth, or not at all. The shortest step is tested first:
// where it is refused (a vertex resting on the model, the common case late on) the longer ones
// almost always are too, so such a vertex costs one test. Returns whether v moved.
bool move_toward(OMesh& m, SafeCageEditor& editor, const Mirror& mirror, VH v, const Vec3& goal, double margin) {
  const Vec3 p0 = pos(m, v);
  const double len = (goal - p0).norm();
  if (!(len > 1e-3 * margin)) return false;
  auto allowed = [&](double t) {
    const Vec3 target = p0 + t * (goal - p0);
    return mirror.keeps_side(m, v, target) && editor.allows(v, target, HH(), (t * len + margin) / (t * len));
  };
  constexpr double kShortest = 1.0 / 16;
  if (!allowed(kShortest)) return false;
  double t = 1.0;
  while (t > kShortest && !allowed(t)) t *= 0.5;
  const Vec3 target = p0 + t * (goal - p0);
  editor.before_change(v);
  m.set_point(v, {target.x(), target.y(), target.z()});
  editor.after_change(v);
  return true;
}

// Signed volume the flip of e adds: the tetrahedron (a, b, c, d) of its two faces.
double flip_added_volume(const OMesh& m, OMesh::EdgeHandle e) {
  const HH h = m.halfedge_handle(e, 0), o = m.halfedge_handle(e, 1);
  const Vec3 a = pos(m, m.from_vertex_handle(h)), b = pos(m, m.to_vertex_handle(h));
  const Vec3 c = pos(m, m.to_vertex_handle(m.next_halfedge_handle(h)));
  const Vec3 d = pos(m, m.to_vertex_handle(m.next_halfedge_handle(o)));
  // Old faces (a, b, c), (b, a, d); new (a, d, c), (d, b, c). About a, only (d, b, c) counts.
  return (d - a).dot((b - a).cross(c - a)) / 6.0;
}


// Adds the time from construction to destruction to a counter (milliseconds).
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total) {}
  ~Stopwatch() { total_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

double mean_edge_length(const OMesh& m) {
  double sum = 0.0;
  size_t edges = 0;
  for (auto e : m.edges()) sum += m.calc_edge_length(e), ++edges;
  return sum / double(std::max<size_t>(1, edges));
}

// v to its volume-optimal position, or as far towards it as allowed, or else along its inward
// direction. Returns whether v moved.
bool relocate_one(OMesh& m, SafeCageEditor& editor, const Mirror& mirror, VH v, const PointGrid& grid, double margin,
                  std::vector<double>& rows, std::vector<double>& rhs) {
  double reach = 0.0;
  int n = 0;
  for (auto u : m.vv_range(v)) reach += (pos(m, u) - pos(m, v)).norm(), ++n;
  reach = n > 0 ? 0.5 * reach / n : 0.0;
  if (!(reach > 0.0)) return false;
  Vec3 goal = volume_optimal_position(pos(m, v), fan_edges(m, v), reach, margin, grid, rows, rhs);
  Vec3 dir = inward_direction(m, v);
  if (mirror.on() && mirror.on_plane(m, v)) {  // within the plane (goal and dir projected)
    goal[mirror.axis] = 0.0;
    dir[mirror.axis] = 0.0;
    dir = dir.squaredNorm() > 0.0 ? Vec3(dir.normalized()) : Vec3::Zero();
  }
  // The volume is linear in v's position: a move removes volume when it has a part along dir
  // (v itself may break the linearised constraints, so the optimum may lie uphill).
  return ((goal - pos(m, v)).dot(dir) > 0.0 && move_toward(m, editor, mirror, v, goal, margin)) ||
         (dir.squaredNorm() > 0.0 && move_inward(m, editor, mirror, v, dir, reach, margin));
}

// relocate_one, and in mirror mode the partner to v's image (or, refused, neither moves).
bool relocate(OMesh& m, SafeCageEditor& editor, const Mirror& mirror, VH v, const PointGrid& grid, double margin,
              std::vector<double>& rows, std::vector<double>& rhs) {
  const Vec3 p0 = pos(m, v);
  if (!relocate_one(m, editor, mirror, v, grid, margin, rows, rhs)) return false;
  if (!mirror.on() || mirror.partner_of(v) == v) return true;
  const VH w = mirror.partner_of(v);
  const Vec3 target = mirror.image(pos(m, v));
  auto set = [&](VH u, const Vec3& p) {
    editor.before_change(u);
    m.set_point(u, {p.x(), p.y(), p.z()});
    editor.after_change(u);
  };
  if (editor.allows(w, target, HH())) {
    set(w, target);
    return true;
  }
  set(v, p0);  // the image refused: v goes back
  return false;
}

// Collapses, least added volume first, until the cage has `target` vertices or no collapse is
// allowed; each merged vertex is then relocated (see relocate). A collapse changes the
// placements of the ring's other edges too: their queue entries keep the older cost, and a
// placement is computed anew when an edge comes up.
void collapse_to(OMesh& m, SafeCageEditor& editor, Mirror& mirror, Eigen::Index& vertices, Eigen::Index target,
                 double volume_step, const TightenOptions& opt, TightenStats& s, const Points& model_vertices) {
  const Stopwatch clock(s.collapse_ms);
  std::vector<double> rows, rhs;
  Vec3 placed;
  // The model's vertices for relocating merged vertices, gridded as for the edges at the target
  // count (edge lengths grow with the square root of the vertex ratio).
  const double target_edge = mean_edge_length(m) * std::sqrt(double(vertices) / double(std::max<Eigen::Index>(target, 4)));
  const PointGrid grid(model_vertices, 0.5 * target_edge, 16);
  auto placement = [&](HH h) { return place_collapse(m, h, rows, rhs, mirror.pins(m, h) ? mirror.axis : -1); };
  // The image of an accepted collapse, tested on a copy with the collapse made (collapses
  // cannot be undone), made right after it.
  struct Image {
    bool pending = false;
    int v0 = -1, v1 = -1;
    Vec3 x;
  } image;
  auto image_allowed = [&](HH h, const Vec3& x) {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    const VH w0 = mirror.partner_of(v0), w1 = mirror.partner_of(v1);
    OMesh trial = m;
    trial.collapse(h);
    trial.set_point(v1, {x.x(), x.y(), x.z()});
    const HH g = trial.find_halfedge(w0, w1);
    if (!g.is_valid() || !topology_allows(trial, g)) return false;
    SafeCageEditor trial_editor(trial, editor.model(), editor.min_area2());
    trial_editor.min_angle_sine = editor.min_angle_sine;
    if (!trial_editor.allows_collapse_to(g, mirror.image(x))) return false;
    image = {true, w0.idx(), w1.idx(), mirror.image(x)};
    return true;
  };
  s.collapses += queue_collapse(
      m, std::numeric_limits<double>::max(), volume_step,
      [&](HH h) {
        const Placement p = placement(h);
        return p.feasible ? p.added_volume : std::numeric_limits<double>::infinity();
      },
      [&](HH h) {
        if (opt.keep_going && !opt.keep_going()) throw Cancelled();
        if (vertices <= target || !topology_allows(m, h)) return false;
        Placement p = placement(h);
        if (!p.feasible || !mirror.collapse_ok(m, h, p.x) || !editor.allows_collapse_to(h, p.x)) {
          // Pinned to the plane, the program's point is often refused where v1's own is not.
          if (!mirror.pins(m, h)) return false;
          p.feasible = true;
          p.x = pos(m, m.to_vertex_handle(h));
          if (!mirror.collapse_ok(m, h, p.x) || !editor.allows_collapse_to(h, p.x)) return false;
        }
        image.pending = false;
        if (mirror.needs_image(m, h) && !image_allowed(h, p.x)) return false;
        placed = p.x;
        return true;
      },
      [&](VH v0, VH) { editor.before_change(v0); },
      [&](VH v0, VH v1) {
        m.set_point(v1, {placed.x(), placed.y(), placed.z()});
        editor.after_change(v1);
        --vertices;
        if (mirror.on() && mirror.partner_of(v1) == v0) mirror.partner[size_t(v1.idx())] = v1.idx();  // onto the plane
        if (image.pending) {
          image.pending = false;
          const VH w0(image.v0), w1(image.v1);
          editor.before_change(w0);
          m.collapse(m.find_halfedge(w0, w1));
          m.set_point(w1, {image.x.x(), image.x.y(), image.x.z()});
          editor.after_change(w1);
          --vertices;
          if (relocate(m, editor, mirror, w1, grid, opt.margin, rows, rhs)) ++s.moves;
        }
        if (relocate(m, editor, mirror, v1, grid, opt.margin, rows, rhs)) ++s.moves;
      });
}

// Up to `sweeps` rounds: every vertex to its volume-optimal position (or as far towards it as
// allowed, or else along its inward direction), then every flip that removes volume. A vertex
// is tried again only if it or a neighbour changed in the last round.
void sweep(OMesh& m, SafeCageEditor& editor, const Mirror& mirror, const Points& model_vertices, int sweeps,
           double volume_step, const TightenOptions& opt, TightenStats& s) {
  const Stopwatch clock(s.sweep_ms);
  // Up to 16 model vertices per cell of half an edge (about one per quarter edge on a surface):
  // a dense model's vertices say the same thing, and the exact tests see every triangle.
  const PointGrid grid(model_vertices, 0.5 * mean_edge_length(m), 16);
  std::vector<double> rows, rhs;
  std::vector<uint8_t> active(m.n_vertices(), 1), next(m.n_vertices(), 0);
  auto touch = [&](VH v) {
    next[size_t(v.idx())] = 1;
    for (auto u : m.vv_range(v)) next[size_t(u.idx())] = 1;
  };
  for (int round = 0; round < sweeps; ++round) {
    int changed = 0;
    std::fill(next.begin(), next.end(), 0);
    for (auto v : m.vertices()) {
      if (!active[size_t(v.idx())]) continue;
      if (opt.keep_going && !opt.keep_going()) throw Cancelled();
      if (relocate(m, editor, mirror, v, grid, opt.margin, rows, rhs)) ++s.moves, ++changed, touch(v);
    }
    for (auto e : m.edges()) {
      if (!(flip_added_volume(m, e) < -volume_step) || !editor.allows_flip(e)) continue;
      const VH a = m.from_vertex_handle(m.halfedge_handle(e, 0)), b = m.to_vertex_handle(m.halfedge_handle(e, 0));
      // The partner edge too, unless e is its own image (then so is the new one); refused, e
      // flips back.
      const bool own_image = !mirror.on() || (mirror.partner_of(a) == a && mirror.partner_of(b) == b) ||
                             (mirror.partner_of(a) == b && mirror.partner_of(b) == a);
      if (!own_image) {  // the two flips commute only when the image edge is no side of e's faces
        const VH c = m.to_vertex_handle(m.next_halfedge_handle(m.halfedge_handle(e, 0)));
        const VH d = m.to_vertex_handle(m.next_halfedge_handle(m.halfedge_handle(e, 1)));
        const VH pa = mirror.partner_of(a), pb = mirror.partner_of(b);
        bool shared = false;
        for (const auto& [x, y] : {std::pair{a, c}, std::pair{c, b}, std::pair{b, d}, std::pair{d, a}})
          shared |= (pa == x && pb == y) || (pa == y && pb == x);
        if (shared) continue;
      }
      editor.flip(e);
      if (!own_image) {
        const HH g = m.find_halfedge(mirror.partner_of(a), mirror.partner_of(b));
        if (g.is_valid() && editor.allows_flip(m.edge_handle(g))) {
          editor.flip(m.edge_handle(g));
        } else {
          editor.flip(e);
          continue;
        }
      }
      ++s.flips, ++changed;
      touch(m.from_vertex_handle(m.halfedge_handle(e, 0))), touch(m.to_vertex_handle(m.halfedge_handle(e, 0)));
    }
    if (changed == 0) break;
    active.swap(next);
  }
}

}  // namespace

Mesh tighten_cage(const Mesh& start, const Points& model_vertices, const ModelClearance& model,
                  const TightenOptions& opt, TightenStats* stats) {
  // A start with fewer vertices than twice the budget is subdivided (the same surface) until it
  // has more: the stages below need vertices to take away (a budget above the start's count is
  // used, not left).
  Mesh cage = start;
  while (opt.max_vertices > 0 && cage.V.rows() < 2 * Eigen::Index(opt.max_vertices)) cage = subdivide_midpoints(cage);
  OMesh m = to_openmesh(cage);
  const double diag = bounding_diagonal(cage.V);
  const double volume_step = 1e-12 * diag * diag * diag;  // volumes below this are ties
  SafeCageEditor editor(m, model, std::pow(1e-10 * diag * diag, 2));
  editor.min_angle_sine = std::sin(opt.min_angle_degrees * M_PI / 180.0);
  Mirror mirror{opt.mirror_axis, {}};
  if (mirror.on()) {  // m's vertices are cage's, in order
    const std::optional<MirroredCage> pairing = exact_mirror_pairing(cage, mirror.axis);
    if (!pairing) throw Error("mirror-mode tightening needs an exactly symmetric start");
    mirror.partner.assign(size_t(cage.V.rows()), -1);
    for (const auto& [i, j] : pairing->pairs) mirror.partner[size_t(i)] = j, mirror.partner[size_t(j)] = i;
    for (const int k : pairing->on_plane) mirror.partner[size_t(k)] = k;
  }
  TightenStats s;
  Eigen::Index vertices = cage.V.rows();
  const Eigen::Index target = opt.max_vertices;
  // Through twice and 1.4 times the budget first, tightened there: the later collapses then
  // start from a surface that rests on the model rather than at the start cage's distance.
  for (const double factor : {2.0, 1.4}) {
    const Eigen::Index step_target = Eigen::Index(factor * double(target));
    if (target == 0 || vertices <= step_target) continue;
    collapse_to(m, editor, mirror, vertices, step_target, volume_step, opt, s, model_vertices);
    sweep(m, editor, mirror, model_vertices, 2, volume_step, opt, s);
  }
  if (target > 0) collapse_to(m, editor, mirror, vertices, target, volume_step, opt, s, model_vertices);
  sweep(m, editor, mirror, model_vertices, opt.sweeps, volume_step, opt, s);
  s.refused = editor.refused;
  if (stats) *stats = s;
  return from_openmesh(m);
}

Mesh snap_to_plane(const Mesh& cage, const ModelClearance& model, int axis, double reach_edges) {
  OMesh m = to_openmesh(cage);
  const double reach = reach_edges * mean_edge_length(m);
  const double diag = bounding_diagonal(cage.V);
  SafeCageEditor editor(m, model, std::pow(1e-10 * diag * diag, 2));
  std::vector<std::pair<double, int>> near;  // nearest first
  for (auto v : m.vertices())
    if (std::abs(m.point(v)[axis]) < reach) near.push_back({std::abs(m.point(v)[axis]), v.idx()});
  std::sort(near.begin(), near.end());
  for (const auto& [d, i] : near) {
    const VH v(i);
    Vec3 target = pos(m, v);
    target[axis] = 0.0;
    // Only a vertex with neighbours strictly on both sides (the cut then passes through it), and
    // no face wholly in the plane.
    bool below = false, above = false, flat = false;
    for (auto u : m.vv_range(v)) below |= m.point(u)[axis] < 0.0, above |= m.point(u)[axis] > 0.0;
    for (auto f : m.vf_range(v)) {
      int on = 0;
      for (auto u : m.fv_range(f)) on += u != v && m.point(u)[axis] == 0.0;
      flat |= on == 2;
    }
    if (d == 0.0 || !below || !above || flat || !editor.allows(v, target, HH())) continue;
    editor.before_change(v);
    m.set_point(v, {target.x(), target.y(), target.z()});
    editor.after_change(v);
  }
  return from_openmesh(m);
}

}  // namespace cagekit
