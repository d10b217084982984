#include "core/deform/cage_deformer.hpp"
#include "core/mesh/unit_scale.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/deform/green_coordinates.hpp"
#include "core/deform/green_kernel.hpp"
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

const char* coordinates_name(Coordinates c) { return c == Coordinates::Green ? "green" : "mvc"; }

namespace {

// Binds every point in parallel, in chunks of rows: evaluate(p, scratch, out, stride) writes
// point p's weight of column k to out[k * stride]. A chunk's rows go to a local column-major
// buffer, then to the weight matrices column by column (`column(k)` is where column k starts):
// written row by row, each row touched one cache line per column.
template <class Scratch, class Evaluate, class Column>
void bind_rows(Eigen::Index np, Eigen::Index columns, const BindOptions& options,
               const std::function<Scratch()>& make_scratch, Evaluate evaluate, Column column) {
  constexpr Eigen::Index kChunk = 256;
  const Eigen::Index chunks = (np + kChunk - 1) / kChunk;
  std::atomic<bool> cancelled{false};
  std::atomic<int64_t> done{0};
#pragma omp parallel
  {
    Scratch scratch = make_scratch();
    std::vector<float> buffer(static_cast<size_t>(columns * kChunk));
#pragma omp for schedule(dynamic, 1)
    for (Eigen::Index c = 0; c < chunks; ++c) {
      if (cancelled.load(std::memory_order_relaxed)) continue;
      const Eigen::Index lo = c * kChunk, n = std::min(np, lo + kChunk) - lo;
      for (Eigen::Index i = 0; i < n; ++i) evaluate(lo + i, scratch, buffer.data() + i, kChunk);
      for (Eigen::Index k = 0; k < columns; ++k)
        std::copy_n(buffer.data() + k * kChunk, n, column(k) + lo);
      const int64_t before = done.fetch_add(n, std::memory_order_relaxed);
      if (options.progress && (before >> 12) != ((before + n) >> 12)) {  // every 4096 points
#pragma omp critical(cagekit_bind_progress)
        if (!options.progress(double(before + n) / double(np))) cancelled = true;
      }
    }
  }
  if (cancelled) throw Cancelled();
  if (options.progress && !options.progress(1.0)) throw Cancelled();
}

}  // namespace

CageDeformer::CageDeformer(const Mesh& world_cage, const Points& world_model, const BindOptions& options)
    : coordinates_(options.coordinates), rest_cage_(world_cage) {
  check_bindable_cage(world_cage);
  // Bound at the unit scale (unit_scale.hpp): the weights are scale-free, Green's psi is in
  // units of `unit_` (face_term makes up for it, see there).
  unit_ = unit_scale(world_cage.V, world_model);
  rest_unit_ = scaled_down(world_cage, unit_);
  const Mesh& cage = rest_unit_;
  const Points model = unit_ == 1.0 ? world_model : Points(world_model / unit_);
  const Eigen::Index np = model.rows(), nc = cage.V.rows(), nf = cage.F.rows();
  weights_.resize(np, nc);
  if (coordinates_ == Coordinates::MeanValue) {
    const detail::MvcCage soa(cage);
    bind_rows<detail::MvcScratch>(
        np, nc, options, [&] { return detail::MvcScratch(soa); },
        [&](Eigen::Index p, detail::MvcScratch& scratch, float* out, Eigen::Index stride) {
          detail::mvc_evaluate(soa, model.row(p).transpose(), scratch);
          for (Eigen::Index j = 0; j < nc; ++j) out[j * stride] = float(scratch.w[size_t(j)]);
        },
        [&](Eigen::Index k) { return weights_.col(k).data(); });
  } else {
    face_weights_.resize(np, nf);
    const detail::GreenCage soa(cage);
    bind_rows<detail::GreenScratch>(
        np, nc + nf, options, [&] { return detail::GreenScratch(soa); },
        [&](Eigen::Index p, detail::GreenScratch& scratch, float* out, Eigen::Index stride) {
          detail::green_evaluate(soa, model.row(p).transpose(), scratch);
          for (Eigen::Index j = 0; j < nc; ++j) out[j * stride] = float(scratch.phi[size_t(j)]);
          for (Eigen::Index j = 0; j < nf; ++j) out[(nc + j) * stride] = float(scratch.psi[size_t(j)]);
        },
        [&](Eigen::Index k) { return k < nc ? weights_.col(k).data() : face_weights_.col(k - nc).data(); });
    vertex_faces_.resize(size_t(nc));
    for (Eigen::Index j = 0; j < nf; ++j)
      for (int k = 0; k < 3; ++k) vertex_faces_[size_t(cage.F(j, k))].push_back(int(j));
  }
  encloses_ = signed_volume(cage) > 0.0 && count_points_not_inside(cage, model) == 0;
}

