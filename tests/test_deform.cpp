// Mean value coordinates and the cage deformer: properties that cannot be faked.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/deform/cage_deformer.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/deform/mean_value_coordinates.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/deform/mvc_kernel.hpp"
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

// Random points inside the cage: model vertices pushed a little in random directions, kept
// when the reference weights say they are still enclosed (all of them are inside here anyway).
std::vector<Vec3> jittered(const Mesh& model, int count, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, int(model.V.rows()) - 1);
  std::normal_distribution<double> n(0.0, scale);
  std::vector<Vec3> pts;
  for (int i = 0; i < count; ++i) pts.push_back(vertex(model, pick(rng)) + Vec3(n(rng), n(rng), n(rng)));
  return pts;
}

Mat3 affine_linear() {
  return rotation(0.4, -0.9, 1.3) * Eigen::Vector3d(1.7, 0.6, 1.2).asDiagonal().toDenseMatrix();
}

}  // namespace

class DeformReal : public ::testing::TestWithParam<std::string> {};

TEST_P(DeformReal, WeightsSumToOneAndReproduceTheModel) {
  const Bound b = generated(GetParam());
  const CageDeformer d(b.cage, b.model.V);
  EXPECT_TRUE(d.encloses());
  const double diag = bounding_diagonal(b.model.V);
  const Eigen::VectorXf sums = d.weights().rowwise().sum();
  EXPECT_LT((sums.array() - 1.0f).abs().maxCoeff(), 1e-4f);
  const Points rest = d.deform(b.cage.V);
  EXPECT_LT((rest - b.model.V).rowwise().norm().maxCoeff(), 1e-5 * diag);
}

TEST_P(DeformReal, AffineMapOfTheCageMovesTheModelByTheSameMap) {
  const Bound b = generated(GetParam());
  const CageDeformer d(b.cage, b.model.V);
  const Mat3 A = affine_linear();
  const Vec3 t(0.3, -2.0, 5.0);
  const Points moved = transformed(b.cage, A, t).V;
  const Points expect = transformed(b.model, A, t).V;
  const double diag = bounding_diagonal(b.model.V);
  EXPECT_LT((d.deform(moved) - expect).rowwise().norm().maxCoeff(), 1e-5 * diag) << GetParam();
}

// cow's and bunny's cages have several hundred vertices.
INSTANTIATE_TEST_SUITE_P(CgalData, DeformReal, ::testing::Values("cow", "armadillo", "bunny00"));

TEST(MeanValueCoordinates, RandomPointsInsideARealCageSumToOneAndReproduceThePoint) {
  const Bound b = generated("cow");
  const double diag = bounding_diagonal(b.model.V);
  for (const Vec3& x : jittered(b.model, 200, 0.002 * diag, 7)) {
    const Eigen::VectorXd w = mean_value_coordinates(b.cage, x);
    EXPECT_NEAR(w.sum(), 1.0, 1e-9);
    const Vec3 back = b.cage.V.transpose() * w;
    EXPECT_LT((back - x).norm(), 1e-9 * diag);
  }
}

TEST(MeanValueCoordinates, InterpolateAtVerticesEdgesAndFaces) {
  const Mesh cage = sphere({0, 0, 0}, 1.0, 1);
  for (int j : {0, 5, 17}) {
    const Eigen::VectorXd w = mean_value_coordinates(cage, vertex(cage, j));
    EXPECT_NEAR(w[j], 1.0, 1e-12);
    EXPECT_NEAR(w.cwiseAbs().sum(), 1.0, 1e-12);
  }
  const int a = cage.F(3, 0), b = cage.F(3, 1), c = cage.F(3, 2);
  const Vec3 pa = vertex(cage, a), pb = vertex(cage, b), pc = vertex(cage, c);
  {  // edge midpoint: half and half
    const Eigen::VectorXd w = mean_value_coordinates(cage, 0.5 * (pa + pb));
    EXPECT_NEAR(w[a], 0.5, 1e-9);
    EXPECT_NEAR(w[b], 0.5, 1e-9);
    EXPECT_NEAR(w.cwiseAbs().sum(), 1.0, 1e-9);
  }
  {  // point on the face: its barycentric coordinates
    const Vec3 x = 0.2 * pa + 0.3 * pb + 0.5 * pc;
    const Eigen::VectorXd w = mean_value_coordinates(cage, x);
    EXPECT_NEAR(w[a], 0.2, 1e-9);
    EXPECT_NEAR(w[b], 0.3, 1e-9);
    EXPECT_NEAR(w[c], 0.5, 1e-9);
    EXPECT_NEAR(w.cwiseAbs().sum(), 1.0, 1e-9);
  }
  {  // in the plane of a face but outside it (and outside the cage): still reproduces x
    const Vec3 x = pa + 2.0 * (pb - pc);
    const Eigen::VectorXd w = mean_value_coordinates(cage, x);
    EXPECT_NEAR(w.sum(), 1.0, 1e-9);
    EXPECT_LT((cage.V.transpose() * w - x).norm(), 1e-8);
  }
}

