#include "evaluate.hpp"

#include <cmath>
#include <limits>

#include "mesh_topology.hpp"
#include "shape_similarity.hpp"

namespace cagekit {

namespace {

Evaluation measure(const Mesh& cage, const Mesh& model) {
  Evaluation e;
  e.model_vertices = int(model.V.rows());
  e.cage_vertices = int(cage.V.rows());
  e.cage_faces = int(cage.F.rows());
  const Mesh solid = outward_oriented(model);  // faces of some files point every which way
  e.model_volume = std::abs(signed_volume(solid));
  e.cage_volume = std::abs(signed_volume(cage));
  e.similarity = shape_similarity(cage, solid);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.volume_ratio = e.model_volume > 0.0 ? e.cage_volume / e.model_volume : nan;
  e.quality = e.model_volume > 0.0
                  ? (1.0 - double(e.cage_vertices) / e.model_vertices) * std::exp(1.0 - e.volume_ratio) * e.similarity
                  : nan;
  return e;
}

}  // namespace

Evaluation evaluate_cage(const Mesh& cage, const Mesh& model) {
  Evaluation e = measure(cage, model);
  e.checks = check_cage(cage, model);
  return e;
}

double cage_quality(const Mesh& cage, const Mesh& model) { return measure(cage, model).quality; }

}  // namespace cagekit
