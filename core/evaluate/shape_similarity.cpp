#include "core/evaluate/shape_similarity.hpp"

#include <cmath>

namespace cagekit {

VolumeMoments volume_moments(const Mesh& mesh) {
  VolumeMoments m;
  if (mesh.F.rows() == 0) return m;
  const Vec3 o = vertex(mesh, mesh.F(0, 0));  // reference point: precision far from the origin
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 a = vertex(mesh, mesh.F(f, 0)) - o, b = vertex(mesh, mesh.F(f, 1)) - o,
               c = vertex(mesh, mesh.F(f, 2)) - o;
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron (o, a, b, c)
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (volume == 0.0) return m;
  const Vec3 centroid = first / volume;
  m.volume = std::abs(volume);
  m.centroid = centroid + o;
  m.covariance = second / volume - centroid * centroid.transpose();
  return m;
}

double shape_similarity(const Mesh& cage, const Mesh& model) {
  return shape_similarity(volume_moments(cage), volume_moments(model));
}

double shape_similarity(const VolumeMoments& c, const VolumeMoments& m) {
  if (!(c.volume > 0.0) || !(m.volume > 0.0)) return 0.0;
  const Mat3 cn = c.covariance / std::cbrt(c.volume * c.volume);
  const Mat3 mn = m.covariance / std::cbrt(m.volume * m.volume);
  const double shape = (cn - mn).norm() / std::max(mn.norm(), 1e-300);
  const double shift = (c.centroid - m.centroid).norm() / std::cbrt(m.volume);
  const double s = std::exp(-(shape + shift));
  return std::isfinite(s) ? s : 0.0;
}

}  // namespace cagekit
