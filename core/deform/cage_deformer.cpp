#include "core/deform/cage_deformer.hpp"

#include <atomic>
#include <cmath>
#include <vector>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/deform/mvc_kernel.hpp"

namespace cagekit {
void check_bindable_cage(const Mesh& cage) {
  const TopologyReport topo = check_topology(cage);
  if (cage.F.rows() == 0 || !topo.closed || !topo.oriented)
    throw Error("the cage is not a closed, consistently oriented triangle mesh (" +
                std::to_string(topo.border_edges) + " border edges, " +
                std::to_string(topo.nonmanifold_edges) + " non-manifold edges); a cage must be closed");
  if (!cage.V.allFinite()) throw Error("the cage has NaN or infinite coordinates");
}

CageDeformer::CageDeformer(const Mesh& cage, const Points& model, const BindOptions& options)
    : rest_cage_(cage) {
  check_bindable_cage(cage);
  const Eigen::Index np = model.rows(), nc = cage.V.rows();
  weights_.resize(np, nc);
  const detail::MvcCage soa(cage);
  std::atomic<bool> cancelled{false};
  std::atomic<int64_t> done{0};
#pragma omp parallel
  {
    detail::MvcScratch scratch(soa);
#pragma omp for schedule(dynamic, 256)
    for (Eigen::Index p = 0; p < np; ++p) {
      if (cancelled.load(std::memory_order_relaxed)) continue;
      detail::mvc_evaluate(soa, model.row(p).transpose(), scratch);
      for (Eigen::Index j = 0; j < nc; ++j) weights_(p, j) = float(scratch.w[size_t(j)]);
      const int64_t k = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (options.progress && (k & 4095) == 0) {
#pragma omp critical(cagekit_bind_progress)
        if (!options.progress(double(k) / double(np))) cancelled = true;
      }
    }
  }
  if (cancelled) throw Cancelled();
  if (options.progress && !options.progress(1.0)) throw Cancelled();
  encloses_ = signed_volume(cage) > 0.0 && count_points_not_inside(cage, model) == 0;
}

Points CageDeformer::deform(const Points& cage_positions) const {
  if (cage_positions.rows() != weights_.cols())
    throw Error("the deformed cage has " + std::to_string(cage_positions.rows()) +
                " vertices but the bound cage has " + std::to_string(weights_.cols()));
  const Eigen::MatrixXf c = cage_positions.cast<float>();
  Eigen::MatrixXf out;
  deform_into(c, out);
  return out.cast<double>();
}

void CageDeformer::deform_into(const Eigen::MatrixXf& cage_positions, Eigen::MatrixXf& model_positions) const {
  model_positions.noalias() = weights_ * cage_positions;
}

void CageDeformer::apply_vertex_displacement(Eigen::MatrixXf& model_positions, int i, const Vec3& delta) const {
  const Eigen::Vector3f d = delta.cast<float>();
  for (int k = 0; k < 3; ++k) model_positions.col(k) += d[k] * weights_.col(i);
}

}  // namespace cagekit
