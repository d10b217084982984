// The tightening stage (tighten_cage.hpp) and what it stands on: the small linear programs, the
// triangle quality of the report, and the budget as a target on real models.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/mesh/cage_checks.hpp"
#include "core/evaluate/evaluate.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/generate/linear_program.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/mesh/model_clearance.hpp"
#include "core/generate/tighten_cage.hpp"
#include "core/generate/wrap_model.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

TEST(LinearProgram, OptimumIsFeasibleAndNoFeasiblePointIsBetter) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int d = 1 + trial % 3;
    const int m = 1 + int(rng() % 60);
    std::vector<double> rows, rhs;
    for (int i = 0; i < m; ++i) {  // half-spaces that all hold at the origin
      for (int k = 0; k < d; ++k) rows.push_back(u(rng));
      rhs.push_back(-0.05 - 0.5 * (u(rng) + 1.0));
    }
    double c[3], lo[3], hi[3], x[3];
    for (int k = 0; k < 3; ++k) c[k] = u(rng), lo[k] = -1.0, hi[k] = 1.0;
    ASSERT_TRUE(minimize_linear(d, rows, rhs, c, lo, hi, x));
    auto value = [&](const double* y) {
      double v = 0.0;
      for (int k = 0; k < d; ++k) v += c[k] * y[k];
      return v;
    };
    auto feasible = [&](const double* y, double slack) {
      for (int k = 0; k < d; ++k)
        if (y[k] < lo[k] - slack || y[k] > hi[k] + slack) return false;
      for (int i = 0; i < m; ++i) {
        double a = 0.0;
        for (int k = 0; k < d; ++k) a += rows[size_t(i * d + k)] * y[k];
        if (a < rhs[size_t(i)] - slack) return false;
      }
      return true;
    };
    EXPECT_TRUE(feasible(x, 1e-9)) << "trial " << trial;
    for (int s = 0; s < 2000; ++s) {
      double y[3] = {u(rng), u(rng), u(rng)};
      if (feasible(y, 0.0)) EXPECT_GE(value(y), value(x) - 1e-9) << "trial " << trial;
    }
  }
}

TEST(LinearProgram, ContradictoryConstraintsHaveNoSolution) {
  // x >= 0.5 and -x >= -0.2 (x <= 0.2).
  const std::vector<double> rows = {1.0, -1.0}, rhs = {0.5, -0.2};
  const double c = 1.0, lo = -1.0, hi = 1.0;
  double x;
  EXPECT_FALSE(minimize_linear(1, rows, rhs, &c, &lo, &hi, &x));
}

TEST(TriangleQuality, EquilateralAndRightTriangles) {
  Mesh tri;
  tri.V.resize(3, 3);
  tri.V << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0;
  tri.F.resize(1, 3);
  tri.F << 0, 1, 2;
  TriangleQuality q = triangle_quality(tri);
  EXPECT_NEAR(q.min_angle_degrees, 60.0, 1e-9);
  EXPECT_NEAR(q.median_aspect_ratio, 1.0, 1e-9);
  tri.V.row(2) << 0, 1, 0;  // right isosceles: 45 degrees, R / 2r = 1 + sqrt(2) over 2
  q = triangle_quality(tri);
  EXPECT_NEAR(q.min_angle_degrees, 45.0, 1e-9);
  EXPECT_NEAR(q.median_aspect_ratio, (1.0 + std::sqrt(2.0)) / 2.0, 1e-9);
}

TEST(TightenCage, MovesAndFlipsAloneNeverAddVolumeAndKeepEveryCheck) {
  // A loose icosphere around a ball: no collapses (no budget), so only volume-removing edits.
  const Mesh ball = sphere({0, 0, 0}, 1.0, 3);
  const Mesh cage = sphere({0, 0, 0}, 1.3, 2);
  ASSERT_TRUE(check_cage(cage, ball).encloses);
  const ModelClearance clearance(ball);
  TightenStats stats;
  TightenOptions opt;
  opt.sweeps = 6;
  opt.margin = 1e-3;
  const Mesh tight = tighten_cage(cage, ball.V, clearance, opt, &stats);
  EXPECT_GT(stats.moves, 0);
  EXPECT_EQ(tight.V.rows(), cage.V.rows());
  EXPECT_LT(signed_volume(tight), 0.97 * signed_volume(cage));
  const CageChecks c = check_cage(tight, ball);
  EXPECT_TRUE(c.encloses) << c.failures();
  EXPECT_GE(triangle_quality(tight).min_angle_degrees, opt.min_angle_degrees - 1e-9);
}

