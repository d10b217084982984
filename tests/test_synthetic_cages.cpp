// Shapes whose decomposition is known: a box, two balls joined by a thin rod, a torus.
#include <gtest/gtest.h>

#include "core/generate/cage_union.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/generate/narrow_part_boxes.hpp"
#include "core/generate/voxelize.hpp"
#include "core/mesh/cage_checks.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

namespace {

CageResult cage_at(const Mesh& m, double voxel_size) {
  GenerateOptions opt;
  opt.voxel_size = voxel_size;
  return generate_cage(m, opt);
}

void expect_encloses(const CageResult& r) {
  const CageChecks& c = r.evaluation.checks;
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.oriented_outward);
  EXPECT_FALSE(c.self_intersecting);
  EXPECT_EQ(c.vertices_outside, 0);
  EXPECT_FALSE(c.surfaces_intersect);
  EXPECT_TRUE(c.encloses) << c.failures();
}

Mesh dumbbell() {
  return concatenate(concatenate(sphere({-2.5, 0, 0}, 1.0), sphere({2.5, 0, 0}, 1.0)),
                     cylinder({-1.8, 0, 0}, {1.8, 0, 0}, 0.08));
}

// A ball with a thin rod bent into an L, of short cylinders (every triangle shorter than 0.2).
Mesh ball_with_bent_rod() {
  auto rod = [](const Vec3& a, const Vec3& b, Mesh m) {
    const int n = 30;
    for (int i = 0; i < n; ++i) m = concatenate(m, cylinder(a + (b - a) * i / n, a + (b - a) * (i + 1) / n, 0.08, 8));
    return m;
  };
  return rod({4, 0, 0}, {4, 3, 0}, rod({1.0, 0, 0}, {4, 0, 0}, sphere({0, 0, 0}, 1.2)));
}

// Volumes of the narrow boxes as split, and of the single box of all narrow voxels unsplit.
std::pair<double, double> split_and_unsplit_volume(const Mesh& m, const VoxelLayers& layers) {
  std::vector<int> whole = layers.parts.narrow_part;
  for (int& p : whole) p = p >= 0 ? 0 : -1;
  int one = 1;
  NarrowSplitOptions no_split;
  no_split.max_parts = 1;
  const std::vector<OrientedBox> unsplit = narrow_part_boxes(m, layers.grid.frame, whole, one, no_split);
  double split = 0.0;
  for (const OrientedBox& b : layers.parts.narrow_boxes) split += 8.0 * b.half_extents.prod();
  return {split, unsplit.size() == 1 ? 8.0 * unsplit[0].half_extents.prod() : 0.0};
}

}  // namespace

TEST(SyntheticCages, BoxIsOneBroadPartWithoutBoxes) {
  const Mesh box = axis_box({0, 0, 0}, {3, 2, 1.5});
  const CageResult r = cage_at(box, 0.25);
  EXPECT_EQ(r.parts.inner_groups, 1);
  EXPECT_EQ(r.parts.broad_parts, 1);
  EXPECT_EQ(r.parts.narrow_parts, 0);
  EXPECT_TRUE(r.parts.narrow_boxes.empty());
  expect_encloses(r);
  // Refinement of a box-shaped hull ends in a box: 8 corners.
  EXPECT_EQ(r.cage.V.rows(), 8);
}

TEST(SyntheticCages, DumbbellHasTwoBroadPartsAndOneNarrowRod) {
  const CageResult r = cage_at(dumbbell(), 0.2);
  EXPECT_EQ(r.parts.broad_parts, 2);
  EXPECT_EQ(r.parts.narrow_parts, 1);
  ASSERT_EQ(r.parts.narrow_boxes.size(), 1u);
  // The rod's box runs along x and is thin.
  const OrientedBox& rod = r.parts.narrow_boxes[0];
  EXPECT_GT(std::abs(rod.axes.col(0).x()), 0.99);
  EXPECT_LT(rod.shortest_edge(), 0.6);
  expect_encloses(r);
}

