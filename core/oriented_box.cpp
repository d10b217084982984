#include "oriented_box.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace cagekit {

Vec3 OrientedBox::corner(int i) const {
  Vec3 p = center;
  for (int k = 0; k < 3; ++k) p += ((i >> k) & 1 ? 1.0 : -1.0) * half_extents[k] * axes.col(k);
  return p;
}

bool OrientedBox::contains(const Vec3& p, double margin) const {
  const Vec3 local = axes.transpose() * (p - center);
  for (int k = 0; k < 3; ++k)
    if (std::abs(local[k]) > half_extents[k] + margin) return false;
  return true;
}

namespace {

template <class PointAt>
OrientedBox pca_box(size_t n, PointAt point_at) {
  OrientedBox box;
  if (n == 0) return box;
  Vec3 mean = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) mean += point_at(i);
  mean /= static_cast<double>(n);
  Mat3 cov = Mat3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = point_at(i) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
  Mat3 axes;
  // Eigen sorts eigenvalues increasingly: take them in decreasing order.
  for (int k = 0; k < 3; ++k) axes.col(k) = solver.eigenvectors().col(2 - k);
  if (!axes.allFinite()) axes = Mat3::Identity();
  // Fix each axis sign: the third central moment along the axis (skew) is made positive, and
  // where it vanishes, the largest component of the axis.
  for (int k = 0; k < 2; ++k) {
    double skew = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double t = axes.col(k).dot(point_at(i) - mean);
      skew += t * t * t;
    }
    Eigen::Index largest;
    axes.col(k).cwiseAbs().maxCoeff(&largest);
    const double scale = std::max(1e-300, cov.trace());
    const bool flip = std::abs(skew) > 1e-9 * scale * std::sqrt(scale) * static_cast<double>(n)
                          ? skew < 0
                          : axes(largest, k) < 0;
    if (flip) axes.col(k) = -axes.col(k);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 local = axes.transpose() * (point_at(i) - mean);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  box.axes = axes;
  box.center = mean + axes * (0.5 * (lo + hi));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

}  // namespace

OrientedBox pca_oriented_box(const std::vector<Vec3>& points) {
  return pca_box(points.size(), [&](size_t i) { return points[i]; });
}

OrientedBox pca_oriented_box(const Points& points) {
  return pca_box(static_cast<size_t>(points.rows()),
                 [&](size_t i) -> Vec3 { return points.row(static_cast<Eigen::Index>(i)).transpose(); });
}

Mesh box_mesh(const OrientedBox& box, double margin) {
  OrientedBox grown = box;
  grown.half_extents.array() += margin;
  Mesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.V.row(i) = grown.corner(i).transpose();
  // Corner bits: x = 1, y = 2, z = 4. Faces as quads (outward, counter-clockwise).
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5},   // -x, +x
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 2, 3, 1}, {4, 5, 7, 6}};  // -z, +z
  m.F.resize(12, 3);
  for (int q = 0; q < 6; ++q) {
    m.F.row(2 * q) << quads[q][0], quads[q][1], quads[q][2];
    m.F.row(2 * q + 1) << quads[q][0], quads[q][2], quads[q][3];
  }
  return m;
}

}  // namespace cagekit
