#include "core/edit/soft_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagekit {

double falloff_weight(Falloff falloff, double r) {
  if (!(r < 1.0)) return 0.0;
  const double x = std::max(0.0, 1.0 - r);  // 1 at the selection, 0 at the radius
  switch (falloff) {
    case Falloff::Linear: return x;
    case Falloff::Sharp: return x * x;
    case Falloff::Smooth: break;
  }
  return x * x * (3.0 - 2.0 * x);
}

std::vector<double> soft_selection_weights(const Points& points, const std::vector<char>& selected, double radius,
                                           Falloff falloff) {
  const Eigen::Index n = points.rows();
  std::vector<double> w(size_t(n), 0.0);
  std::vector<Eigen::Index> chosen;
  for (Eigen::Index i = 0; i < n && size_t(i) < selected.size(); ++i)
    if (selected[size_t(i)]) chosen.push_back(i), w[size_t(i)] = 1.0;
  if (!(radius > 0.0) || chosen.empty()) return w;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (w[size_t(i)] == 1.0) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index j : chosen) nearest = std::min(nearest, (points.row(i) - points.row(j)).norm());
    w[size_t(i)] = falloff_weight(falloff, nearest / radius);
  }
  return w;
}

}  // namespace cagekit
