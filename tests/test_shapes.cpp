#include "test_shapes.hpp"

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/mesh/icosphere.hpp"
#include "core/generate/oriented_box.hpp"

namespace cagekit::test {
namespace {

Mesh from_lists(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& f) {
  Mesh m;
  m.V.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(Eigen::Index(i)) = v[i].transpose();
  m.F.resize(Eigen::Index(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(Eigen::Index(i)) << f[i][0], f[i][1], f[i][2];
  return m;
}

}  // namespace

Mesh sphere(const Vec3& c, double r, int levels) {
  Mesh m = icosphere(levels);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) m.V.row(i) = (c + r * vertex(m, int(i))).transpose();
  return m;
}

Mesh cylinder(const Vec3& a, const Vec3& b, double r, int sides) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * M_PI * i / sides;
    const Vec3 d = r * (std::cos(t) * u + std::sin(t) * w);
    v.push_back(a + d);
    v.push_back(b + d);
  }
  const int ca = int(v.size()), cb = ca + 1;
  v.push_back(a);
  v.push_back(b);
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    const int a0 = 2 * i, b0 = 2 * i + 1, a1 = 2 * j, b1 = 2 * j + 1;
    f.push_back({a0, a1, b1});
    f.push_back({a0, b1, b0});
    f.push_back({ca, a1, a0});
    f.push_back({cb, b0, b1});
  }
  return from_lists(v, f);
}

Mesh torus(double R, double r, int nu, int nv) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v.emplace_back((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
    }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(v, f);
}

Mesh axis_box(const Vec3& lo, const Vec3& hi) {
  OrientedBox b;
  b.center = 0.5 * (lo + hi);
  b.half_extents = 0.5 * (hi - lo);
  return box_mesh(b, 0.0);
}

Mesh concatenate(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + int(a.V.rows())).matrix();
  return m;
}

Mesh transformed(const Mesh& m, const Mat3& linear, const Vec3& shift) {
  Mesh out = m;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) out.V.row(i) = (linear * m.V.row(i).transpose() + shift).transpose();
  return out;
}

Mesh with_stray_triangle(const Mesh& m) {
  Mesh out = m;
  const Eigen::Index n = m.V.rows();
  out.V.conservativeResize(n + 3, 3);
  out.V.bottomRows(3) << 1e8, 0, 0, 1e8, 0.01, 0, 1e8, 0, 0.01;
  out.F.conservativeResize(m.F.rows() + 1, 3);
  out.F.bottomRows(1) << int(n), int(n) + 1, int(n) + 2;
  return out;
}

Mat3 rotation(double ax, double ay, double az) {
  return (Eigen::AngleAxisd(az, Vec3::UnitZ()) * Eigen::AngleAxisd(ay, Vec3::UnitY()) *
          Eigen::AngleAxisd(ax, Vec3::UnitX())).toRotationMatrix();
}

std::string cgal_model(const std::string& name) { return std::string(CAGEKIT_DATA_DIR) + "/" + name; }

}  // namespace cagekit::test
