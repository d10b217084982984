#include "core/deform/green_coordinates.hpp"

#include <algorithm>
#include <cmath>

namespace cagekit {
namespace {

// The paper's GCTriInt(p, v1, v2, eta): -1/(4 pi) times the integral of 1/|y - eta| over the
// triangle (p, v1, v2), whose plane has p as the foot of the perpendicular from eta (c = |p - eta|^2).
// Evaluated in polar coordinates about p: with a the distance from p to the line (v1, v2) and
// t = tan of the angle from that perpendicular, the integral is |F(t2) - F(t1)| with
//   F(t) = a asinh(a t / sqrt(a^2 + c)) + sqrt(c) atan(sqrt(c) t / sqrt(a^2 t^2 + a^2 + c)) - sqrt(c) atan(t)
// (the paper's printed form of the same antiderivative, in the angles at v1, gave wrong values
// for c > 0 as we read it). 0 when p is on the line (no area).
double gc_tri_int(const Vec3& p, const Vec3& v1, const Vec3& v2, const Vec3& eta, double tiny) {
  const Vec3 e = v2 - v1;
  const double le = e.norm();
  if (le <= tiny) return 0.0;
  const Vec3 d = e / le;
  const double a = (p - v1).cross(d).norm();
  if (a <= tiny) return 0.0;
  const double c = (p - eta).squaredNorm(), h = std::sqrt(c);
  const auto F = [&](double t) {
    return a * std::asinh(a * t / std::sqrt(a * a + c)) + h * std::atan(h * t / std::sqrt(a * a * t * t + a * a + c)) -
           h * std::atan(t);
  };
  const double t1 = (v1 - p).dot(d) / a, t2 = (v2 - p).dot(d) / a;
  return -1.0 / (4.0 * M_PI) * std::abs(F(t2) - F(t1));
}

}  // namespace

GreenCoordinates green_coordinates(const Mesh& cage, const Vec3& x) {
  GreenCoordinates g;
  g.phi = Eigen::VectorXd::Zero(cage.V.rows());
  g.psi = Eigen::VectorXd::Zero(cage.F.rows());
  const double diag = bounding_diagonal(cage.V), tiny = 1e-14 * diag;
  const Vec3 origin = Vec3::Zero();
  for (Eigen::Index j = 0; j < cage.F.rows(); ++j) {
    Vec3 v[3];
    for (int l = 0; l < 3; ++l) v[l] = vertex(cage, cage.F(j, l)) - x;
    const Vec3 cross = (v[1] - v[0]).cross(v[2] - v[0]);
    if (!(cross.norm() > 0.0)) continue;  // a face without area adds nothing
    const Vec3 n = cross.normalized();
    const Vec3 p = v[0].dot(n) * n;  // x's projection onto the face's plane
    double sum = 0.0, II[3];
    Vec3 N[3];
    for (int l = 0; l < 3; ++l) {
      const Vec3 &a = v[l], &b = v[(l + 1) % 3];
      const double s = ((a - p).cross(b - p)).dot(n) < 0.0 ? -1.0 : 1.0;
      sum += s * gc_tri_int(p, a, b, origin, tiny);
      II[l] = gc_tri_int(origin, b, a, origin, tiny);
      const Vec3 q = b.cross(a);
      const double lq = q.norm();
      N[l] = lq > 0.0 ? Vec3(q / lq) : Vec3::Zero();
    }
    const double I = -std::abs(sum);
    g.psi[j] = -I;
    Vec3 w = n * I;
    for (int l = 0; l < 3; ++l) w += N[l] * II[l];
    if (w.norm() <= 1e-12 * diag) continue;  // x in the face's plane: no phi contribution
    for (int l = 0; l < 3; ++l) {
      const Vec3& next = N[(l + 1) % 3];
      const double den = next.dot(v[l]);
      if (std::abs(den) > tiny) g.phi[cage.F(j, l)] += next.dot(w) / den;
    }
  }
  return g;
}

namespace {

double face_stretch(const Vec3& u, const Vec3& v, const Vec3& u2, const Vec3& v2) {
  const double area = 0.5 * u.cross(v).norm();
  const double num = u2.squaredNorm() * v.squaredNorm() - 2.0 * u2.dot(v2) * u.dot(v) + v2.squaredNorm() * u.squaredNorm();
  return area > 0.0 ? std::sqrt(std::max(0.0, num)) / (std::sqrt(8.0) * area) : 1.0;
}

void check_vertex_count(const Mesh& rest, const Points& deformed) {
  if (deformed.rows() != rest.V.rows())
    throw Error("the deformed cage has " + std::to_string(deformed.rows()) + " vertices but the bound cage has " +
                std::to_string(rest.V.rows()));
}

}  // namespace

Vec3 green_face_term(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& a2, const Vec3& b2, const Vec3& c2) {
  const Vec3 n = (b2 - a2).cross(c2 - a2);
  const double len = n.norm();
  if (!(len > 0.0)) return Vec3::Zero();
  return face_stretch(b - a, c - a, b2 - a2, c2 - a2) * n / len;
}

Eigen::VectorXd green_face_stretch(const Mesh& rest, const Points& deformed) {
  check_vertex_count(rest, deformed);
  Eigen::VectorXd s(rest.F.rows());
  for (Eigen::Index j = 0; j < rest.F.rows(); ++j) {
    const int a = rest.F(j, 0), b = rest.F(j, 1), c = rest.F(j, 2);
    s[j] = face_stretch(vertex(rest, b) - vertex(rest, a), vertex(rest, c) - vertex(rest, a),
                        (deformed.row(b) - deformed.row(a)).transpose(), (deformed.row(c) - deformed.row(a)).transpose());
  }
  return s;
}

Points green_face_terms(const Mesh& rest, const Points& deformed) {
  check_vertex_count(rest, deformed);
  Points t(rest.F.rows(), 3);
  for (Eigen::Index j = 0; j < rest.F.rows(); ++j) {
    const int a = rest.F(j, 0), b = rest.F(j, 1), c = rest.F(j, 2);
    t.row(j) = green_face_term(vertex(rest, a), vertex(rest, b), vertex(rest, c), deformed.row(a).transpose(),
                               deformed.row(b).transpose(), deformed.row(c).transpose())
                   .transpose();
  }
  return t;
}

}  // namespace cagekit
