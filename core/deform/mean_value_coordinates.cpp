#include "core/deform/mean_value_coordinates.hpp"

#include <cmath>

namespace cagekit {

Eigen::VectorXd mean_value_coordinates(const Mesh& cage, const Vec3& x) {
  const int n = int(cage.V.rows());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  const double vertex_eps = 1e-12 * bounding_diagonal(cage.V);
  std::vector<double> d(static_cast<size_t>(n));
  std::vector<Vec3> u(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    const Vec3 diff = vertex(cage, j) - x;
    d[size_t(j)] = diff.norm();
    if (d[size_t(j)] <= vertex_eps) {  // x at a cage vertex
      w[j] = 1.0;
      return w;
    }
    u[size_t(j)] = diff / d[size_t(j)];
  }
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) {
    const int id[3] = {cage.F(f, 0), cage.F(f, 1), cage.F(f, 2)};
    double theta[3], c[3], s[3];
    for (int k = 0; k < 3; ++k) {
      // The paper's 2 asin(|u_a - u_b| / 2), in a form that stays accurate near pi.
      const Vec3 &a = u[size_t(id[(k + 1) % 3])], &b = u[size_t(id[(k + 2) % 3])];
      theta[k] = std::atan2(a.cross(b).norm(), a.dot(b));
    }
    const double h = (theta[0] + theta[1] + theta[2]) / 2.0;
    if (M_PI - h < 1e-8) {  // x on the face: its barycentric coordinates
      w.setZero();
      for (int k = 0; k < 3; ++k)
        w[id[k]] = std::sin(theta[k]) * d[size_t(id[(k + 2) % 3])] * d[size_t(id[(k + 1) % 3])];
      return w / w.sum();
    }
    const double det = u[size_t(id[0])].dot(u[size_t(id[1])].cross(u[size_t(id[2])]));
    const double sign = det < 0 ? -1.0 : 1.0;
    bool in_plane = false;
    for (int k = 0; k < 3; ++k) {
      c[k] = 2.0 * std::sin(h) * std::sin(h - theta[k]) /
                 (std::sin(theta[(k + 1) % 3]) * std::sin(theta[(k + 2) % 3])) - 1.0;
      s[k] = sign * std::sqrt(std::max(0.0, 1.0 - c[k] * c[k]));
      in_plane |= std::abs(s[k]) <= 1e-10;
    }
    if (in_plane) continue;  // x in the face's plane, outside it: no contribution
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      w[id[k]] += (theta[k] - c[k1] * theta[k2] - c[k2] * theta[k1]) /
                  (d[size_t(id[k])] * std::sin(theta[k1]) * s[k2]);
    }
  }
  return w / w.sum();
}

}  // namespace cagekit
