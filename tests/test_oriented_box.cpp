#include <gtest/gtest.h>

#include "core/generate/oriented_box.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

TEST(OrientedBox, ContainsAllPointsWithOrthonormalRightHandedAxes) {
  const Mesh m = transformed(axis_box({0, 0, 0}, {4, 2, 1}), rotation(0.3, 0.7, -0.2), {5, -3, 2});
  const OrientedBox b = pca_oriented_box(m.V);
  EXPECT_NEAR((b.axes.transpose() * b.axes - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.axes.determinant(), 1.0, 1e-12);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) EXPECT_TRUE(b.contains(vertex(m, int(i)), 1e-9));
  // A box's PCA box is the box itself: extents 4, 2, 1 in decreasing order.
  EXPECT_NEAR(b.half_extents[0], 2.0, 1e-9);
  EXPECT_NEAR(b.half_extents[1], 1.0, 1e-9);
  EXPECT_NEAR(b.half_extents[2], 0.5, 1e-9);
}

TEST(OrientedBox, RotatingTheInputRotatesTheBox) {
  // An asymmetric point set (skewed along every axis) so that axis signs are determined.
  Mesh m = concatenate(sphere({0, 0, 0}, 1.0, 2), sphere({2.5, 0.8, 0.3}, 0.4, 2));
  m = transformed(m, Eigen::Vector3d(2.0, 1.0, 0.6).asDiagonal().toDenseMatrix(), Vec3::Zero());
  const Mat3 R = rotation(0.4, -1.1, 2.0);
  const OrientedBox a = pca_oriented_box(m.V);
  const OrientedBox b = pca_oriented_box(transformed(m, R, {1, 2, 3}).V);
  EXPECT_NEAR((b.half_extents - a.half_extents).norm(), 0.0, 1e-9);
  EXPECT_NEAR((b.axes - R * a.axes).norm(), 0.0, 1e-9);
  EXPECT_NEAR((b.center - (R * a.center + Vec3(1, 2, 3))).norm(), 0.0, 1e-9);
}

TEST(OrientedBox, BoxMeshIsOutwardAndGrownByTheMargin) {
  OrientedBox b;
  b.half_extents = {1, 2, 3};
  const Mesh m = box_mesh(b, 0.5);
  double volume = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    volume += vertex(m, m.F(f, 0)).dot(vertex(m, m.F(f, 1)).cross(vertex(m, m.F(f, 2)))) / 6.0;
  EXPECT_NEAR(volume, 3.0 * 5.0 * 7.0, 1e-9);
}

// A model whose PCA leaves two axes ambiguous (equal variances): PCA's turn about the third is
// set by rounding, so the box of a rotated copy used to be another box. A cross of two equal
// bars has its faces along the bars: its box follows them, in any pose.
TEST(OrientedBox, AmbiguousModelBoxRotatesWithTheModel) {
  const Mesh cross = concatenate(axis_box({-3, -0.5, -0.25}, {3, 0.5, 0.25}), axis_box({-0.5, -3, -0.25}, {0.5, 3, 0.25}));
  for (const Mat3& R : {Mat3(Mat3::Identity()), rotation(0.4, -1.1, 2.0), rotation(2.9, 0.3, -0.7)}) {
    const OrientedBox b = model_oriented_box(transformed(cross, R, {1e3, -2e3, 5e2}));
    // 6 x 6 x 0.5, not the 45-degree square of least area, nor a turn in between.
    EXPECT_NEAR(b.half_extents[0], 3.0, 1e-9);
    EXPECT_NEAR(b.half_extents[1], 3.0, 1e-9);
    EXPECT_NEAR(b.half_extents[2], 0.25, 1e-9);
    for (int k = 0; k < 3; ++k)  // each axis along a bar or across both
      EXPECT_NEAR((R.transpose() * b.axes.col(k)).cwiseAbs().maxCoeff(), 1.0, 1e-9);
  }
}
