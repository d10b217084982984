#include "core/mesh/subdivide.hpp"

#include <map>
#include <utility>
#include <vector>

namespace cagekit {

Mesh subdivide_midpoints(const Mesh& m) {
  std::map<std::pair<int, int>, int> midpoint_of;
  std::vector<Vec3> v;
  v.reserve(size_t(m.V.rows() + m.F.rows() * 3 / 2));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) v.push_back(vertex(m, int(i)));
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = midpoint_of.find(key);
    if (it != midpoint_of.end()) return it->second;
    v.push_back(0.5 * (v[size_t(a)] + v[size_t(b)]));
    return midpoint_of[key] = int(v.size()) - 1;
  };
  Mesh out;
  out.F.resize(m.F.rows() * 4, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << b, bc, ab;
    out.F.row(4 * f + 2) << c, ca, bc;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  out.V.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) out.V.row(Eigen::Index(i)) = v[i].transpose();
  return out;
}

}  // namespace cagekit