TEST(SyntheticCages, TorusHasNoBox) {
  const CageResult r = cage_at(torus(2.0, 0.8), 0.2);
  EXPECT_EQ(r.parts.narrow_parts, 0);
  EXPECT_EQ(r.parts.broad_parts, 1);
  expect_encloses(r);
}

// (Voxel counts may differ: the dumbbell is symmetric about its axis, so its PCA frame may turn
// about it; the decomposition must not.)
TEST(SyntheticCages, RotatedAndTranslatedInputGivesSameParts) {
  const Mesh m = dumbbell();
  const CageResult a = cage_at(m, 0.2);
  const CageResult b = cage_at(transformed(m, rotation(0.5, 1.0, -0.3), {100, -40, 7}), 0.2);
  EXPECT_EQ(a.parts.inner_groups, b.parts.inner_groups);
  EXPECT_EQ(a.parts.broad_parts, b.parts.broad_parts);
  EXPECT_EQ(a.parts.narrow_parts, b.parts.narrow_parts);
  expect_encloses(b);
}

TEST(SyntheticCages, NefPathGivesAnEnclosingCageToo) {
  GenerateOptions opt;
  opt.voxel_size = 0.25;
  opt.union_method = UnionMethod::Nef;
  const CageResult r = generate_cage(dumbbell(), opt);
  EXPECT_EQ(r.union_path, "nef");
  expect_encloses(r);
}

