// Real models of libcgal-demo: every cage must pass every check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/generate/convex_hull_cage.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/far_pieces.hpp"
#include "core/mesh/symmetry_plane.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/mesh/unit_scale.hpp"
#include "core/generate/partial_cages.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

class RealModel : public ::testing::TestWithParam<std::string> {};

TEST_P(RealModel, AutoSizedCageEnclosesTheModel) {
  const Mesh model = load_mesh(cgal_model(GetParam() + ".off"));
  // With tightening (the default): no more vertices than the method's cage, and no more volume.
  const CageResult tight = generate_cage(model, GenerateOptions{});
  EXPECT_TRUE(tight.evaluation.checks.encloses) << GetParam() << ": " << tight.evaluation.checks.failures();
  EXPECT_GT(tight.tighten_target, 0);
  EXPECT_LE(tight.cage.V.rows(), std::max(tight.tighten_target, tight.voxel_cage_vertices));
  EXPECT_LE(tight.evaluation.cage_volume, tight.method_volume * (1.0 + 1e-9));
  // The method alone (Algorithm 1's finalists are the method's cages).
  GenerateOptions method;
  method.tighten = false;
  const CageResult r = generate_cage(model, method);
  EXPECT_EQ(r.tighten_target, 0);
  EXPECT_EQ(r.reference_size, 0.0);
  // Without a budget the target is the method's count at the chosen size, that of its voxel cage
  // if the convex hull beat it (up to half the model's), and, converged by the paper's rule, the
  // method's count at the reference size when that is finer (issue 27: the first step in range may
  // be a coarse one). The method alone, converged, carries the reference size as a finalist when
  // it is over 10% finer (untightened, nothing else holds its count up).
  const double reference = box_voxel_size(r.model_box, kReferenceVoxels);
  const double chosen = r.auto_size.converged ? r.auto_size.voxel_size : r.voxel_size;
  ASSERT_EQ(tight.voxel_size, chosen);
  int chosen_count = int(r.cage.V.rows());
  for (const SizeFinalist& f : r.auto_finalists)
    if (f.voxel_size == chosen) chosen_count = f.cage_vertices;
  EXPECT_GT(tight.voxel_cage_vertices, 0);
  const bool reference_finer = r.auto_size.converged && reference < chosen;
  EXPECT_EQ(tight.reference_size > 0.0, reference_finer) << GetParam();
  if (reference_finer) {
    EXPECT_NEAR(tight.reference_size, reference, 1e-9 * reference);
    EXPECT_GT(tight.reference_vertices, 0);
  }
  EXPECT_EQ(tight.tighten_target,
            std::max({chosen_count, std::min(tight.voxel_cage_vertices, int(model.V.rows()) / 2),
                      tight.reference_vertices}));
  const CageChecks& c = r.evaluation.checks;
  EXPECT_TRUE(c.encloses) << GetParam() << ": " << c.failures();
  EXPECT_EQ(c.vertices_outside, 0);
  EXPECT_LT(r.cage.V.rows(), model.V.rows() / 2);
  EXPECT_GT(r.evaluation.quality, 0.0);
  EXPECT_LE(r.evaluation.quality, 1.0);
  EXPECT_GE(r.evaluation.similarity, 0.0);
  EXPECT_LE(r.evaluation.similarity, 1.0);
  EXPECT_GT(r.evaluation.volume_ratio, 1.0);  // a cage around the model holds more volume

  // Unconverged, with a candidate step over 10% finer than Algorithm 1's pick, or converged (the
  // method alone) with the reference size over 10% finer: both sizes were carried through and the
  // better cage kept.
  const double finest = r.auto_size.finest_candidate;
  bool listed = false;
  for (const auto& it : r.auto_size.iterations) listed |= it.voxel_size == finest;
  EXPECT_TRUE(r.auto_size.converged || listed);
  const double second = r.auto_size.converged ? reference : finest;
  const bool two = second < r.auto_size.voxel_size / 1.1;
  ASSERT_EQ(r.auto_finalists.size(), two ? 2u : 0u) << GetParam();
  if (two) {
    const SizeFinalist &pick = r.auto_finalists[0], &fine = r.auto_finalists[1];
    EXPECT_EQ(pick.voxel_size, r.auto_size.voxel_size);
    EXPECT_NEAR(fine.voxel_size, second, 1e-9 * second);
    const bool kept_fine = r.voxel_size == fine.voxel_size;
    EXPECT_TRUE(kept_fine || r.voxel_size == pick.voxel_size);
    const SizeFinalist &kept = kept_fine ? fine : pick, &other = kept_fine ? pick : fine;
    EXPECT_NEAR(kept.quality, r.evaluation.quality, 1e-9);
    EXPECT_EQ(kept.cage_vertices, r.cage.V.rows());
    EXPECT_FALSE(better_cage(other.quality, other.cage_vertices, kept.quality, kept.cage_vertices));
  }
}

