#include "core/mesh/mesh.hpp"

#include <algorithm>
#include <array>

namespace cagekit {

std::vector<int> loose_vertices(const Mesh& m) {
  std::vector<char> used(size_t(m.V.rows()), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[size_t(m.F(f, k))] = 1;
  std::vector<int> loose;
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) loose.push_back(int(v));
  return loose;
}

double bounding_diagonal(const Points& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

void sort_canonically(Mesh& m) {
  const Eigen::Index n = m.V.rows();
  std::vector<int> order(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) order[size_t(i)] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (m.V(a, k) != m.V(b, k)) return m.V(a, k) < m.V(b, k);
    return false;
  });
  std::vector<int> rank(static_cast<size_t>(n));
  Points sorted(n, 3);
  for (Eigen::Index r = 0; r < n; ++r) rank[size_t(order[size_t(r)])] = int(r), sorted.row(r) = m.V.row(order[size_t(r)]);
  m.V = std::move(sorted);
  std::vector<std::array<int, 3>> faces(static_cast<size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    std::array<int, 3>& t = faces[size_t(f)];
    for (int k = 0; k < 3; ++k) t[size_t(k)] = rank[size_t(m.F(f, k))];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(faces.begin(), faces.end());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) m.F.row(f) << faces[size_t(f)][0], faces[size_t(f)][1], faces[size_t(f)][2];
}

}  // namespace cagekit