// The corefinement path unites parts that are clearly apart in one step: its result must still
// be the union. Parts: a base, three boxes on it apart from each other, one touching another
// face to face (never grouped with it), one bridging two, and a rotated one between them.
TEST(SyntheticCages, UnionOfApartAndOverlappingPartsMatchesNef) {
  std::vector<Mesh> parts = {axis_box({0, 0, 0}, {4, 1, 1}),
                             axis_box({0.2, 0.5, 0.2}, {0.8, 1.5, 0.8}),
                             axis_box({1.2, 0.5, 0.2}, {1.8, 1.5, 0.8}),
                             axis_box({2.2, 0.5, 0.2}, {2.8, 1.5, 0.8}),
                             axis_box({2.8, 0.5, 0.2}, {3.4, 1.5, 0.8}),
                             axis_box({0.5, 1.2, 0.3}, {1.5, 1.4, 0.7})};
  parts.push_back(transformed(axis_box({-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}), rotation(0.3, 0.5, 0.7), {2.0, 1.6, 0.5}));
  const UnionResult corefined = union_meshes(parts, UnionMethod::Corefine);
  const UnionResult nef = union_meshes(parts, UnionMethod::Nef);
  EXPECT_EQ(corefined.path, "corefine");
  const TopologyReport t = check_topology(corefined.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_NEAR(signed_volume(corefined.mesh), signed_volume(nef.mesh), 1e-9);
  // More than the base and less than the sum of the parts: the overlaps are counted once.
  double sum = 0.0;
  for (const Mesh& p : parts) sum += signed_volume(p);
  EXPECT_GT(signed_volume(corefined.mesh), 4.0 + 0.36 * 2.0);
  EXPECT_LT(signed_volume(corefined.mesh), sum - 0.1);
}

TEST(BetterCage, HigherQualityWinsAndNearTiesGoToFewerVertices) {
  EXPECT_TRUE(better_cage(0.60, 90, 0.50, 60));   // 20% higher
  EXPECT_FALSE(better_cage(0.52, 90, 0.50, 60));  // within 5%, more vertices
  EXPECT_TRUE(better_cage(0.49, 50, 0.50, 60));   // within 5%, fewer vertices
  EXPECT_FALSE(better_cage(0.40, 50, 0.50, 60));  // 20% lower
  EXPECT_TRUE(better_cage(0.51, 60, 0.50, 60));   // a tie in vertices: the higher E_c
  EXPECT_FALSE(better_cage(0.50, 60, 0.50, 60));  // no cage is better than itself
  EXPECT_TRUE(better_cage(-0.1, 10, -0.3, 10));   // E_c can be negative (more cage than model vertices)
  // A vertex budget first: within it beats over it; of two over it, the closer wins (armadillo
  // at budget 10 kept a 50-vertex finalist over a 28-vertex one); within it, E_c as before.
  EXPECT_TRUE(better_cage(0.30, 40, 0.60, 58, 45));
  EXPECT_TRUE(better_cage(0.10, 28, 0.50, 50, 10));
  EXPECT_FALSE(better_cage(0.50, 50, 0.10, 28, 10));
  EXPECT_FALSE(better_cage(0.30, 40, 0.60, 30, 45));
}

TEST(SyntheticCages, AutoSizeReportsIterationsAndStaysInCap) {
  GenerateOptions opt;  // auto
  const CageResult r = generate_cage(dumbbell(), opt);
  ASSERT_FALSE(r.auto_size.iterations.empty());
  EXPECT_LE(int(r.auto_size.iterations.size()), opt.auto_size.max_iterations);
  EXPECT_GT(r.voxel_size, 0.0);
  expect_encloses(r);
}

TEST(SyntheticCages, DegenerateModelsAreClearErrors) {
  Mesh flat = axis_box({0, 0, 0}, {1, 1, 1});
  flat.V.col(2).setZero();
  EXPECT_THROW(cage_at(flat, 0.1), Error);
  Mesh point;
  point.V = Points::Zero(1, 3);
  EXPECT_THROW(cage_at(point, 0.1), Error);
  Mesh empty;
  EXPECT_THROW(cage_at(empty, 0.1), Error);
  Mesh bad = axis_box({0, 0, 0}, {1, 1, 1});
  bad.V(0, 0) = std::nan("");
  EXPECT_THROW(cage_at(bad, 0.1), Error);
}

TEST(SyntheticCages, CancelLeavesNothingHalfDone) {
  GenerateOptions opt;
  opt.voxel_size = 0.2;
  int calls = 0;
  EXPECT_THROW(generate_cage(dumbbell(), opt, [&](double, const char*) { return ++calls < 3; }), Cancelled);
  EXPECT_EQ(calls, 3);
}

// Regression (libcgal-demo's prim.off): a file whose faces leave some vertices unused; those
// vertices were not voxelized and ended up outside the cage.
TEST(SyntheticCages, VerticesNoFaceUsesAreEnclosedToo) {
  Mesh m = axis_box({-1, -1, -1}, {1, 1, 1});
  m.V.conservativeResize(m.V.rows() + 3, 3);
  m.V.bottomRows(3) << 2, 2, 2, 3, 2, 2, 3, 3, 3;  // listed in the file, used by no face
  const CageResult r = cage_at(m, 0.25);
  expect_encloses(r);
}

// Regression (sweep: cube.off rotated gave 42 cage vertices, as given 8): a cube's PCA axes are
// arbitrary, so the grid must follow the cube's faces instead.
TEST(SyntheticCages, RotatedCubeStillGetsAnEightVertexCage) {
  const Mesh cube = axis_box({-1, -1, -1}, {1, 1, 1});
  for (const Mat3& R : {rotation(0.3, 0.5, 0.7), rotation(-1.1, 0.2, 2.4)}) {
    const CageResult r = generate_cage(transformed(cube, R, {7, -3, 2}), GenerateOptions{});
    expect_encloses(r);
    EXPECT_EQ(r.cage.V.rows(), 8);
    EXPECT_GT((R.transpose() * r.model_box.axes.col(0)).cwiseAbs().maxCoeff(), 0.999);  // a cube axis
  }
}

// Regression (fuzzer): a closed, self-intersecting model with a face turned the wrong way made
// CGAL's orient_to_bound_a_volume crash while computing E_c.
TEST(SyntheticCages, SelfIntersectingModelWithAFlippedFaceIsEvaluated) {
  Mesh m = concatenate(axis_box({0, 0, 0}, {2, 2, 2}), axis_box({1, 1, 1}, {3, 3, 3}));
  std::swap(m.F(0, 1), m.F(0, 2));
  const CageResult r = cage_at(m, 0.25);
  expect_encloses(r);
  EXPECT_TRUE(std::isfinite(r.evaluation.quality));
}

// A ball with a thin bent rod: the rod is one narrow component shaped like an L, whose single
// box would hold the whole square the L spans; it is split, and every piece's box holds the
// triangles of its voxels.
TEST(SyntheticCages, BentRodIsSplitIntoTighterBoxes) {
  const Mesh m = ball_with_bent_rod();
  const double s = 0.2;
  const VoxelLayers layers = compute_voxel_layers(m, s);
  const Decomposition& d = layers.parts;
  ASSERT_EQ(d.narrow_components, 1);
  EXPECT_GE(d.narrow_parts, 2);
  const auto [split_volume, unsplit_volume] = split_and_unsplit_volume(m, layers);
  EXPECT_LT(split_volume, 0.5 * unsplit_volume);
  // Every triangle overlapping a narrow voxel lies in that voxel's part's box.
  const VoxelFrame& frame = layers.grid.frame;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Vec3 a = vertex(m, m.F(f, 0)), b = vertex(m, m.F(f, 1)), c = vertex(m, m.F(f, 2));
    for_each_overlapped_voxel(frame, a, b, c, [&](int i, int j, int k) {
      const int p = d.narrow_part[size_t(frame.index(i, j, k))];
      if (p < 0) return;
      const OrientedBox& box = d.narrow_boxes[size_t(p)];
      EXPECT_TRUE(box.contains(a, 1e-9) && box.contains(b, 1e-9) && box.contains(c, 1e-9)) << "face " << f;
    });
  }
  const CageResult r = cage_at(m, s);
  expect_encloses(r);
  // The partial cages' boxes (margin added, corners snapped) strictly hold the tight boxes.
  ASSERT_EQ(r.partial.boxes.size(), r.parts.narrow_boxes.size());
  for (size_t b = 0; b < r.partial.boxes.size(); ++b) {
    Points corners(8, 3);
    for (int c = 0; c < 8; ++c) corners.row(c) = r.parts.narrow_boxes[b].corner(c).transpose();
    EXPECT_EQ(count_points_not_inside(grid_to_world(r.grid.frame, r.partial.boxes[b]), corners), 0) << "box " << b;
  }
}