INSTANTIATE_TEST_SUITE_P(CgalData, RealModel,
                         ::testing::Values("cow", "dino", "armadillo", "hand", "elephant", "camel"));

// A rotated copy, or one moved 1e4 times its size away, gets the same groups and parts and the
// same cage, moved: the method runs in the model box's own frame, refinement in grid
// coordinates (lattice points exact in every pose) and breaks near ties of cost by index.
class PoseStability : public ::testing::TestWithParam<std::string> {};

TEST_P(PoseStability, RotatedOrMovedCopyGetsTheSamePartsAndCage) {
  const Mesh model = load_mesh(cgal_model(GetParam() + ".off"));
  const double diag = bounding_diagonal(model.V);
  GenerateOptions opt;
  opt.resolution = 24;
  opt.tighten = false;  // the method exactly; tightened cages are within 10% (test_tighten)
  const CageResult a = generate_cage(model, opt);
  struct Pose {
    Mat3 R;
    Vec3 t;
  };
  for (const Pose& pose : {Pose{rotation(0.9, -0.4, 2.1), Vec3(3, -2, 5) * diag},
                           Pose{Mat3::Identity(), Vec3(0.6, -0.48, 0.64) * 1e4 * diag}}) {
    const CageResult b = generate_cage(transformed(model, pose.R, pose.t), opt);
    EXPECT_EQ(a.parts.inner_groups, b.parts.inner_groups);
    EXPECT_EQ(a.parts.broad_parts, b.parts.broad_parts);
    EXPECT_EQ(a.parts.narrow_parts, b.parts.narrow_parts);
    EXPECT_NEAR(a.voxel_size, b.voxel_size, 1e-9 * diag);
    EXPECT_TRUE(b.evaluation.checks.encloses) << b.evaluation.checks.failures();
    ASSERT_EQ(a.cage.V.rows(), b.cage.V.rows());
    EXPECT_EQ(a.cage.F.rows(), b.cage.F.rows());
    double worst = 0.0;  // each vertex of b at a moved vertex of a
    for (Eigen::Index i = 0; i < b.cage.V.rows(); ++i) {
      double nearest = HUGE_VAL;
      for (Eigen::Index j = 0; j < a.cage.V.rows(); ++j)
        nearest = std::min(nearest, (vertex(b.cage, int(i)) - (pose.R * vertex(a.cage, int(j)) + pose.t)).norm());
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 1e-6 * diag);
    EXPECT_NEAR(a.evaluation.quality, b.evaluation.quality, 1e-6);
  }
}

// dragknob, tripod and rotor get their cages from the convex hull (flat faces: which points are
// hull vertices was decided by rounding before the hull's input was snapped).
INSTANTIATE_TEST_SUITE_P(CgalData, PoseStability,
                         ::testing::Values("cow", "elephant", "armadillo", "hand", "dragknob", "tripod", "rotor"),
                         [](const auto& info) { return info.param; });

// Issue 29: a model's cage does not depend on its units. The cow scaled by 1e-100 .. 1e149 (it
// crashed inside CGAL at 1e100, ran past a minute at 1e-300 and got a 16-vertex hull at 1e-100)
// gets the cow's cage, scaled: the same counts, the same volume ratio, every check passing. A
// power of two is the cow's own cage bit for bit (the stages divide by one, exactly).
TEST(ScaleInvariance, ScaledCowGetsTheCowsCageScaled) {
  const Mesh cow = load_mesh(cgal_model("cow.off"));
  const CageResult reference = generate_cage(cow, GenerateOptions{});
  ASSERT_TRUE(reference.evaluation.checks.all_pass());
  for (const double scale : {1e-300, 1e-100, 1e-30, 1e30, 1e100, 1e149, 0x1p+200}) {
    Mesh scaled = cow;
    scaled.V *= scale;
    const CageResult r = generate_cage(scaled, GenerateOptions{});
    EXPECT_TRUE(r.evaluation.checks.all_pass()) << scale << ": " << r.evaluation.checks.failures();
    EXPECT_EQ(r.cage.V.rows(), reference.cage.V.rows()) << scale;
    EXPECT_EQ(r.cage.F.rows(), reference.cage.F.rows()) << scale;
    EXPECT_NEAR(r.evaluation.volume_ratio, reference.evaluation.volume_ratio, 1e-6) << scale;
    EXPECT_NEAR(r.voxel_size / scale, reference.voxel_size, 1e-9 * reference.voxel_size) << scale;
    EXPECT_TRUE(r.cage.V.allFinite()) << scale;
    if (scale == 0x1p+200) EXPECT_TRUE(r.cage.V == reference.cage.V * scale);
  }
}

