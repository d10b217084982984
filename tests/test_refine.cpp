#include <gtest/gtest.h>

#include <random>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/generate/partial_cages.hpp"
#include "core/generate/refine.hpp"
#include "core/generate/voxelize.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

namespace {

// The partial cages of a unit ball at voxel size 0.2 (grid coordinates): one voxel hull.
PartialCages ball_partial_cages() {
  const Mesh ball = sphere({0, 0, 0}, 1.0, 3);
  const VoxelGrid g = voxelize(ball, make_voxel_frame(pca_oriented_box(ball.V), 0.2));
  return build_partial_cages(g, decompose(ball, g));
}

}  // namespace

TEST(MergeCoplanarFaces, KeepsTheVolumeExactlyAndRemovesFlatVertices) {
  // The voxel hull of a ball: a staircase of unit squares with exact integer corners.
  const PartialCages p = ball_partial_cages();
  RefineStats stats;
  const Mesh merged = merge_coplanar_faces(p.voxel_hull, 1e-9, &stats);
  EXPECT_GT(stats.coplanar_merges, 0);
  EXPECT_LT(merged.V.rows(), p.voxel_hull.V.rows() / 2);
  EXPECT_DOUBLE_EQ(signed_volume(merged), signed_volume(p.voxel_hull));
  const TopologyReport t = check_topology(merged);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
}

TEST(MergeCloseVertices, NeverLetsTheCageMeetTheModel) {
  // A cage hugging a ball closely: collapsing its edges would cut into the ball.
  const Mesh ball = sphere({0, 0, 0}, 1.0, 2);
  const Mesh cage = sphere({0, 0, 0}, 1.08, 2);
  ASSERT_TRUE(check_cage(cage, ball).encloses);
  const ModelClearance clearance(ball);
  RefineStats stats;
  const Mesh refined = merge_close_vertices(cage, 0.5, clearance, &stats);
  EXPECT_GT(stats.refused, 0);
  const CageChecks c = check_cage(refined, ball);
  EXPECT_TRUE(c.encloses) << c.failures();
}

TEST(SimplifyCage, NeverLetsTheCageMeetTheModel) {
  const Mesh ball = sphere({0, 0, 0}, 1.0, 2);
  const Mesh cage = sphere({0, 0, 0}, 1.08, 3);
  ASSERT_TRUE(check_cage(cage, ball).encloses);
  const ModelClearance clearance(ball);
  RefineStats stats;
  const Mesh refined = simplify_cage(cage, 0.5, clearance, &stats);
  EXPECT_GT(stats.refused, 0);
  EXPECT_LT(refined.V.rows(), cage.V.rows());
  const CageChecks c = check_cage(refined, ball);
  EXPECT_TRUE(c.encloses) << c.failures();
}

TEST(SimplifyCage, ZeroErrorKeepsTheVoxelHull) {
  // The voxel hull of a ball (grid coordinates) around a tiny model at its centre: a zero
  // error bound allows only collapses that keep every face plane.
  const PartialCages p = ball_partial_cages();
  const Vec3 centre = p.voxel_hull.V.colwise().mean().transpose();
  const Mesh tiny = sphere(centre, 0.1, 1);
  const ModelClearance clearance(tiny);
  const Mesh refined = simplify_cage(p.voxel_hull, 1e-9, clearance);
  EXPECT_LT(refined.V.rows(), p.voxel_hull.V.rows() / 2);
  EXPECT_DOUBLE_EQ(signed_volume(refined), signed_volume(p.voxel_hull));
  // The refined faces lie on the hull: their centres are inside the hull grown by 1e-6.
  Points centres(refined.F.rows(), 3);
  for (Eigen::Index f = 0; f < refined.F.rows(); ++f)
    centres.row(f) = (refined.V.row(refined.F(f, 0)) + refined.V.row(refined.F(f, 1)) + refined.V.row(refined.F(f, 2))) / 3.0;
  Mesh grown = p.voxel_hull;  // the hull scaled by 1e-6 about its centre: boundary points count
  grown.V = ((grown.V.rowwise() - centre.transpose()) * (1.0 + 1e-6)).rowwise() + centre.transpose();
  EXPECT_EQ(count_points_not_inside(grown, centres), 0);
  EXPECT_TRUE(check_cage(refined, tiny).encloses);
}