TEST(CageDeformer, BindingAgreesWithTheDoubleReference) {
  const Bound b = generated("cow");
  const std::vector<Vec3> pts = jittered(b.model, 300, 0.003 * bounding_diagonal(b.model.V), 11);
  Points P(Eigen::Index(pts.size()), 3);
  for (size_t i = 0; i < pts.size(); ++i) P.row(Eigen::Index(i)) = pts[i].transpose();
  const CageDeformer d(b.cage, P);
  double worst = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::VectorXd ref = mean_value_coordinates(b.cage, pts[i]);
    worst = std::max(worst, (d.weights().row(Eigen::Index(i)).cast<double>().transpose() - ref).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(CageDeformer, OneColumnUpdateEqualsTheFullProduct) {
  const Bound b = generated("cow");
  const CageDeformer d(b.cage, b.model.V);
  Eigen::MatrixXf cage = b.cage.V.cast<float>(), model;
  d.deform_into(cage, model);
  const int i = 7;
  const Vec3 delta(0.05, -0.02, 0.1);
  const Eigen::Vector3f to = cage.row(i).transpose() + delta.cast<float>();
  d.move_vertex(cage, model, i, to);
  EXPECT_EQ(cage.row(i).transpose(), to);
  Eigen::MatrixXf full;
  d.deform_into(cage, full);
  EXPECT_LT((model - full).cwiseAbs().maxCoeff(), 1e-5f);
  // The vertex's own column is its influence: the largest weight sits near it.
  Eigen::Index best;
  d.weights().col(i).maxCoeff(&best);
  EXPECT_LT((vertex(b.model, int(best)) - vertex(b.cage, i)).norm(), 0.3 * bounding_diagonal(b.model.V));
}

TEST(CageDeformer, OpenCageIsAnErrorAndAnOuterPointIsAWarning) {
  Mesh open = sphere({0, 0, 0}, 1.0, 1);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  Points p = Points::Zero(1, 3);
  EXPECT_THROW(CageDeformer(open, p), Error);
  // The editor asks before dropping edits only for a cage that binds: the check alone says so.
  EXPECT_THROW(check_bindable_cage(open), Error);
  Mesh flipped = sphere({0, 0, 0}, 1.0, 1);
  std::swap(flipped.F(0, 1), flipped.F(0, 2));  // one face against its neighbours
  EXPECT_THROW(check_bindable_cage(flipped), Error);
  Mesh nan_cage = sphere({0, 0, 0}, 1.0, 1);
  nan_cage.V(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check_bindable_cage(nan_cage), Error);
  const Mesh cage = sphere({0, 0, 0}, 1.0, 1);
  EXPECT_NO_THROW(check_bindable_cage(cage));
  Points outer(2, 3);
  outer << 0.1, 0.0, 0.0, 3.0, 0.0, 0.0;
  const CageDeformer d(cage, outer);
  EXPECT_FALSE(d.encloses());
  EXPECT_LT((d.deform(cage.V) - outer).cwiseAbs().maxCoeff(), 1e-5);  // still reproduces
}

TEST(CageDeformer, CancelStopsTheBinding) {
  const Mesh cage = sphere({0, 0, 0}, 1.0, 2);
  const Points pts = 0.5 * sphere({0, 0, 0}, 1.0, 4).V;
  BindOptions opt;
  opt.progress = [](double) { return false; };
  EXPECT_THROW(CageDeformer(cage, pts, opt), Cancelled);
}

TEST(CageDeformer, BothKernelBuildsMatchTheReferenceOnVerticesEdgesFacesAndInside) {
  const Bound b = generated("cow");
  const Mesh& cage = b.cage;
  std::vector<Vec3> pts = jittered(b.model, 100, 0.003 * bounding_diagonal(b.model.V), 3);
  for (int f = 0; f < 20; ++f) {
    const Vec3 pa = vertex(cage, cage.F(f, 0)), pb = vertex(cage, cage.F(f, 1)), pc = vertex(cage, cage.F(f, 2));
    pts.push_back(pa);                                // at a vertex
    pts.push_back(0.5 * (pa + pb));                   // on an edge
    pts.push_back(0.2 * pa + 0.3 * pb + 0.5 * pc);   // on a face
  }
  const detail::MvcCage soa(cage);
  detail::MvcScratch scratch(soa);
  const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  for (const Vec3& x : pts) {
    const Eigen::VectorXd ref = mean_value_coordinates(cage, x);
    detail::mvc_evaluate_generic(soa, x, scratch);
    EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(scratch.w.data(), ref.size()) - ref).cwiseAbs().maxCoeff(), 1e-8);
    if (has_avx2) {
      detail::mvc_evaluate_avx2(soa, x, scratch);
      EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(scratch.w.data(), ref.size()) - ref).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}