// The same model and options give the same cage, bit for bit, however often they run in one
// process (the editor regenerates): the union's coordinates came from CGAL's interval
// approximations, narrowed or not depending on the order CGAL worked in, which follows memory
// addresses; cow at resolution 24 gave 9 different cages in 20 runs.
TEST(Determinism, RepeatedGenerationGivesTheSameCage) {
  const Mesh model = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.resolution = 24;
  const CageResult first = generate_cage(model, opt);
  std::vector<std::vector<char>> held;  // shifts later allocations to other addresses
  for (int run = 0; run < 6; ++run) {
    held.emplace_back(size_t(1000 + 7777 * run));
    const CageResult again = generate_cage(model, opt);
    ASSERT_EQ(again.initial_cage.V.rows(), first.initial_cage.V.rows());
    EXPECT_TRUE(again.initial_cage.V == first.initial_cage.V) << "run " << run;
    EXPECT_TRUE(again.initial_cage.F == first.initial_cage.F) << "run " << run;
    ASSERT_EQ(again.cage.V.rows(), first.cage.V.rows()) << "run " << run;
    EXPECT_TRUE(again.cage.V == first.cage.V) << "run " << run;
    EXPECT_TRUE(again.cage.F == first.cage.F) << "run " << run;
  }
}

// The convex-hull candidate: convex_hull_3 triangulated flat facets in an order following memory
// addresses (joint's hull: 2 triangulations in 20 calls); they are fanned canonically now.
TEST(Determinism, ConvexHullHasTheSameFacesEveryCall) {
  const Mesh world = load_mesh(cgal_model("joint.off"));
  const Mesh model = world_to_box(validated_model_box(world), world);  // as generate_cage has it
  const Mesh first = inflated_convex_hull(model, 0.1);
  std::vector<std::vector<char>> held;
  for (int run = 0; run < 20; ++run) {
    held.emplace_back(size_t(1000 + 3331 * run));
    const Mesh again = inflated_convex_hull(model, 0.1);
    ASSERT_TRUE(again.V == first.V) << "run " << run;
    ASSERT_TRUE(again.F == first.F) << "run " << run;
  }
  // Still a closed hull of the points: every face has every vertex on or behind its plane.
  for (Eigen::Index f = 0; f < first.F.rows(); ++f) {
    const Vec3 a = vertex(first, first.F(f, 0)), b = vertex(first, first.F(f, 1)), c = vertex(first, first.F(f, 2));
    const Vec3 n = (b - a).cross(c - a);
    ASSERT_GT(n.norm(), 0.0);
    for (Eigen::Index v = 0; v < first.V.rows(); ++v) EXPECT_LE(n.normalized().dot(vertex(first, int(v)) - a), 1e-9);
  }
  const TopologyReport topo = check_topology(first);
  EXPECT_TRUE(topo.closed && topo.manifold && topo.oriented);
  EXPECT_EQ(first.F.rows(), 2 * first.V.rows() - 4);  // a closed triangulated sphere
}

// A vertex budget: met where enclosure allows (cow at the paper's 65 vertices, fixed size), else
// missed and said so; the cage passes every check either way, and no budget changes nothing.
TEST(VertexBudget, MetWhereEnclosureAllowsAndSaidWhereNot) {
  const Mesh model = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.resolution = 32;
  const CageResult free = generate_cage(model, opt);
  ASSERT_GT(free.cage.V.rows(), 65);
  EXPECT_TRUE(free.vertex_budget_met);

  opt.max_cage_vertices = 65;
  const CageResult budget = generate_cage(model, opt);
  EXPECT_TRUE(budget.vertex_budget_met);
  EXPECT_LE(budget.cage.V.rows(), 65);
  EXPECT_GT(budget.cage.V.rows(), 50);  // collapses stop at the budget, not far below it
  EXPECT_TRUE(budget.evaluation.checks.all_pass()) << budget.evaluation.checks.failures();

  opt.max_cage_vertices = 4;  // a tetrahedron cannot hold a cow at this voxel size
  const CageResult tiny = generate_cage(model, opt);
  EXPECT_FALSE(tiny.vertex_budget_met);
  EXPECT_GT(tiny.cage.V.rows(), 4);
  EXPECT_LT(tiny.cage.V.rows(), budget.cage.V.rows());
  EXPECT_TRUE(tiny.evaluation.checks.all_pass()) << tiny.evaluation.checks.failures();
}