// A plate only two s_f thick has no inner voxel at s_f: the auto search goes finer until it
// finds broad parts, rather than caging the plate with one box.
// Stretched along its legs, the rod's triangles are longer than a voxel (as in a model scaled
// along one axis, or a CAD part): it is still split, because its pieces' boxes hold much less.
TEST(SyntheticCages, StretchedBentRodIsStillSplit) {
  const Mesh m = transformed(ball_with_bent_rod(), Vec3(3.0, 3.0, 1.0).asDiagonal(), Vec3::Zero());
  const double s = 0.2;
  int long_sides = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    long_sides += (vertex(m, m.F(f, 1)) - vertex(m, m.F(f, 0))).norm() > s ||
                  (vertex(m, m.F(f, 2)) - vertex(m, m.F(f, 1))).norm() > s ||
                  (vertex(m, m.F(f, 0)) - vertex(m, m.F(f, 2))).norm() > s;
  ASSERT_GT(long_sides, m.F.rows() / 10);  // the rule for fine triangles does not apply
  const VoxelLayers layers = compute_voxel_layers(m, s);
  ASSERT_EQ(layers.parts.narrow_components, 1);
  EXPECT_GE(layers.parts.narrow_parts, 2);
  const auto [split_volume, unsplit_volume] = split_and_unsplit_volume(m, layers);
  EXPECT_LT(split_volume, NarrowSplitOptions{}.max_split_volume * unsplit_volume);
  expect_encloses(cage_at(m, s));
}

