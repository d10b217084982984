#include "core/deform/green_kernel.hpp"

#include <map>
#include <utility>

#include <Eigen/Geometry>

namespace cagekit::detail {

GreenCage::GreenCage(const Mesh& cage) : vertices(int(cage.V.rows())), faces(int(cage.F.rows())) {
  for (Eigen::Index i = 0; i < cage.V.rows(); ++i) {
    px.push_back(cage.V(i, 0));
    py.push_back(cage.V(i, 1));
    pz.push_back(cage.V(i, 2));
  }
  tiny = 1e-14 * bounding_diagonal(cage.V);
  std::map<std::pair<int, int>, int> edge_of;
  auto edge = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [it, added] = edge_of.emplace(key, edges);
    if (added) {
      ea.push_back(key.first), eb.push_back(key.second);
      const Vec3 d = (vertex(cage, key.second) - vertex(cage, key.first)).normalized();
      dx.push_back(d.x()), dy.push_back(d.y()), dz.push_back(d.z());
      ++edges;
    }
    return it->second;
  };
  for (Eigen::Index j = 0; j < cage.F.rows(); ++j) {
    const int c[3] = {cage.F(j, 0), cage.F(j, 1), cage.F(j, 2)};
    f0.push_back(c[0]), f1.push_back(c[1]), f2.push_back(c[2]);
    fe0.push_back(edge(c[0], c[1])), fe1.push_back(edge(c[1], c[2])), fe2.push_back(edge(c[2], c[0]));
    const Vec3 a = vertex(cage, c[0]), b = vertex(cage, c[1]), d = vertex(cage, c[2]);
    const Vec3 cross = (b - a).cross(d - a);
    const Vec3 n = cross.norm() > 0.0 ? Vec3(cross.normalized()) : Vec3::Zero();
    nx.push_back(n.x()), ny.push_back(n.y()), nz.push_back(n.z());
    for (int k = 0; k < 3; ++k) {
      const Vec3 s = vertex(cage, c[(k + 1) % 3]) - vertex(cage, c[k]);
      const Vec3 m = s.norm() > 0.0 ? Vec3(s.normalized().cross(n)) : Vec3::Zero();
      mx[k].push_back(m.x()), my[k].push_back(m.y()), mz[k].push_back(m.z());
    }
  }
}

GreenScratch::GreenScratch(const GreenCage& cage)
    : rx(size_t(cage.vertices)), ry(size_t(cage.vertices)), rz(size_t(cage.vertices)), r(size_t(cage.vertices)),
      log_term(size_t(cage.edges)), rho(size_t(cage.edges)), gather(18 * size_t(cage.faces)),
      out(4 * size_t(cage.faces)), phi(size_t(cage.vertices)), psi(size_t(cage.faces)) {}

void green_evaluate(const GreenCage& cage, const Vec3& x, GreenScratch& scratch) {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2) green_evaluate_avx2(cage, x, scratch);
  else green_evaluate_generic(cage, x, scratch);
}

}  // namespace cagekit::detail
