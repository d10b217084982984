// Real models of libcgal-demo: every cage must pass every check.
#include <gtest/gtest.h>

#include "core/generate_cage.hpp"
#include "core/mesh_io.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

class RealModel : public ::testing::TestWithParam<std::string> {};

TEST_P(RealModel, AutoSizedCageEnclosesTheModel) {
  const Mesh model = load_mesh(cgal_model(GetParam() + ".off"));
  const CageResult r = generate_cage(model, GenerateOptions{});
  const CageChecks& c = r.evaluation.checks;
  EXPECT_TRUE(c.encloses) << GetParam() << ": " << c.failures();
  EXPECT_EQ(c.vertices_outside, 0);
  EXPECT_LT(r.cage.V.rows(), model.V.rows() / 2);
  EXPECT_GT(r.evaluation.quality, 0.0);
  EXPECT_LE(r.evaluation.quality, 1.0);
  EXPECT_GE(r.evaluation.similarity, 0.0);
  EXPECT_LE(r.evaluation.similarity, 1.0);
  EXPECT_GT(r.evaluation.volume_ratio, 1.0);  // a cage around the model holds more volume

  // Unconverged, with a candidate step over 10% finer than Algorithm 1's pick: both sizes were
  // carried through and the better cage kept.
  const double finest = r.auto_size.finest_candidate;
  bool listed = false;
  for (const auto& it : r.auto_size.iterations) listed |= it.voxel_size == finest;
  EXPECT_TRUE(r.auto_size.converged || listed);
  const bool two = !r.auto_size.converged && finest < r.auto_size.voxel_size / 1.1;
  ASSERT_EQ(r.auto_finalists.size(), two ? 2u : 0u) << GetParam();
  if (two) {
    const SizeFinalist &pick = r.auto_finalists[0], &fine = r.auto_finalists[1];
    EXPECT_EQ(pick.voxel_size, r.auto_size.voxel_size);
    EXPECT_EQ(fine.voxel_size, finest);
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

class PoseStability : public ::testing::TestWithParam<std::string> {};

TEST_P(PoseStability, RotatedAndTranslatedCopyGivesSameGroupsAndParts) {
  const Mesh model = load_mesh(cgal_model(GetParam() + ".off"));
  const double diag = bounding_diagonal(model.V);
  GenerateOptions opt;
  opt.resolution = 24;
  const CageResult a = generate_cage(model, opt);
  const CageResult b = generate_cage(transformed(model, rotation(0.9, -0.4, 2.1), Vec3(3, -2, 5) * diag), opt);
  EXPECT_EQ(a.parts.inner_groups, b.parts.inner_groups);
  EXPECT_EQ(a.parts.broad_parts, b.parts.broad_parts);
  EXPECT_EQ(a.parts.narrow_parts, b.parts.narrow_parts);
  EXPECT_NEAR(a.voxel_size, b.voxel_size, 1e-9 * diag);
  EXPECT_TRUE(b.evaluation.checks.encloses) << b.evaluation.checks.failures();
}

INSTANTIATE_TEST_SUITE_P(CgalData, PoseStability, ::testing::Values("cow", "hand", "armadillo"));