TEST(SyntheticCages, AutoSizeFindsBroadPartsInAThinPlate) {
  const Mesh plate = axis_box({0, 0, 0}, {10, 10, 0.3});
  const CageResult r = generate_cage(plate, GenerateOptions{});
  EXPECT_GT(r.grid.count(VoxelClass::Inner), 0);
  EXPECT_GE(r.parts.broad_parts, 1);
  EXPECT_LT(r.voxel_size, 0.15);
  expect_encloses(r);
}

// A ball: the inflated convex hull, refined, makes a better cage than the voxel staircase and
// replaces it; turned off, the voxel cage stays. Both enclose.
TEST(SyntheticCages, BallTakesTheConvexHullCage) {
  const Mesh ball = sphere({0, 0, 0}, 1.0, 2);  // 162 vertices, like the CGAL data's sphere.off
  GenerateOptions opt;
  opt.voxel_size = 0.1;
  opt.tighten = false;  // the method's own choice (tightening has tests of its own)
  const CageResult hull = generate_cage(ball, opt);
  opt.try_convex_hull = false;
  const CageResult voxels = generate_cage(ball, opt);
  EXPECT_EQ(hull.cage_source, "convex hull");
  EXPECT_EQ(voxels.cage_source, "voxels");
  EXPECT_GT(hull.evaluation.quality, voxels.evaluation.quality);
  // The report's E_c is the returned cage's (computed in the model box's frame, so equal to
  // rounding: about 1e-15).
  EXPECT_NEAR(hull.evaluation.quality, cage_quality(hull.cage, ball), 1e-12);
  expect_encloses(hull);
  expect_encloses(voxels);
}

// A model with limbs keeps the method's cage: its hull would hold far more than the model.
TEST(SyntheticCages, DumbbellKeepsTheVoxelCage) {
  GenerateOptions opt;
  opt.voxel_size = 0.2;
  opt.tighten = false;  // the method's own choice
  const CageResult r = generate_cage(dumbbell(), opt);
  EXPECT_EQ(r.cage_source, "voxels");
}

TEST(MeshTopology, CountsBordersNonManifoldEdgesAndVertices) {
  Mesh tet;  // outward oriented
  tet.V.resize(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.F.resize(4, 3);
  tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  const TopologyReport t = check_topology(tet);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 1);
  EXPECT_GT(signed_volume(tet), 0.0);

  Mesh flipped = tet;  // one face against its neighbours
  std::swap(flipped.F(0, 1), flipped.F(0, 2));
  const TopologyReport f = check_topology(flipped);
  EXPECT_TRUE(f.closed && f.manifold);
  EXPECT_FALSE(f.oriented);

  Mesh open = tet;  // a face missing: its three edges are border edges
  open.F.conservativeResize(3, 3);
  const TopologyReport o = check_topology(open);
  EXPECT_FALSE(o.closed);
  EXPECT_EQ(o.border_edges, 3);
  EXPECT_TRUE(o.manifold);

  Mesh bowtie;  // two tetrahedra sharing only vertex 0: one non-manifold vertex
  bowtie.V.resize(7, 3);
  bowtie.V.topRows(4) = tet.V;
  bowtie.V.bottomRows(3) = -tet.V.bottomRows(3);
  bowtie.F.resize(8, 3);
  bowtie.F.topRows(4) = tet.F;
  bowtie.F.bottomRows(4) << 0, 4, 5, 0, 6, 4, 0, 5, 6, 4, 6, 5;
  const TopologyReport b = check_topology(bowtie);
  EXPECT_TRUE(b.closed);
  EXPECT_EQ(b.nonmanifold_vertices, 1);
  EXPECT_EQ(b.nonmanifold_edges, 0);
  EXPECT_FALSE(b.manifold);
  EXPECT_EQ(b.components, 2);

  Mesh fin = tet;  // a third face on edge (1, 2): one non-manifold edge
  fin.V.conservativeResize(5, 3);
  fin.V.row(4) << 1, 1, -1;
  fin.F.conservativeResize(5, 3);
  fin.F.row(4) << 1, 2, 4;
  const TopologyReport n = check_topology(fin);
  EXPECT_EQ(n.nonmanifold_edges, 1);
  EXPECT_FALSE(n.closed || n.manifold || n.oriented);
}

