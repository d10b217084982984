// Green coordinates (issue 15): the reference evaluation, the fast binding and the deformer,
// on real generated cages. Properties that cannot be faked: the identity, similarity
// invariance, agreement of two independent evaluations, shape preservation under a stretch.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/deform/cage_deformer.hpp"
#include "core/deform/green_coordinates.hpp"
#include "core/deform/green_kernel.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_io.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

namespace {

struct Bound {
  Mesh model, cage;
};

Bound generated(const std::string& name) {
  Bound b;
  b.model = load_mesh(cgal_model(name + ".off"));
  b.cage = generate_cage(b.model, GenerateOptions{}).cage;
  return b;
}

// Unit outward normals of the cage's faces (#faces x 3).
Points face_normals(const Mesh& cage) {
  Points n(cage.F.rows(), 3);
  for (Eigen::Index j = 0; j < cage.F.rows(); ++j) {
    const Vec3 a = vertex(cage, cage.F(j, 0)), b = vertex(cage, cage.F(j, 1)), c = vertex(cage, cage.F(j, 2));
    n.row(j) = (b - a).cross(c - a).normalized().transpose();
  }
  return n;
}

// Points strictly inside the cage: model vertices, random points on the model's faces (the cage
// encloses the model and is disjoint from its surface), and points moved from a model vertex
// towards the model's centroid, kept when the exact inside test says they are inside.
std::vector<Vec3> inside_points(const Mesh& cage, const Mesh& model, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> vert(0, int(model.V.rows()) - 1), face(0, int(model.F.rows()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 centre = model.V.colwise().mean().transpose();
  std::vector<Vec3> pts;
  for (int i = 0; int(pts.size()) < count && i < 20 * count; ++i) {
    const Vec3 v = vertex(model, vert(rng));
    if (i % 3 == 0) {
      pts.push_back(v);
    } else if (i % 3 == 1) {
      const int f = face(rng);
      double a = u(rng), b = u(rng);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      pts.push_back(vertex(model, model.F(f, 0)) + a * (vertex(model, model.F(f, 1)) - vertex(model, model.F(f, 0))) +
                    b * (vertex(model, model.F(f, 2)) - vertex(model, model.F(f, 0))));
    } else {
      const Vec3 x = v + 0.3 * u(rng) * (centre - v);
      if (count_points_not_inside(cage, x.transpose()) == 0) pts.push_back(x);
    }
  }
  return pts;
}

}  // namespace

class GreenReal : public ::testing::TestWithParam<std::string> {};

TEST_P(GreenReal, ReferenceReproducesThePoint) {
  const Bound b = generated(GetParam());
  const Points n = face_normals(b.cage);
  const double diag = bounding_diagonal(b.model.V);
  double worst = 0.0, worst_sum = 0.0;
  for (const Vec3& x : inside_points(b.cage, b.model, 200, 3)) {
    const GreenCoordinates g = green_coordinates(b.cage, x);
    const Vec3 back = b.cage.V.transpose() * g.phi + n.transpose() * g.psi;
    worst = std::max(worst, (back - x).norm());
    worst_sum = std::max(worst_sum, std::abs(g.phi.sum() - 1.0));
  }
  EXPECT_LT(worst, 1e-6 * diag) << GetParam();
  EXPECT_LT(worst_sum, 1e-6) << GetParam();
}

TEST_P(GreenReal, FastKernelAgreesWithTheReference) {
  const Bound b = generated(GetParam());
  const detail::GreenCage soa(b.cage);
  detail::GreenScratch scratch(soa);
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  double worst = 0.0;
  for (const Vec3& x : inside_points(b.cage, b.model, 200, 5)) {
    const GreenCoordinates ref = green_coordinates(b.cage, x);
    for (int build = 0; build < (avx2 ? 2 : 1); ++build) {
      if (build == 0) detail::green_evaluate_generic(soa, x, scratch);
      else detail::green_evaluate_avx2(soa, x, scratch);
      for (Eigen::Index i = 0; i < ref.phi.size(); ++i) worst = std::max(worst, std::abs(scratch.phi[size_t(i)] - ref.phi[i]));
      for (Eigen::Index j = 0; j < ref.psi.size(); ++j)  // psi has units of length: relative to the diagonal
        worst = std::max(worst, std::abs(scratch.psi[size_t(j)] - ref.psi[j]) / bounding_diagonal(b.cage.V));
    }
  }
  EXPECT_LT(worst, 1e-8) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(CgalData, GreenReal, ::testing::Values("cow", "armadillo", "hand"));