TEST(SimplifyCage, PrefersCuttingInwardsToFillingOut) {
  // A ball's voxel hull is a staircase: collapses cut its convex steps (inwards) or fill its
  // concave ones (outwards). Inward distances weigh less, so the cage loses volume.
  const PartialCages p = ball_partial_cages();
  const Vec3 centre = p.voxel_hull.V.colwise().mean().transpose();
  const ModelClearance clearance(sphere(centre, 0.1, 1));
  const Mesh refined = simplify_cage(p.voxel_hull, 0.8, clearance);  // grid units: voxels
  EXPECT_LT(signed_volume(refined), 0.97 * signed_volume(p.voxel_hull));  // symmetric: no change
  EXPECT_TRUE(check_cage(refined, sphere(centre, 0.1, 1)).encloses);
}

TEST(MergeCloseVertices, CollapsesFreelyWhenNothingIsNear) {
  const Mesh tiny = sphere({0, 0, 0}, 0.1, 1);
  const Mesh cage = sphere({0, 0, 0}, 2.0, 2);
  const ModelClearance clearance(tiny);
  RefineStats stats;
  const Mesh refined = merge_close_vertices(cage, 1.0, clearance, &stats);
  EXPECT_GT(stats.close_merges, 0);
  EXPECT_LT(refined.V.rows(), cage.V.rows());
  EXPECT_TRUE(check_cage(refined, tiny).encloses);
}

TEST(ModelClearance, DetectsModelInsideAndOnTheSweptRegion) {
  const Mesh ball = sphere({0, 0, 0}, 0.2, 1);
  const ModelClearance c(ball);
  // A tetrahedron holding the whole ball (no surface crossing) is not clear.
  EXPECT_FALSE(c.hull_is_clear({-5, -5, -5}, {5, -5, -5}, {0, 5, -5}, {0, 0, 5}));
  EXPECT_TRUE(c.hull_is_clear({1, 1, 1}, {2, 1, 1}, {1, 2, 1}, {1, 1, 2}));
  // A flat quad through the ball's centre.
  EXPECT_FALSE(c.hull_is_clear({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
}

TEST(ModelClearance, WitnessChangesNoAnswer) {
  // Random fans around a ball's surface, queried as refinement does (one witness carried from
  // query to query): each answer equals the answer without a witness.
  const Mesh ball = sphere({0, 0, 0}, 1.0, 3);
  const ModelClearance c(ball);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  uint32_t witness = ModelClearance::kNoWitness;
  int refused = 0, clear = 0, refused_with_witness_set = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = random_vec().normalized() * (1.0 + 0.15 * (u(rng) + 1.0));
    const Vec3 q = p + 0.3 * random_vec();
    std::vector<std::array<Vec3, 2>> fan;
    for (int k = 0; k < 5; ++k) fan.push_back({p + 0.3 * random_vec(), p + 0.3 * random_vec()});
    const bool had_witness = witness != ModelClearance::kNoWitness;
    const bool expected = c.fan_is_clear(p, q, fan);
    ASSERT_EQ(c.fan_is_clear(p, q, fan, &witness), expected) << "query " << i;
    (expected ? clear : refused)++;
    refused_with_witness_set += !expected && had_witness;
  }
  // Both answers occur, and refusals were made with a witness from an earlier query.
  EXPECT_GT(refused, 200);
  EXPECT_GT(clear, 200);
  EXPECT_GT(refused_with_witness_set, 100);
  EXPECT_NE(witness, ModelClearance::kNoWitness);
}