// A refinement distance far beyond the model: every collapse the model allows is taken (the
// degenerate-face threshold, which grows with the distance, refused them all: cow kept its
// 777-vertex union at --delta 100).
TEST(Refinement, DeltaFarBeyondTheModelStillCollapses) {
  const Mesh model = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.resolution = 32;
  opt.delta = 100.0;  // model units: the cow is about 1 long
  const CageResult far = generate_cage(model, opt);
  EXPECT_LT(far.cage.V.rows(), far.initial_cage.V.rows() / 4);
  EXPECT_TRUE(far.evaluation.checks.all_pass()) << far.evaluation.checks.failures();
}

// Issue 29: pieces far from the rest. A stray triangle 1e8 away from the cow is one (it made an
// 8-vertex box of the whole span); dropped, the cow gets its own cage, checked against the cow.
// Two balls side by side are one body; no closed model of the CGAL data has a far piece.
TEST(FarPieces, AStrayTriangleIsFoundAndCanBeDropped) {
  const Mesh cow = load_mesh(cgal_model("cow.off"));
  const Mesh stray = test::with_stray_triangle(cow);
  const PieceSplit split = find_far_pieces(stray);
  ASSERT_EQ(split.far.size(), 1u);
  EXPECT_EQ(split.far[0].vertices, 3);
  EXPECT_NEAR(split.far[0].distance, 1e8, 1.0);
  EXPECT_EQ(std::count(split.vertex_is_far.begin(), split.vertex_is_far.end(), char(1)), 3);
  EXPECT_EQ(without_far_pieces(stray, split).V, cow.V);
  GenerateOptions opt;
  opt.drop_far_pieces = true;
  const CageResult dropped = generate_cage(stray, opt), own = generate_cage(cow, GenerateOptions{});
  EXPECT_TRUE(dropped.far_pieces_dropped);
  EXPECT_TRUE(dropped.cage.V == own.cage.V) << "the cow without the stray triangle gets the cow's cage";
  EXPECT_TRUE(dropped.evaluation.checks.all_pass());
  const Mesh ball = test::sphere({0, 0, 0}, 1.0, 2);
  EXPECT_TRUE(find_far_pieces(test::concatenate(ball, test::transformed(ball, Mat3::Identity(), {3.5, 0, 0}))).far.empty());
}

TEST(FarPieces, NoClosedModelOfTheCgalDataHasOne) {
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CAGEKIT_DATA_DIR)) {
    if (entry.path().extension() != ".off") continue;
    Mesh m;
    try {
      m = load_mesh(entry.path().string());
    } catch (const Error&) {
      continue;  // the data holds a few files our readers refuse on purpose
    }
    const PieceSplit split = find_far_pieces(m);
    EXPECT_TRUE(split.far.empty()) << entry.path().filename() << ": " << far_pieces_text(split.far);
    ++models;
  }
  EXPECT_GT(models, 50);
}

// A model as generate_cage searches it: at unit scale, in its box's own frame.
static std::pair<Mesh, OrientedBox> as_searched(const Mesh& world) {
  const Mesh scaled = scaled_down(world, unit_scale(world.V));
  const OrientedBox box = validated_model_box(scaled);
  OrientedBox own;
  own.half_extents = box.half_extents;
  return {world_to_box(box, scaled), own};
}

