#include "mesh.hpp"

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

}  // namespace cagekit
