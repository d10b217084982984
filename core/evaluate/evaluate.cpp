#include "core/evaluate/evaluate.hpp"
#include "core/mesh/unit_scale.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <limits>

#include "core/mesh/mesh_topology.hpp"
#include "core/evaluate/shape_similarity.hpp"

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
  const TriangleQuality t = triangle_quality(cage);
  e.min_angle_degrees = t.min_angle_degrees;
  e.median_aspect_ratio = t.median_aspect_ratio;
  return e;
}

TriangleQuality triangle_quality(const Mesh& mesh) {
  TriangleQuality q;
  if (mesh.F.rows() == 0) return q;
  std::vector<double> aspect;
  aspect.reserve(size_t(mesh.F.rows()));
  q.min_angle_degrees = 180.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Vec3 p[3] = {vertex(mesh, mesh.F(f, 0)), vertex(mesh, mesh.F(f, 1)), vertex(mesh, mesh.F(f, 2))};
    double len[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p[(k + 1) % 3] - p[k], w = p[(k + 2) % 3] - p[k];
      len[k] = (p[(k + 1) % 3] - p[(k + 2) % 3]).norm();  // the side opposite corner k
      const double angle = std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / M_PI;
      q.min_angle_degrees = std::min(q.min_angle_degrees, angle);
    }
    // R / (2 r) = abc / (8 (s - a)(s - b)(s - c)), s the half perimeter.
    const double s = 0.5 * (len[0] + len[1] + len[2]);
    const double denominator = 8.0 * (s - len[0]) * (s - len[1]) * (s - len[2]);
    aspect.push_back(denominator > 0.0 ? len[0] * len[1] * len[2] / denominator
                                       : std::numeric_limits<double>::infinity());
  }
  std::nth_element(aspect.begin(), aspect.begin() + aspect.size() / 2, aspect.end());
  q.median_aspect_ratio = aspect[aspect.size() / 2];
  return q;
}

std::string measure_text(const char* name, double value) {
  char text[64];
  if (std::isfinite(value)) std::snprintf(text, sizeof text, "%s %.3f", name, value);
  else std::snprintf(text, sizeof text, "%s n/a", name);
  return text;
}

ModelMeasure measure_model(const Mesh& model) {
  // Faces of some files point every which way.
  if (is_outward_oriented(model)) return {int(model.V.rows()), volume_moments(model)};  // no copy
  return {int(model.V.rows()), volume_moments(outward_oriented(model))};
}

Evaluation evaluate_cage(const Mesh& world_cage, const Mesh& world_model) {
  // At the unit scale (unit_scale.hpp): volumes of a model near 1e150 overflow otherwise.
  const double unit = unit_scale(world_cage.V, world_model.V);
  const Mesh cage = scaled_down(world_cage, unit), model = scaled_down(world_model, unit);
  Evaluation e = evaluate_quality(cage, measure_model(model));
  e.model_volume *= unit * unit * unit;
  e.cage_volume *= unit * unit * unit;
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