Points CageDeformer::deform(const Points& cage_positions) const {
  if (cage_positions.rows() != weights_.cols())
    throw Error("the deformed cage has " + std::to_string(cage_positions.rows()) +
                " vertices but the bound cage has " + std::to_string(weights_.cols()));
  // At the unit scale, so that float holds any magnitude the readers take.
  const Eigen::MatrixXf c = (cage_positions / unit_).cast<float>();
  Eigen::MatrixXf out;
  deform_into(c, out);
  return out.cast<double>() * unit_;
}

Eigen::Vector3f CageDeformer::face_term(const Eigen::MatrixXf& cage, int j) const {
  // The stretch of `cage` against the rest cage at the unit scale: `unit_` times the stretch
  // against the rest cage, which makes psi (bound at the unit scale) act in the cage's units.
  const int a = rest_unit_.F(j, 0), b = rest_unit_.F(j, 1), c = rest_unit_.F(j, 2);
  return green_face_term(vertex(rest_unit_, a), vertex(rest_unit_, b), vertex(rest_unit_, c),
                         cage.row(a).transpose().cast<double>(), cage.row(b).transpose().cast<double>(),
                         cage.row(c).transpose().cast<double>())
      .cast<float>();
}

void CageDeformer::deform_into(const Eigen::MatrixXf& cage_positions, Eigen::MatrixXf& model_positions) const {
  model_positions.noalias() = weights_ * cage_positions;
  if (coordinates_ != Coordinates::Green) return;
  Eigen::MatrixXf terms(face_weights_.cols(), 3);
  for (Eigen::Index j = 0; j < terms.rows(); ++j) terms.row(j) = face_term(cage_positions, int(j)).transpose();
  model_positions.noalias() += face_weights_ * terms;
}

void CageDeformer::move_vertex(Eigen::MatrixXf& cage, Eigen::MatrixXf& model, int i, const Eigen::Vector3f& to) const {
  // Columns and their displacements: the vertex's own, then (Green) each face around it.
  std::vector<const float*> columns = {weights_.col(i).data()};
  std::vector<Eigen::Vector3f> deltas = {to - cage.row(i).transpose()};
  if (coordinates_ == Coordinates::Green) {
    std::vector<Eigen::Vector3f> before;
    for (int j : vertex_faces_[size_t(i)]) before.push_back(face_term(cage, j));
    cage.row(i) = to.transpose();
    for (size_t k = 0; k < before.size(); ++k) {
      const int j = vertex_faces_[size_t(i)][k];
      columns.push_back(face_weights_.col(j).data());
      deltas.push_back(face_term(cage, j) - before[k]);
    }
  }
  cage.row(i) = to.transpose();
  // Blocks of rows, each updated by every column in turn while it sits in the cache: each column
  // is read from memory once, and the inner loop vectorises.
  float* x = model.col(0).data(), *y = model.col(1).data(), *z = model.col(2).data();
  const Eigen::Index rows = model.rows(), block = 2048;
  const Eigen::Index blocks = (rows + block - 1) / block;
#pragma omp parallel for schedule(static) if (rows > 100000)
  for (Eigen::Index b = 0; b < blocks; ++b) {
    const Eigen::Index lo = b * block, hi = std::min(rows, lo + block);
    for (size_t k = 0; k < columns.size(); ++k) {
      const float* w = columns[k];
      const float dx = deltas[k].x(), dy = deltas[k].y(), dz = deltas[k].z();
#pragma omp simd
      for (Eigen::Index p = lo; p < hi; ++p) {
        x[p] += w[p] * dx;
        y[p] += w[p] * dy;
        z[p] += w[p] * dz;
      }
    }
  }
}

}  // namespace cagekit
