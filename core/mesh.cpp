#include "mesh.hpp"

namespace cagekit {

double bounding_diagonal(const Points& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

}  // namespace cagekit
