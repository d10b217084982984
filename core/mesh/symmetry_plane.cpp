#include "core/mesh/symmetry_plane.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace cagekit {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Iterator>>>;

K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
Vec3 vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

struct Measure {
  double mean = 0.0, max = 0.0;
};

Measure measure(const Tree& tree, const std::vector<Vec3>& samples, const MirrorPlane& plane, double diag) {
  Measure m;
  for (const Vec3& p : samples) {
    const double d = std::sqrt(tree.squared_distance(point(plane.reflect(p))));
    m.mean += d;
    m.max = std::max(m.max, d);
  }
  m.mean /= double(std::max<size_t>(1, samples.size())) * diag;
  m.max /= diag;
  return m;
}

// One ICP-like step: each sample and the model's point nearest its mirror image, reflected back,
// are mirror partners; the plane bisecting them (normal: their mean difference's direction,
// point: their mean midpoint).
MirrorPlane refined(const Tree& tree, const std::vector<Vec3>& samples, const MirrorPlane& plane) {
  Vec3 normal = Vec3::Zero(), mid = Vec3::Zero();
  int n = 0;
  for (const Vec3& p : samples) {
    const Vec3 partner = vec(tree.closest_point(point(plane.reflect(p))));
    Vec3 d = p - partner;
    if (d.norm() < 1e-12) continue;
    if (d.dot(plane.normal) < 0) d = -d;
    normal += d;
    mid += 0.5 * (p + partner);
    ++n;
  }
  if (n == 0 || normal.norm() == 0.0) return plane;
  MirrorPlane out;
  out.normal = normal.normalized();
  out.point = mid / n;
  return out;
}

// The model's triangles in an AABB tree, and up to `samples` of its vertices (evenly strided).
struct SymmetryProbe {
  std::vector<Triangle> triangles;
  Tree tree;
  std::vector<Vec3> sample;
  double diag = 1.0;

  SymmetryProbe(const Mesh& model, int samples) {
    if (model.F.rows() == 0) throw Error("symmetry needs a model with faces");
    triangles.reserve(size_t(model.F.rows()));
    for (Eigen::Index f = 0; f < model.F.rows(); ++f)
      triangles.emplace_back(point(model.V.row(model.F(f, 0)).transpose()),
                             point(model.V.row(model.F(f, 1)).transpose()),
                             point(model.V.row(model.F(f, 2)).transpose()));
    tree.insert(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    diag = std::max(bounding_diagonal(model.V), 1e-300);
    const Eigen::Index stride = std::max<Eigen::Index>(1, model.V.rows() / std::max(1, samples));
    for (Eigen::Index i = 0; i < model.V.rows(); i += stride) sample.push_back(model.V.row(i).transpose());
  }
  Measure measured(const MirrorPlane& plane) const { return measure(tree, sample, plane, diag); }
  // ICP steps while the mean improves, at most `steps`.
  void refine(MirrorPlane& plane, Measure& m, int steps) const {
    for (int step = 0; step < steps; ++step) {
      const MirrorPlane next = refined(tree, sample, plane);
      const Measure mn = measured(next);
      if (!(mn.mean < m.mean)) break;
      plane = next, m = mn;
    }
  }
};

SymmetryPlane result(const MirrorPlane& plane, const Measure& m) {
  SymmetryPlane out;
  out.plane = plane;
  out.mean = m.mean, out.max = m.max;
  out.symmetric = m.mean < kSymmetricMean;
  return out;
}

}  // namespace

SymmetryPlane find_symmetry_plane(const Mesh& model, int samples) {
  const SymmetryProbe probe(model, samples);
  // PCA of the vertices: the candidates' normals, through the centroid.
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : probe.sample) centroid += p;
  centroid /= double(probe.sample.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : probe.sample) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  // Each candidate refined a little, the best of them to the end: a symmetric model's plane is
  // clear-cut after a step or two, the others' stay far off.
  MirrorPlane best;
  Measure best_m{INFINITY, INFINITY};
  for (int axis = 0; axis < 3; ++axis) {
    MirrorPlane plane;
    plane.point = centroid;
    plane.normal = eig.eigenvectors().col(axis).normalized();
    Measure m = probe.measured(plane);
    probe.refine(plane, m, 2);
    if (m.mean < best_m.mean) best = plane, best_m = m;
  }
  probe.refine(best, best_m, 8);
  return result(best, best_m);
}

SymmetryPlane refine_symmetry_plane(const Mesh& model, const MirrorPlane& seed, int samples, int steps) {
  const SymmetryProbe probe(model, samples);
  MirrorPlane plane = seed;
  Measure m = probe.measured(plane);
  probe.refine(plane, m, steps);
  return result(plane, m);
}

}  // namespace cagekit
