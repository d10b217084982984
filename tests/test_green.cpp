// Green coordinates (issue 15): the reference evaluation, the fast binding and the deformer,
// on real generated cages. Properties that cannot be faked: the identity, similarity
// invariance, agreement of two independent evaluations, shape preservation under a stretch.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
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

// The model and its generated cage, made once per model for all the tests here.
const Bound& generated(const std::string& name) {
  static std::map<std::string, Bound> made;
  auto it = made.find(name);
  if (it == made.end()) {
    Bound b;
    b.model = load_mesh(cgal_model(name + ".off"));
    b.cage = generate_cage(b.model, GenerateOptions{}).cage;
    it = made.emplace(name, std::move(b)).first;
  }
  return it->second;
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

// Mean absolute change of the model's triangle angles (radians) between two poses.
double mean_angle_change(const Mesh& model, const Points& a, const Points& b) {
  double sum = 0.0;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = model.F(f, k), j = model.F(f, (k + 1) % 3), l = model.F(f, (k + 2) % 3);
      const auto angle = [&](const Points& p) {
        const Vec3 u = (p.row(j) - p.row(i)).transpose(), v = (p.row(l) - p.row(i)).transpose();
        return std::atan2(u.cross(v).norm(), u.dot(v));
      };
      sum += std::abs(angle(a) - angle(b));
    }
  return sum / double(3 * model.F.rows());
}

CageDeformer green_deformer(const Bound& b) {
  BindOptions o;
  o.coordinates = Coordinates::Green;
  return CageDeformer(b.cage, b.model.V, o);
}

}  // namespace

class GreenReal : public ::testing::TestWithParam<std::string> {};

TEST_P(GreenReal, ReferenceReproducesThePoint) {
  const Bound& b = generated(GetParam());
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
  const Bound& b = generated(GetParam());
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

TEST_P(GreenReal, DeformerReproducesTheModelAndFollowsASimilarity) {
  const Bound& b = generated(GetParam());
  const CageDeformer d = green_deformer(b);
  EXPECT_EQ(d.coordinates(), Coordinates::Green);
  EXPECT_EQ(d.face_weights().cols(), b.cage.F.rows());
  EXPECT_EQ(d.weight_bytes(), int64_t(b.model.V.rows()) * (b.cage.V.rows() + b.cage.F.rows()) * 4);
  const double diag = bounding_diagonal(b.model.V);
  EXPECT_LT((d.deform(b.cage.V) - b.model.V).rowwise().norm().maxCoeff(), 1e-5 * diag) << GetParam();
  // Rotation, uniform scale 1.7, translation: the model moves by the same map.
  const Mat3 A = 1.7 * rotation(0.4, -0.9, 1.3);
  const Vec3 t(0.3, -2.0, 5.0);
  const Points moved = d.deform(transformed(b.cage, A, t).V);
  EXPECT_LT((moved - transformed(b.model, A, t).V).rowwise().norm().maxCoeff(), 1e-5 * 1.7 * diag) << GetParam();
}

TEST_P(GreenReal, FloatWeightsAgreeWithTheReference) {
  const Bound& b = generated(GetParam());
  const CageDeformer d = green_deformer(b);
  const double diag = bounding_diagonal(b.cage.V);
  double worst = 0.0;
  for (Eigen::Index p = 0; p < b.model.V.rows(); p += std::max<Eigen::Index>(1, b.model.V.rows() / 150)) {
    const GreenCoordinates ref = green_coordinates(b.cage, vertex(b.model, int(p)));
    worst = std::max(worst, (d.weights().row(p).cast<double>().transpose() - ref.phi).cwiseAbs().maxCoeff());
    worst = std::max(worst, (d.face_weights().row(p).cast<double>().transpose() * d.unit() - ref.psi).cwiseAbs().maxCoeff() / diag);
  }
  EXPECT_LT(worst, 1e-5) << GetParam();
}

TEST_P(GreenReal, AStretchChangesTheModelsAnglesLessThanWithMeanValueCoordinates) {
  const Bound& b = generated(GetParam());
  const CageDeformer green = green_deformer(b);
  const CageDeformer mvc(b.cage, b.model.V);
  // Twice as long along the box's longest axis (world x here), about the cage's centroid.
  const Vec3 c = b.cage.V.colwise().mean().transpose();
  const Mat3 stretch = Eigen::Vector3d(2.0, 1.0, 1.0).asDiagonal();
  const Points cage = transformed(b.cage, stretch, c - stretch * c).V;
  const double g = mean_angle_change(b.model, b.model.V, green.deform(cage));
  const double m = mean_angle_change(b.model, b.model.V, mvc.deform(cage));
  std::printf("%s: mean absolute angle change under a 2x stretch: Green %.4f rad, MVC %.4f rad\n", GetParam().c_str(), g, m);
  EXPECT_LT(g, m) << GetParam();
}

TEST_P(GreenReal, OneVertexUpdateMatchesTheFullDeformation) {
  const Bound& b = generated(GetParam());
  const CageDeformer d = green_deformer(b);
  Eigen::MatrixXf cage = b.cage.V.cast<float>(), model, full;
  d.deform_into(cage, model);
  const float step = float(0.05 * bounding_diagonal(b.cage.V));
  for (int i : {3, 7, 3}) {  // a vertex, another, the first again (its faces changed meanwhile)
    const Eigen::Vector3f to = cage.row(i).transpose() + Eigen::Vector3f(step, -0.4f * step, 0.7f * step);
    d.move_vertex(cage, model, i, to);
    EXPECT_EQ(cage.row(i).transpose(), to);
  }
  d.deform_into(cage, full);
  EXPECT_LT((model - full).cwiseAbs().maxCoeff(), 1e-5f * float(bounding_diagonal(b.model.V))) << GetParam();
  EXPECT_GT((model - b.model.V.cast<float>()).cwiseAbs().maxCoeff(), 0.1f * step);  // it moved
}

INSTANTIATE_TEST_SUITE_P(CgalData, GreenReal, ::testing::Values("cow", "armadillo", "hand"));

TEST(GreenDeformer, CancelStopsTheBindingPartWay) {
  const Mesh cage = sphere({0, 0, 0}, 1.0, 2);
  const Points pts = 0.5 * sphere({0, 0, 0}, 1.0, 5).V;  // 10242 points: progress comes part-way
  BindOptions opt;
  opt.coordinates = Coordinates::Green;
  double first = -1.0;
  opt.progress = [&](double f) {
    if (first < 0.0) first = f;
    return false;
  };
  EXPECT_THROW(CageDeformer(cage, pts, opt), Cancelled);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 1.0);
}
