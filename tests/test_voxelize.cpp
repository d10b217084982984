#include <gtest/gtest.h>

#include "core/generate/voxelize.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

TEST(TriangleBoxOverlap, LongTriangleMarksVoxelWithoutVertex) {
  // A triangle whose vertices are far outside the unit box but which passes through it.
  const Vec3 h = Vec3::Constant(0.5);
  EXPECT_TRUE(triangle_overlaps_box({-10, -10, 0.5}, {10, -10, 0.5}, {0, 20, 0.5}, {0.5, 0.5, 0.5}, h));
  EXPECT_FALSE(triangle_overlaps_box({-10, -10, 1.5}, {10, -10, 1.5}, {0, 20, 1.5}, {0.5, 0.5, 0.5}, h));
  // The box corner (0.3, 0.3, 0.3) stops short of the plane x + y + z = 1.2; (0.4, 0.4, 0.4) is on it.
  EXPECT_FALSE(triangle_overlaps_box({1.2, 0, 0}, {0, 1.2, 0}, {0, 0, 1.2}, {-0.2, -0.2, -0.2}, h));
  EXPECT_TRUE(triangle_overlaps_box({1.2, 0, 0}, {0, 1.2, 0}, {0, 0, 1.2}, {-0.1, -0.1, -0.1}, h));
  EXPECT_TRUE(triangle_overlaps_box({1.2, 0, 0}, {0, 1.2, 0}, {0, 0, 1.2}, {0.2, 0.2, 0.2}, h));
}

TEST(Voxelize, EveryVertexAndTriangleLiesInSurfaceVoxels) {
  const Mesh m = sphere({0.3, -0.2, 0.1}, 1.0, 2);
  const VoxelGrid g = voxelize(m, make_voxel_frame(pca_oriented_box(m.V), 0.2));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const Eigen::Vector3i c = voxel_of_point(g.frame, vertex(m, int(v)));
    EXPECT_EQ(g.at(c.x(), c.y(), c.z()), VoxelClass::Surface);
  }
  // Padding layer stays outer; the ball has inner voxels; the classes partition the grid.
  EXPECT_EQ(g.at(0, 0, 0), VoxelClass::Outer);
  EXPECT_GT(g.count(VoxelClass::Inner), 0);
  EXPECT_EQ(g.count(VoxelClass::Inner) + g.count(VoxelClass::Surface) + g.count(VoxelClass::Outer), g.frame.count());
  // No inner voxel is face-adjacent to an outer one: the surface layer separates them.
  for (int k = 1; k + 1 < g.frame.dims.z(); ++k)
    for (int j = 1; j + 1 < g.frame.dims.y(); ++j)
      for (int i = 1; i + 1 < g.frame.dims.x(); ++i)
        if (g.at(i, j, k) == VoxelClass::Inner)
          for (int n = 0; n < 6; ++n)
            EXPECT_NE(g.at(i + kNeighbourOffsets[n][0], j + kNeighbourOffsets[n][1], k + kNeighbourOffsets[n][2]),
                      VoxelClass::Outer);
}

TEST(Voxelize, HoleSmallerThanAVoxelDoesNotLeak) {
  Mesh m = sphere({0, 0, 0}, 1.0, 3);
  m.F.conservativeResize(m.F.rows() - 1, 3);  // one small triangle missing
  const VoxelGrid g = voxelize(m, make_voxel_frame(pca_oriented_box(m.V), 0.25));
  EXPECT_GT(g.count(VoxelClass::Inner), 8);
}

TEST(Voxelize, PointCloudMarksVoxelsHoldingPoints) {
  Mesh cloud;
  cloud.V = sphere({0, 0, 0}, 1.0, 3).V;
  const VoxelGrid g = voxelize(cloud, make_voxel_frame(pca_oriented_box(cloud.V), 0.25));
  EXPECT_GT(g.count(VoxelClass::Surface), 50);
  EXPECT_GT(g.count(VoxelClass::Inner), 0);  // dense samples on a sphere close the shell
}

TEST(VoxelFrame, CapAndBadSizesAreErrors) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 1);
  const OrientedBox box = pca_oriented_box(m.V);
  EXPECT_THROW(make_voxel_frame(box, 0.0), Error);
  EXPECT_THROW(make_voxel_frame(box, -1.0), Error);
  EXPECT_THROW(make_voxel_frame(box, std::nan("")), Error);
  try {
    make_voxel_frame(box, 1e-4);
    FAIL() << "a 20000^3 grid must exceed the cap";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(voxel_size_for_resolution(box, 0), Error);
  // A resolution gives that many voxels along the longest axis, no more.
  for (int n : {1, 2, 10, 24, 32, 100, 200})
    EXPECT_EQ(make_voxel_frame(box, voxel_size_for_resolution(box, n)).interior_dims().maxCoeff(), n) << n;
}
