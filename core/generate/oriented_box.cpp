#include "core/generate/oriented_box.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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
void mean_and_covariance(size_t n, PointAt point_at, Vec3& mean, Mat3& cov) {
  mean = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) mean += point_at(i);
  mean /= static_cast<double>(n);
  cov = Mat3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = point_at(i) - mean;
    cov += d * d.transpose();
  }
}

// The tight box of the points in the frame `axes` (orthonormal columns), its axes reordered by
// decreasing extent and their signs fixed: the third central moment along each axis (skew) made
// positive, and where it vanishes, the largest component of the axis.
template <class PointAt>
OrientedBox box_in_frame(size_t n, PointAt point_at, Mat3 axes, const Vec3& mean, double scale) {
  auto extents = [&](const Mat3& a, Vec3& lo, Vec3& hi) {
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (size_t i = 0; i < n; ++i) {
      const Vec3 local = a.transpose() * (point_at(i) - mean);
      lo = lo.cwiseMin(local);
      hi = hi.cwiseMax(local);
    }
  };
  Vec3 lo, hi;
  extents(axes, lo, hi);
  int order[3] = {0, 1, 2};
  std::stable_sort(order, order + 3, [&](int x, int y) { return hi[x] - lo[x] > hi[y] - lo[y]; });
  const Mat3 unsorted = axes;
  for (int k = 0; k < 3; ++k) axes.col(k) = unsorted.col(order[k]);
  double skews[2] = {0.0, 0.0};  // both in one pass, each summed in point order
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = point_at(i) - mean;
    for (int k = 0; k < 2; ++k) {
      const double t = axes.col(k).dot(d);
      skews[k] += t * t * t;
    }
  }
  for (int k = 0; k < 2; ++k) {
    const double skew = skews[k];
    Eigen::Index largest;
    axes.col(k).cwiseAbs().maxCoeff(&largest);
    scale = std::max(1e-300, scale);
    const bool flip = std::abs(skew) > 1e-9 * scale * std::sqrt(scale) * static_cast<double>(n)
                          ? skew < 0
                          : axes(largest, k) < 0;
    if (flip) axes.col(k) = -axes.col(k);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  extents(axes, lo, hi);
  OrientedBox box;
  box.axes = axes;
  box.center = mean + axes * (0.5 * (lo + hi));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

template <class PointAt>
OrientedBox pca_box(size_t n, PointAt point_at) {
  if (n == 0) return OrientedBox();
  Vec3 mean;
  Mat3 cov;
  mean_and_covariance(n, point_at, mean, cov);
  Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
  Mat3 axes = solver.eigenvectors();
  if (!axes.allFinite()) axes = Mat3::Identity();
  return box_in_frame(n, point_at, axes, mean, cov.trace());
}

}  // namespace

OrientedBox pca_oriented_box(const std::vector<Vec3>& points) {
  return pca_box(points.size(), [&](size_t i) { return points[i]; });
}

OrientedBox pca_oriented_box(const Points& points) {
  return pca_box(static_cast<size_t>(points.rows()),
                 [&](size_t i) -> Vec3 { return points.row(static_cast<Eigen::Index>(i)).transpose(); });
}

OrientedBox model_oriented_box(const Mesh& model) {
  const size_t n = size_t(model.V.rows());
  auto point_at = [&](size_t i) -> Vec3 { return model.V.row(Eigen::Index(i)).transpose(); };
  const OrientedBox pca = pca_box(n, point_at);
  if (n == 0 || model.F.rows() == 0) return pca;
  Vec3 mean;
  Mat3 cov;
  mean_and_covariance(n, point_at, mean, cov);
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvalues();  // increasing
  const bool ambiguous = ev[1] > 0.8 * ev[2] || ev[0] > 0.8 * ev[1];
  if (!ambiguous) return pca;
  // Faces as (area, unit normal); candidate frames from the normals of the largest faces (first
  // in file order among equals). Areas are compared in steps of 1e-6 of the largest: a rotation
  // changes them by rounding, which must not reorder faces of equal area.
  std::vector<std::pair<double, Vec3>> faces;
  double largest_area = 0.0, total_area = 0.0;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f) {
    const Vec3 a = point_at(size_t(model.F(f, 0))), b = point_at(size_t(model.F(f, 1))),
               c = point_at(size_t(model.F(f, 2)));
    const Vec3 nrm = (b - a).cross(c - a);
    if (nrm.norm() > 0) faces.emplace_back(nrm.norm(), nrm.normalized());
    largest_area = std::max(largest_area, nrm.norm());
    total_area += nrm.norm();
  }
  std::vector<size_t> by_area(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) by_area[i] = i;
  auto area_step = [&](size_t i) { return std::round(faces[i].first / largest_area * 1e6); };
  std::stable_sort(by_area.begin(), by_area.end(), [&](size_t x, size_t y) { return area_step(x) > area_step(y); });
  std::vector<Vec3> normals;
  for (size_t i : by_area) {
    bool distinct = true;
    for (const Vec3& m : normals) distinct &= std::abs(m.dot(faces[i].second)) < 0.999;
    if (distinct) normals.push_back(faces[i].second);
    if (normals.size() == 8) break;
  }
  struct Candidate {
    Mat3 frame;
    double volume, aligned;  // box volume; share of the surface area facing along an axis
  };
  auto candidate = [&](const Mat3& frame) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (size_t v = 0; v < n; ++v) {
      const Vec3 local = frame.transpose() * (point_at(v) - mean);
      lo = lo.cwiseMin(local);
      hi = hi.cwiseMax(local);
    }
    double aligned = 0.0;
    for (const auto& [area, nrm] : faces)
      if ((frame.transpose() * nrm).cwiseAbs().maxCoeff() > 0.999) aligned += area;
    return Candidate{frame, (0.5 * (hi - lo)).prod(), aligned / total_area};
  };
  std::vector<Candidate> candidates = {candidate(pca.axes)};
  for (size_t i = 0; i < normals.size(); ++i)
    for (size_t j = i + 1; j < normals.size(); ++j) {
      if (std::abs(normals[i].dot(normals[j])) > 0.95) continue;
      Mat3 frame;
      frame.col(0) = normals[i];
      frame.col(1) = (normals[j] - normals[j].dot(normals[i]) * normals[i]).normalized();
      frame.col(2) = frame.col(0).cross(frame.col(1));
      candidates.push_back(candidate(frame));
    }
  // A model whose faces mostly face along some frame's axes (a machined part, a cross): the
  // grid follows the frame that aligns the most area (the least volume among those within 1%
  // of it). Otherwise the least volume, the PCA frame kept unless another is 2% smaller.
  size_t best = 0;
  double most_aligned = 0.0;
  for (const Candidate& c : candidates) most_aligned = std::max(most_aligned, c.aligned);
  if (most_aligned >= 0.5) {
    best = candidates.size();
    for (size_t i = 0; i < candidates.size(); ++i)
      if (candidates[i].aligned >= most_aligned - 0.01 &&
          (best == candidates.size() || candidates[i].volume < 0.98 * candidates[best].volume))
        best = i;
  } else {
    for (size_t i = 1; i < candidates.size(); ++i)
      if (candidates[i].volume < 0.98 * candidates[best].volume) best = i;
  }
  return best == 0 ? pca : box_in_frame(n, point_at, candidates[best].frame, mean, cov.trace());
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