// Issue 27: Algorithm 1 as the paper writes it. On real models the search stops at the first
// step whose f is in [mu0, mu1] (rule "paper"): that step is the last one, and no step before it
// was in range. A higher range gives a coarser size (f < mu0 moves the search coarser).
TEST(AutoSize, PaperRuleStopsAtTheFirstStepInRangeAndHigherMuIsCoarser) {
  for (const char* name : {"dino", "elephant", "camel"}) {
    const auto [model, box] = as_searched(load_mesh(cgal_model(std::string(name) + ".off")));
    double previous = 0.0;
    for (const auto& [mu0, mu1] : {std::pair<double, double>{0.5, 0.8}, {0.8, 1.2}, {1.2, 2.0}}) {
      AutoSizeOptions opt;
      opt.mu0 = mu0, opt.mu1 = mu1;
      const AutoSizeResult r = auto_voxel_size(model, box, opt);
      ASSERT_TRUE(r.converged) << name << " [" << mu0 << ", " << mu1 << "]";
      EXPECT_EQ(r.rule, "paper");
      ASSERT_FALSE(r.iterations.empty());
      EXPECT_EQ(r.voxel_size, r.iterations.back().voxel_size);
      for (size_t i = 0; i < r.iterations.size(); ++i) {
        const bool in_range = !r.iterations[i].shell && r.iterations[i].f >= mu0 && r.iterations[i].f <= mu1;
        EXPECT_EQ(in_range, i + 1 == r.iterations.size()) << name << " step " << i;
      }
      EXPECT_GT(r.voxel_size, previous) << name << " [" << mu0 << ", " << mu1 << "]";
      previous = r.voxel_size;
    }
  }
}

// A step whose narrow box holds most of the model box is the model's shell, not a narrow part
// (bones at its first step: one box of 0.68 of the model box, f 1.00): the paper's rule skips it
// as too coarse and goes on finer, to a step whose parts are narrow.
TEST(AutoSize, AShellIsTooCoarseForThePapersRule) {
  const auto [model, box] = as_searched(load_mesh(cgal_model("bones.off")));
  const AutoSizeOptions opt;
  const AutoSizeResult r = auto_voxel_size(model, box, opt);
  ASSERT_GE(r.iterations.size(), 2u);
  const AutoSizeIteration& first = r.iterations.front();
  EXPECT_TRUE(first.shell);
  EXPECT_GT(first.largest_box_share, opt.max_box_share);
  EXPECT_TRUE(first.f >= opt.mu0 && first.f <= opt.mu1) << first.f;  // in range, yet not taken
  EXPECT_LT(r.iterations[1].voxel_size, first.voxel_size);  // too coarse: the search goes finer
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.rule, "paper");
  EXPECT_FALSE(r.iterations.back().shell);
  EXPECT_LT(r.voxel_size, first.voxel_size);
}

// The extensions act only when no step's f is in range: with [100, 200] none is, and the
// fallback picks one of the steps, and says so.
TEST(AutoSize, FallbackDecidesWhenNoStepIsInRange) {
  const auto [model, box] = as_searched(load_mesh(cgal_model("dino.off")));
  AutoSizeOptions opt;
  opt.mu0 = 100.0, opt.mu1 = 200.0;
  const AutoSizeResult r = auto_voxel_size(model, box, opt);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.rule, "least volume");
  bool listed = false;
  for (const AutoSizeIteration& it : r.iterations) {
    EXPECT_FALSE(it.f >= opt.mu0 && it.f <= opt.mu1);
    listed |= it.voxel_size == r.voxel_size;
  }
  EXPECT_TRUE(listed);
}

// Issue 26's first part: the mirror plane. Cow is symmetric (its best plane's mean distance of
// the reflected surface is measured at 0.0002 of the diagonal); armadillo is not (0.012). A cow
// turned and moved gets the plane turned and moved with it.
TEST(SymmetryPlane, CowIsSymmetricArmadilloIsNotAndThePlaneFollowsAPose) {
  const Mesh cow = load_mesh(cgal_model("cow.off"));
  const SymmetryPlane p = find_symmetry_plane(cow);
  std::printf("cow: mean %.5f, max %.4f of the diagonal\n", p.mean, p.max);
  EXPECT_TRUE(p.symmetric);
  const Mesh armadillo = load_mesh(cgal_model("armadillo.off"));
  const SymmetryPlane a = find_symmetry_plane(armadillo);
  std::printf("armadillo: mean %.5f, max %.4f of the diagonal\n", a.mean, a.max);
  EXPECT_FALSE(a.symmetric);
  const Mat3 r = test::rotation(0.4, -0.3, 1.1);
  const Vec3 t(3, -2, 0.5);
  const SymmetryPlane q = find_symmetry_plane(test::transformed(cow, r, t));
  EXPECT_TRUE(q.symmetric);
  EXPECT_GT(std::abs(q.plane.normal.dot(r * p.plane.normal)), 0.999);  // the same plane, posed
  EXPECT_LT(std::abs((q.plane.point - (r * p.plane.point + t)).dot(q.plane.normal)), 1e-3 * bounding_diagonal(cow.V));
}
