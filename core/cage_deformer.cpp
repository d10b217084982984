#include "cage_deformer.hpp"

#include <atomic>
#include <cmath>
#include <vector>

#include "mesh_topology.hpp"

namespace cagekit {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The binding's evaluation of mean_value_coordinates(): the same formulas, with angles from
// atan2 (accurate near 0 and pi), sines without trigonometry, no allocation per point, and the
// solid angle of each face summed on the way (the generalised winding number: ~1 inside).
struct PointEvaluator {
  const Points& cage;
  const Triangles& faces;
  double vertex_eps;
  std::vector<double> d;
  std::vector<Vec3> u;
  std::vector<double> w;

  PointEvaluator(const Mesh& c, double eps)
      : cage(c.V), faces(c.F), vertex_eps(eps), d(size_t(c.V.rows())), u(size_t(c.V.rows())), w(size_t(c.V.rows())) {}

  // Fills w (normalised); returns the winding number of the cage around x.
  double evaluate(const Vec3& x) {
    const int n = int(cage.rows());
    std::fill(w.begin(), w.end(), 0.0);
    for (int j = 0; j < n; ++j) {
      const Vec3 diff = cage.row(j).transpose() - x;
      d[size_t(j)] = diff.norm();
      if (d[size_t(j)] <= vertex_eps) {
        w[size_t(j)] = 1.0;
        return 1.0;  // on the cage: counts as enclosed only loosely; callers test strictly
      }
      u[size_t(j)] = diff / d[size_t(j)];
    }
    double solid_angle = 0.0;
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      const int id[3] = {faces(f, 0), faces(f, 1), faces(f, 2)};
      const Vec3 &u0 = u[size_t(id[0])], &u1 = u[size_t(id[1])], &u2 = u[size_t(id[2])];
      const double det = u0.dot(u1.cross(u2));
      solid_angle += 2.0 * std::atan2(det, 1.0 + u0.dot(u1) + u1.dot(u2) + u2.dot(u0));
      double theta[3], sin_theta[3], c[3], s[3];
      const Vec3* uk[3] = {&u0, &u1, &u2};
      for (int k = 0; k < 3; ++k) {
        const Vec3 &a = *uk[(k + 1) % 3], &b = *uk[(k + 2) % 3];
        const double sn = a.cross(b).norm(), cs = a.dot(b);
        theta[k] = std::atan2(sn, cs);
        sin_theta[k] = sn;
      }
      const double h = (theta[0] + theta[1] + theta[2]) / 2.0;
      if (kPi - h < 1e-8) {  // on the face
        std::fill(w.begin(), w.end(), 0.0);
        double sum = 0.0;
        for (int k = 0; k < 3; ++k) {
          const double wk = sin_theta[k] * d[size_t(id[(k + 2) % 3])] * d[size_t(id[(k + 1) % 3])];
          w[size_t(id[k])] = wk;
          sum += wk;
        }
        for (int k = 0; k < 3; ++k) w[size_t(id[k])] /= sum;
        return 1.0;
      }
      const double sign = det < 0 ? -1.0 : 1.0;
      const double sin_h = std::sin(h);
      bool in_plane = false;
      for (int k = 0; k < 3; ++k) {
        c[k] = 2.0 * sin_h * std::sin(h - theta[k]) / (sin_theta[(k + 1) % 3] * sin_theta[(k + 2) % 3]) - 1.0;
        s[k] = sign * std::sqrt(std::max(0.0, 1.0 - c[k] * c[k]));
        in_plane |= std::abs(s[k]) <= 1e-10;
      }
      if (in_plane) continue;
      for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        w[size_t(id[k])] += (theta[k] - c[k1] * theta[k2] - c[k2] * theta[k1]) /
                            (d[size_t(id[k])] * sin_theta[k1] * s[k2]);
      }
    }
    double sum = 0.0;
    for (double v : w) sum += v;
    for (double& v : w) v /= sum;
    return solid_angle / (4.0 * kPi);
  }
};

}  // namespace

CageDeformer::CageDeformer(const Mesh& cage, const Points& model, const BindOptions& options)
    : rest_cage_(cage) {
  const TopologyReport topo = check_topology(cage);
  if (cage.F.rows() == 0 || !topo.closed || !topo.oriented)
    throw Error("the cage is not a closed, consistently oriented triangle mesh (" +
                std::to_string(topo.border_edges) + " border edges, " +
                std::to_string(topo.nonmanifold_edges) + " non-manifold edges); a cage must be closed");
  if (!cage.V.allFinite()) throw Error("the cage has NaN or infinite coordinates");
  const Eigen::Index np = model.rows(), nc = cage.V.rows();
  weights_.resize(np, nc);
  const double eps = 1e-12 * bounding_diagonal(cage.V);
  std::atomic<bool> cancelled{false};
  std::atomic<int64_t> done{0};
  std::atomic<int> outside{0};
  const double sign = signed_volume(cage) < 0 ? -1.0 : 1.0;  // inward cages wind -1
#pragma omp parallel
  {
    PointEvaluator eval(cage, eps);
#pragma omp for schedule(dynamic, 256)
    for (Eigen::Index p = 0; p < np; ++p) {
      if (cancelled.load(std::memory_order_relaxed)) continue;
      const double winding = sign * eval.evaluate(model.row(p).transpose());
      if (winding < 0.5) outside.fetch_add(1, std::memory_order_relaxed);
      for (Eigen::Index j = 0; j < nc; ++j) weights_(p, j) = float(eval.w[size_t(j)]);
      const int64_t k = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (options.progress && (k & 4095) == 0) {
#pragma omp critical(cagekit_bind_progress)
        if (!options.progress(double(k) / double(np))) cancelled = true;
      }
    }
  }
  if (cancelled) throw Cancelled();
  if (options.progress && !options.progress(1.0)) throw Cancelled();
  encloses_ = outside.load() == 0;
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
