#include "core/mesh/unit_scale.hpp"

#include <algorithm>
#include <cmath>

namespace cagekit {

namespace {
double largest_magnitude(const Points& points) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    const double a = std::abs(points.data()[i]);
    if (std::isfinite(a) && a > largest) largest = a;
  }
  return largest;
}
}  // namespace

double unit_scale(const Points& points) { return unit_scale(points, Points()); }

double unit_scale(const Points& a, const Points& b) {
  const double largest = std::max(largest_magnitude(a), largest_magnitude(b));
  if (!(largest > 0.0)) return 1.0;
  int exponent = 0;
  (void)std::frexp(largest, &exponent);  // largest = m 2^exponent, m in [0.5, 1)
  return std::ldexp(1.0, std::clamp(exponent, -1021, 1023));  // a normal, finite double
}

Mesh scaled_down(const Mesh& mesh, double unit) {
  Mesh out = mesh;
  if (unit != 1.0) out.V /= unit;
  return out;
}

}  // namespace cagekit
