// Helpers shared by the benchmarks.
#pragma once
#include <chrono>
#include <map>

#include "core/mesh/mesh.hpp"

namespace cagekit::bench {

inline double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// Midpoint subdivision (each triangle into four): same surface, four times the triangles.
inline Mesh subdivide(const Mesh& m) {
  std::map<std::pair<int, int>, int> mid;
  std::vector<Vec3> v;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) v.push_back(vertex(m, int(i)));
  auto midpoint = [&](int a, int b) {
    auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    v.push_back(0.5 * (v[a] + v[b]));
    return mid[key] = int(v.size()) - 1;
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

}  // namespace cagekit::bench
