#include "core/generate/convex_hull_cage.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include "core/mesh/from_surface_mesh.hpp"

namespace cagekit {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// The hull with each flat facet (edge-adjacent faces on one plane, by exact predicates) fanned
// from one of its vertices, chosen from the positions alone. convex_hull_3 triangulates flat
// facets in an order that follows memory addresses: the same points gave different faces from
// call to call. A facet's boundary vertices are hull vertices, so strictly convex and a fan is
// valid; a facet whose fan would hold a degenerate triangle keeps its faces.
Mesh fan_flat_facets(const Mesh& hull) {
  const int nf = int(hull.F.rows());
  auto point = [&](int v) { return K::Point_3(hull.V(v, 0), hull.V(v, 1), hull.V(v, 2)); };
  std::map<std::pair<int, int>, int> face_of;  // directed edge -> its face
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) face_of[{hull.F(f, k), hull.F(f, (k + 1) % 3)}] = f;
  std::vector<int> group(static_cast<size_t>(nf), 0);
  std::iota(group.begin(), group.end(), 0);
  auto root = [&](int f) {
    while (group[size_t(f)] != f) f = group[size_t(f)] = group[size_t(group[size_t(f)])];
    return f;
  };
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto it = face_of.find({hull.F(f, (k + 1) % 3), hull.F(f, k)});
      if (it == face_of.end()) continue;
      const int g = it->second;
      int apex = 0;  // g's corner off the shared edge
      for (int j = 0; j < 3; ++j)
        if (hull.F(g, j) != hull.F(f, k) && hull.F(g, j) != hull.F(f, (k + 1) % 3)) apex = hull.F(g, j);
      if (CGAL::orientation(point(hull.F(f, 0)), point(hull.F(f, 1)), point(hull.F(f, 2)), point(apex)) == CGAL::COPLANAR)
        group[size_t(root(f))] = root(g);
    }
  std::map<int, std::vector<int>> facets;  // root -> faces
  for (int f = 0; f < nf; ++f) facets[root(f)].push_back(f);
  std::vector<std::array<int, 3>> faces;
  for (const auto& facet : facets) {
    const int r = facet.first;
    const std::vector<int>& members = facet.second;  // not a structured binding: keep() captures it
    auto keep = [&] {
      for (int f : members) faces.push_back({hull.F(f, 0), hull.F(f, 1), hull.F(f, 2)});
    };
    if (members.size() == 1) {
      keep();
      continue;
    }
    std::map<int, int> next;  // the boundary: directed edges whose other side is another facet
    for (int f : members)
      for (int k = 0; k < 3; ++k) {
        const int a = hull.F(f, k), b = hull.F(f, (k + 1) % 3);
        const auto it = face_of.find({b, a});
        if (it == face_of.end() || root(it->second) != r) next[a] = b;
      }
    std::vector<int> ring = {next.begin()->first};  // the smallest vertex first
    while (ring.size() <= next.size()) {
      const auto it = next.find(ring.back());
      if (it == next.end() || it->second == ring.front()) break;
      ring.push_back(it->second);
    }
    // One boundary cycle through every vertex (no vertex inside the facet: n - 2 triangles).
    if (ring.size() != next.size() || ring.size() != members.size() + 2) {
      keep();
      continue;
    }
    // The apex whose fan's worst triangle is the best (the first such from the smallest vertex):
    // next to a nearly straight boundary angle a fan has a sliver, which the snap to the grid
    // can fold over.
    const size_t n = ring.size();
    auto quality = [&](int a, int b, int c) {  // area over the longest edge squared
      const Vec3 p = vertex(hull, a), q = vertex(hull, b), r = vertex(hull, c);
      const double longest = std::max({(q - p).squaredNorm(), (r - q).squaredNorm(), (p - r).squaredNorm()});
      return 0.5 * (q - p).cross(r - p).norm() / longest;
    };
    size_t apex = 0;
    double best = -1.0;
    for (size_t j = 0; j < n; ++j) {
      double worst = HUGE_VAL;
      for (size_t i = 1; i + 1 < n; ++i) worst = std::min(worst, quality(ring[j], ring[(j + i) % n], ring[(j + i + 1) % n]));
      if (worst > best) best = worst, apex = j;
    }
    bool fan = true;
    for (size_t i = 1; fan && i + 1 < n; ++i)
      fan = !CGAL::collinear(point(ring[apex]), point(ring[(apex + i) % n]), point(ring[(apex + i + 1) % n]));
    if (!fan) {
      keep();
      continue;
    }
    for (size_t i = 1; i + 1 < n; ++i) faces.push_back({ring[apex], ring[(apex + i) % n], ring[(apex + i + 1) % n]});
  }
  Mesh out;
  out.V = hull.V;
  out.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) out.F.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
  sort_canonically(out);
  return out;
}

}  // namespace

Mesh inflated_convex_hull(const Mesh& model, double growth) {
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  // The points snapped to multiples of 2^-24 of the model's size (a power of two): a rotated or
  // moved copy, the same in the box frame but for rounding, gets the same points and so the same
  // hull, where rounding decided which near-coplanar points (flat faces) are hull vertices and
  // how a flat face is triangulated. The growth (about a voxel) dwarfs the snap (6e-8 of the size).
  const double size = (model.V.colwise().maxCoeff() - model.V.colwise().minCoeff()).maxCoeff();
  const double step = size > 0.0 ? std::ldexp(1.0, std::ilogb(size) - 24) : 1.0;
  auto snap = [step](double x) { return std::round(x / step) * step; };
  std::vector<K::Point_3> points;
  points.reserve(size_t(model.V.rows()));
  for (Eigen::Index i = 0; i < model.V.rows(); ++i)
    points.emplace_back(snap(model.V(i, 0)), snap(model.V(i, 1)), snap(model.V(i, 2)));
  SurfaceMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  if (hull.number_of_faces() < 4) throw Error("the model's vertices span no volume: no convex hull");
  Mesh m = from_surface_mesh(hull);
  sort_canonically(m);  // the hull's order depends on memory addresses
  m = fan_flat_facets(m);
  const Eigen::RowVector3d centre = m.V.colwise().mean();
  m.V = ((m.V.rowwise() - centre) * (1.0 + growth)).rowwise() + centre;
  return m;
}

}  // namespace cagekit
