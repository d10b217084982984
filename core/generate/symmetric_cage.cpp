#include "core/generate/symmetric_cage.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>

#include "core/mesh/from_surface_mesh.hpp"

namespace cagekit {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

// Coordinate `axis` negated, faces reversed (still outward).
Mesh mirrored(const Mesh& m, int axis) {
  Mesh out = m;
  out.V.col(axis) = -m.V.col(axis);
  out.F.col(1) = m.F.col(2);
  out.F.col(2) = m.F.col(1);
  return out;
}

// An open half on the positive side, its border on the plane, and its image stitched to it.
std::optional<MirroredCage> stitched_with_image(const Mesh& half, int axis) {
  if (half.F.rows() == 0) return std::nullopt;
  // The border: directed edges without their opposite. All of it must lie on the plane.
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < half.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++directed[{half.F(f, k), half.F(f, (k + 1) % 3)}];
  std::vector<char> on_plane(size_t(half.V.rows()), 0);
  for (const auto& [edge, count] : directed) {
    if (count != 1) return std::nullopt;  // a doubled edge: not a manifold half
    if (directed.count({edge.second, edge.first})) continue;
    for (const int v : {edge.first, edge.second}) {
      if (half.V(v, axis) != 0.0) return std::nullopt;
      on_plane[size_t(v)] = 1;
    }
  }
  std::vector<char> used(size_t(half.V.rows()), 0);
  for (Eigen::Index f = 0; f < half.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[size_t(half.F(f, k))] = 1;
  for (Eigen::Index v = 0; v < half.V.rows(); ++v)
    if (used[size_t(v)] && (half.V(v, axis) < 0.0 || (half.V(v, axis) == 0.0 && !on_plane[size_t(v)])))
      return std::nullopt;

  // The half's vertices (those its faces use), then the images of those off the plane; the
  // plane's are shared.
  MirroredCage out;
  std::vector<int> index(size_t(half.V.rows()), -1), image(size_t(half.V.rows()), -1);
  int count = 0;
  for (Eigen::Index v = 0; v < half.V.rows(); ++v)
    if (used[size_t(v)]) index[size_t(v)] = count++;
  for (Eigen::Index v = 0; v < half.V.rows(); ++v) {
    if (!used[size_t(v)]) continue;
    if (on_plane[size_t(v)]) {
      image[size_t(v)] = index[size_t(v)];
      out.on_plane.push_back(index[size_t(v)]);
    } else {
      image[size_t(v)] = count;
      out.pairs.push_back({index[size_t(v)], count});
      ++count;
    }
  }
  out.cage.V.resize(count, 3);
  for (Eigen::Index v = 0; v < half.V.rows(); ++v) {
    if (!used[size_t(v)]) continue;
    out.cage.V.row(index[size_t(v)]) = half.V.row(v);
    if (!on_plane[size_t(v)]) {
      out.cage.V.row(image[size_t(v)]) = half.V.row(v);
      out.cage.V(image[size_t(v)], axis) = -half.V(v, axis);
    }
  }
  out.cage.F.resize(2 * half.F.rows(), 3);
  for (Eigen::Index f = 0; f < half.F.rows(); ++f) {
    out.cage.F.row(f) << index[size_t(half.F(f, 0))], index[size_t(half.F(f, 1))], index[size_t(half.F(f, 2))];
    out.cage.F.row(half.F.rows() + f) << image[size_t(half.F(f, 0))], image[size_t(half.F(f, 2))],
        image[size_t(half.F(f, 1))];
  }
  return out;
}

}  // namespace

OrientedBox mirror_plane_frame(const MirrorPlane& plane) {
  OrientedBox frame;
  frame.center = plane.point;
  const Vec3 n = plane.normal.normalized();
  // The world axis least aligned with n gives the second axis.
  Vec3 helper = Vec3::Zero();
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) < std::abs(n[least])) least = k;
  helper[least] = 1.0;
  const Vec3 u = (helper - helper.dot(n) * n).normalized();
  frame.axes.col(0) = n;
  frame.axes.col(1) = u;
  frame.axes.col(2) = n.cross(u);
  return frame;
}

Mesh with_mirror_image(const Mesh& model) {
  const Mesh image = mirrored(model, 0);
  Mesh both;
  both.V.resize(2 * model.V.rows(), 3);
  both.V << model.V, image.V;
  both.F.resize(2 * model.F.rows(), 3);
  both.F << model.F, (image.F.array() + int(model.V.rows())).matrix();
  return both;
}

std::optional<MirroredCage> mirrored_half(const Mesh& cage, int side, int axis) {
  if (side < 0) return mirrored_half(mirrored(cage, axis), +1, axis);  // the other half, brought over
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  for (Eigen::Index i = 0; i < cage.V.rows(); ++i) vi.push_back(sm.add_vertex({cage.V(i, 0), cage.V(i, 1), cage.V(i, 2)}));
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f)
    if (sm.add_face(vi[cage.F(f, 0)], vi[cage.F(f, 1)], vi[cage.F(f, 2)]) == SurfaceMesh::null_face()) return std::nullopt;
  try {
    // Keeps the negative side of the plane with normal -e_axis: the positive side of the
    // coordinate. The cut's new points have that coordinate 0 before rounding, so they round to
    // 0 (stitched_with_image checks).
    double n[3] = {0, 0, 0};
    n[axis] = -1.0;
    CGAL::Polygon_mesh_processing::clip(sm, K::Plane_3(n[0], n[1], n[2], 0));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  sm.collect_garbage();
  // In an order of its own: clip's output order is not the same from run to run, and what
  // tightening makes of a mesh depends on its order.
  Mesh half = from_surface_mesh(sm);
  sort_canonically(half);
  return stitched_with_image(half, axis);
}

std::optional<MirroredCage> exact_mirror_pairing(const Mesh& cage, int axis) {
  using Key = std::array<double, 3>;
  std::map<Key, int> at;
  for (Eigen::Index v = 0; v < cage.V.rows(); ++v)
    if (!at.emplace(Key{cage.V(v, 0), cage.V(v, 1), cage.V(v, 2)}, int(v)).second) return std::nullopt;
  MirroredCage out;
  out.cage = cage;
  std::vector<int> image(size_t(cage.V.rows()));
  for (Eigen::Index v = 0; v < cage.V.rows(); ++v) {
    Key k{cage.V(v, 0), cage.V(v, 1), cage.V(v, 2)};
    k[size_t(axis)] = -k[size_t(axis)];
    const auto it = at.find(k);
    if (it == at.end()) return std::nullopt;
    image[size_t(v)] = it->second;
    if (it->second == int(v)) out.on_plane.push_back(int(v));
    else if (it->second > int(v)) out.pairs.push_back({int(v), it->second});
  }
  // Faces map to faces (reversed: mirroring turns orientation over).
  std::map<std::array<int, 3>, int> faces;
  auto key = [](int a, int b, int c) {  // rotated to start at the smallest index
    if (b < a && b < c) return std::array<int, 3>{b, c, a};
    if (c < a && c < b) return std::array<int, 3>{c, a, b};
    return std::array<int, 3>{a, b, c};
  };
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) faces[key(cage.F(f, 0), cage.F(f, 1), cage.F(f, 2))] = int(f);
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f)
    if (!faces.count(key(image[size_t(cage.F(f, 0))], image[size_t(cage.F(f, 2))], image[size_t(cage.F(f, 1))])))
      return std::nullopt;
  return out;
}

}  // namespace cagekit
