#include "evaluate.hpp"

#include <cmath>
#include <limits>

#include "mesh_topology.hpp"
#include "shape_similarity.hpp"

namespace cagekit {

Evaluation evaluate_quality(const Mesh& cage, const ModelMeasure& model) {
  Evaluation e;
  e.model_vertices = model.vertices;
  e.cage_vertices = int(cage.V.rows());
  e.cage_faces = int(cage.F.rows());
  e.model_volume = model.solid.volume;
  const VolumeMoments c = volume_moments(cage);
  e.cage_volume = c.volume;
  e.similarity = shape_similarity(c, model.solid);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.volume_ratio = e.model_volume > 0.0 ? e.cage_volume / e.model_volume : nan;
  e.quality = e.model_volume > 0.0
                  ? (1.0 - double(e.cage_vertices) / e.model_vertices) * std::exp(1.0 - e.volume_ratio) * e.similarity
                  : nan;
  return e;
}

ModelMeasure measure_model(const Mesh& model) {
  // Faces of some files point every which way.
  return {int(model.V.rows()), volume_moments(outward_oriented(model))};
}

Evaluation evaluate_cage(const Mesh& cage, const Mesh& model) {
  Evaluation e = evaluate_quality(cage, measure_model(model));
  e.checks = check_cage(cage, model);
  return e;
}

double cage_quality(const Mesh& cage, const ModelMeasure& model) { return evaluate_quality(cage, model).quality; }
double cage_quality(const Mesh& cage, const Mesh& model) { return cage_quality(cage, measure_model(model)); }

bool better_cage(double q_a, int n_a, double q_b, int n_b, int budget) {
  if (budget > 0 && (n_a <= budget) != (n_b <= budget)) return n_a <= budget;
  if (budget > 0 && n_a > budget && n_b > budget && n_a != n_b) return n_a < n_b;  // both over: the closer
  const double tie = 0.05 * std::abs(q_b);
  if (q_a > q_b + tie) return true;
  if (q_a < q_b - tie) return false;
  return n_a < n_b || (n_a == n_b && q_a > q_b);
}

}  // namespace cagekit