TEST(TightenCage, BudgetOnTheWrapOfARealModel) {
  const Mesh model = load_mesh(cgal_model("hand.off"));
  const double diag = bounding_diagonal(model.V);
  const Mesh wrap = wrap_model(model, 0.05 * diag, 0.01 * diag);
  ASSERT_TRUE(check_cage(wrap, model).encloses);
  const ModelClearance clearance(model);
  TightenOptions opt;
  opt.max_vertices = 60;
  opt.margin = 1e-4 * diag;
  TightenStats stats;
  const Mesh cage = tighten_cage(wrap, model.V, clearance, opt, &stats);
  EXPECT_EQ(cage.V.rows(), 60);
  EXPECT_GT(stats.collapses, 0);
  const CageChecks c = check_cage(cage, model);
  EXPECT_TRUE(c.encloses) << c.failures();
  EXPECT_GE(triangle_quality(cage).min_angle_degrees, opt.min_angle_degrees - 1e-9);
}

TEST(TightenCage, CancelledByItsCallback) {
  const Mesh ball = sphere({0, 0, 0}, 1.0, 2);
  const ModelClearance clearance(ball);
  TightenOptions opt;
  opt.max_vertices = 20;
  opt.keep_going = [] { return false; };
  EXPECT_THROW(tighten_cage(sphere({0, 0, 0}, 1.3, 2), ball.V, clearance, opt), Cancelled);
}

class TightBudget : public ::testing::TestWithParam<std::string> {};

// The budget is a target: every cage passes every check, has at most the budget and ends close
// to it, and a larger budget never gives a larger volume.
TEST_P(TightBudget, EveryBudgetVerifiedWithinItAndLargerIsNeverLooser) {
  const Mesh model = load_mesh(cgal_model(GetParam() + ".off"));
  double last_volume = 1e300;
  for (int budget : {40, 65, 100, 150}) {
    GenerateOptions opt;
    opt.max_cage_vertices = budget;
    const CageResult r = generate_cage(model, opt);
    const CageChecks& c = r.evaluation.checks;
    EXPECT_TRUE(c.encloses) << GetParam() << " at " << budget << ": " << c.failures();
    EXPECT_LE(r.cage.V.rows(), budget) << GetParam();
    EXPECT_GE(r.cage.V.rows(), budget - budget / 10) << GetParam();
    EXPECT_TRUE(r.vertex_budget_met);
    EXPECT_EQ(r.tighten_target, budget);
    EXPECT_LE(r.evaluation.cage_volume, last_volume) << GetParam() << " at " << budget;
    last_volume = r.evaluation.cage_volume;
  }
}

INSTANTIATE_TEST_SUITE_P(CgalData, TightBudget, ::testing::Values("cow", "hand"));

TEST(TightBudget, TighterThanTheMethodOnTheCow) {
  const Mesh model = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.max_cage_vertices = 100;
  const CageResult r = generate_cage(model, opt);
  EXPECT_EQ(r.cage_source, "tightened wrap");
  EXPECT_EQ(r.method_volume, 0.0);  // with a budget met, the method stops at the union
  EXPECT_GT(r.initial_cage.F.rows(), 0);
  EXPECT_NEAR(std::abs(signed_volume(r.cage)), r.tightened_volume, 1e-9 * r.tightened_volume);
  // --no-tighten gives the method's cage.
  opt.tighten = false;
  const CageResult m = generate_cage(model, opt);
  EXPECT_EQ(m.tighten_target, 0);
  EXPECT_NE(m.cage_source, "tightened wrap");
  EXPECT_LT(r.evaluation.cage_volume, m.evaluation.cage_volume);
}

TEST(TightBudget, RigidPosesGiveCagesWithinTenPercent) {
  const Mesh model = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.max_cage_vertices = 80;
  const CageResult a = generate_cage(model, opt);
  const Mesh moved = transformed(model, rotation(0.7, -1.1, 2.3), Vec3(40.0, -12.0, 7.0));
  const CageResult b = generate_cage(moved, opt);
  ASSERT_TRUE(a.evaluation.checks.encloses && b.evaluation.checks.encloses);
  const double na = double(a.cage.V.rows()), nb = double(b.cage.V.rows());
  EXPECT_LE(std::abs(na - nb), 0.1 * std::max(na, nb));
  const double ra = a.evaluation.volume_ratio, rb = b.evaluation.volume_ratio;
  EXPECT_LE(std::abs(ra - rb), 0.1 * std::max(ra, rb));
}

TEST(TightBudget, ABudgetAboveTheWrapsVertexCountIsUsed) {
  // hand's wrap has about 320 vertices, under twice the budget: it is subdivided, so 400
  // vertices are there to place.
  const Mesh model = load_mesh(cgal_model("hand.off"));
  GenerateOptions opt;
  opt.max_cage_vertices = 150;
  const CageResult coarse = generate_cage(model, opt);
  opt.max_cage_vertices = 400;
  const CageResult fine = generate_cage(model, opt);
  EXPECT_TRUE(fine.evaluation.checks.encloses) << fine.evaluation.checks.failures();
  EXPECT_LE(fine.cage.V.rows(), 400);
  EXPECT_GE(fine.cage.V.rows(), 360);
  EXPECT_LT(fine.evaluation.cage_volume, coarse.evaluation.cage_volume);
}
