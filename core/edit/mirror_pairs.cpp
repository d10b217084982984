#include "core/edit/mirror_pairs.hpp"

#include <algorithm>
#include <limits>

namespace cagekit {

MirrorPlane axis_mirror_plane(const Points& model, int axis) {
  if (model.rows() == 0) throw Error("a mirror plane needs a model with vertices");
  if (axis < 0 || axis > 2) throw Error("a mirror axis is 0, 1 or 2 (x, y or z)");
  MirrorPlane p;
  p.point = 0.5 * (model.colwise().minCoeff() + model.colwise().maxCoeff()).transpose();
  p.normal = Vec3::Unit(axis);
  return p;
}

std::vector<int> mirror_partners(const Points& cage, const MirrorPlane& plane, double tolerance) {
  // A few hundred vertices: the nearest by a scan is cheaper than building a tree.
  const Eigen::Index n = cage.rows();
  std::vector<int> nearest(size_t(n), -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 image = plane.reflect(cage.row(i).transpose());
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = (cage.row(j).transpose() - image).norm();
      if (d < best) best = d, nearest[size_t(i)] = int(j);
    }
    if (!(best <= tolerance)) nearest[size_t(i)] = -1;
  }
  std::vector<int> partner(size_t(n), -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int j = nearest[size_t(i)];
    if (j >= 0 && nearest[size_t(j)] == int(i)) partner[size_t(i)] = j;
  }
  return partner;
}

int best_mirror_axis(const Points& cage, const Points& model, double tolerance) {
  int best = 0;
  long best_pairs = -1;
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<int> p = mirror_partners(cage, axis_mirror_plane(model, axis), tolerance);
    const long pairs = long(std::count_if(p.begin(), p.end(), [](int v) { return v >= 0; }));
    if (pairs > best_pairs) best = axis, best_pairs = pairs;
  }
  return best;
}

}  // namespace cagekit