// The checks find what is wrong and count it exactly: a cage that cuts through the model, a
// cage around one of two balls, a stray point outside (the count against a test of every vertex).
TEST(CageChecks, FailingCagesAreFoundAndCountedExactly) {
  const Mesh ball = sphere({0, 0, 0}, 1.0, 3), far_ball = sphere({5, 0, 0}, 1.0, 2);
  const Mesh around = axis_box({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5});
  {  // through the ball: the surfaces meet
    const Mesh small = axis_box({-0.8, -0.8, -0.8}, {0.8, 0.8, 0.8});
    const CageChecks c = check_cage(small, ball);
    EXPECT_TRUE(c.surfaces_intersect);
    EXPECT_EQ(c.vertices_outside, count_points_not_inside(small, ball.V));
    EXPECT_GT(c.vertices_outside, 0);
    EXPECT_FALSE(c.encloses);
  }
  {  // around one ball of two: every vertex of the other is outside, none of the first
    const Mesh two = concatenate(ball, far_ball);
    const CageChecks c = check_cage(around, two);
    EXPECT_FALSE(c.surfaces_intersect);
    EXPECT_EQ(c.vertices_outside, far_ball.V.rows());
    EXPECT_EQ(c.vertices_outside, count_points_not_inside(around, two.V));
    EXPECT_FALSE(c.encloses);
  }
  {  // a loose vertex outside, and one inside
    Mesh stray = ball;
    stray.V.conservativeResize(ball.V.rows() + 2, 3);
    stray.V.row(ball.V.rows()) << 3, 0, 0;
    stray.V.row(ball.V.rows() + 1) << 0.2, 0, 0;
    const CageChecks c = check_cage(around, stray);
    EXPECT_EQ(c.vertices_outside, 1);
    EXPECT_FALSE(c.encloses);
    stray.V.row(ball.V.rows()) << 0.1, 0.1, 0;
    EXPECT_TRUE(check_cage(around, stray).encloses);
  }
  {  // a single model triangle poking through a cage face, its corners all inside but one
    Mesh poke = ball;
    poke.V.conservativeResize(ball.V.rows() + 3, 3);
    const int n = int(ball.V.rows());
    poke.V.row(n) << 1.2, 0, 0;
    poke.V.row(n + 1) << 1.2, 0.1, 0;
    poke.V.row(n + 2) << 1.7, 0, 0.1;
    poke.F.conservativeResize(ball.F.rows() + 1, 3);
    poke.F.row(ball.F.rows()) << n, n + 1, n + 2;
    const CageChecks c = check_cage(around, poke);
    EXPECT_TRUE(c.surfaces_intersect);
    EXPECT_EQ(c.vertices_outside, 1);
  }
}

// The 8 corners of the unit cube as a point cloud: each point's small cube cage collapses to a
// tetrahedron. Refinement runs in grid coordinates and the mapping back to world coordinates
// rounds: at 10 of 30 sizes from 0.03 to 0.28, a point ended exactly on its tetrahedron's edge or
// face in world coordinates (not strictly inside) before loose points were held with a margin.
TEST(SyntheticCages, PointCloudCornersStayStrictlyInsideAtEverySize) {
  Mesh points;
  points.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) points.V.row(i) = Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1).transpose();
  for (const double s : {0.0913, 0.1, 0.1291, 0.05, 0.0333, 0.0748, 0.163, 0.2}) {
    const CageResult r = cage_at(points, s);
    EXPECT_EQ(r.evaluation.checks.vertices_outside, 0) << "voxel " << s;
    EXPECT_TRUE(r.evaluation.checks.encloses) << "voxel " << s << ": " << r.evaluation.checks.failures();
  }
}
