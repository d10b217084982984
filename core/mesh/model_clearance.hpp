// Exact queries of "does this region meet the model?", used to keep refinement enclosing.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// A uniform grid over the model's triangles (and, for a point cloud, its points). Queries use
// exact predicates (CGAL Epick), closed sets: touching counts as meeting; a floating-point
// separating-axis filter with a wide relative error margin only skips exact tests whose answer
// is certain. Queries are const and may run concurrently.
class ModelClearance {
 public:
  // `cell_size`: the grid's cell edge; 0 chooses about four mean triangle edges (for queries of
  // a dense model by regions of a few cells); a coarse mesh queried by small triangles wants
  // smaller cells. Kept within 2^22 cells.
  explicit ModelClearance(const Mesh& model, double cell_size = 0.0);
  ~ModelClearance();
  ModelClearance(const ModelClearance&) = delete;
  ModelClearance& operator=(const ModelClearance&) = delete;

  // True when the convex hull of a, b, c, d (a solid tetrahedron, or a flat or degenerate one)
  // meets no model triangle and holds no model point.
  bool hull_is_clear(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) const;
  // True when the closed triangle a, b, c (or, degenerate, its segment or point) meets no model
  // triangle and holds no model point.
  bool triangle_is_clear(const Vec3& a, const Vec3& b, const Vec3& c) const;

  // True when every hull (p, q, a_i, b_i) is clear, as hull_is_clear for each i: the region a
  // fan of faces (p, a_i, b_i) sweeps when p moves to q. `witness`, if given, names a model
  // triangle (an opaque id, kNoWitness for none) tested first against every hull; a refusal by
  // a triangle stores its id there. Neighbouring queries are refused by the same triangle most
  // of the time, so a refusal usually costs one test per hull instead of a search.
  static constexpr uint32_t kNoWitness = 0xffffffffu;
  bool fan_is_clear(const Vec3& p, const Vec3& q, const std::vector<std::array<Vec3, 2>>& fan,
                    uint32_t* witness = nullptr) const;

 private:
  struct Impl;
  // hull_is_clear; when a solid hull is refused by a triangle, its id goes to *hit (if given).
  static bool hull_clear(const Impl& m, const Vec3* q, uint32_t* hit);
  std::unique_ptr<Impl> impl_;
};

// Closed triangles (a, b, c) and (d, e, f) share a point, by exact predicates. Degenerate
// triangles are handled as segments or points.
bool triangles_intersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                         const Vec3& e, const Vec3& f);
// Closed segment (a, b) meets closed triangle (c, d, e).
bool segment_meets_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                            const Vec3& e);
// Orientation of d relative to the plane through a, b, c: +1, -1, or 0 when coplanar (exact).
int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace cagekit
