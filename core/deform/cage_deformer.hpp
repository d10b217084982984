// Cage-based deformation: bind a model to a cage once (mean value coordinates), then map cage
// positions to model positions as often as needed. A class because binding is the expensive,
// one-time part and deforming is repeated every frame.
#pragma once
#include <Eigen/Core>
#include <functional>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct BindOptions {
  // Called now and then from the binding threads' coordinator with the fraction done; returning
  // false cancels the binding (the constructor then throws Cancelled).
  std::function<bool(double fraction)> progress;
};

// Throws Error (saying what is wrong) unless `cage` can be bound: a closed, consistently
// oriented triangle mesh with finite coordinates. The constructor below checks it first.
void check_bindable_cage(const Mesh& cage);

class CageDeformer {
 public:
  // Computes the weights of every model point for every cage vertex, in parallel (OpenMP).
  // `cage` must be a closed triangle mesh (Error otherwise: "the cage is not closed ..."). A cage
  // that does not enclose every point is still bound (MVC are defined outside); encloses() says so.
  CageDeformer(const Mesh& cage, const Points& model_points, const BindOptions& options = {});

  int model_points() const { return int(weights_.rows()); }
  int cage_vertices() const { return int(weights_.cols()); }
  bool encloses() const { return encloses_; }        // every model point strictly inside
  const Mesh& rest_cage() const { return rest_cage_; }
  // #model x #cage, float, column-major: column i is the influence of cage vertex i.
  const Eigen::MatrixXf& weights() const { return weights_; }

  // Model positions for the given cage positions (same vertex count as the rest cage; Error
  // otherwise). Full product: every column.
  Points deform(const Points& cage_positions) const;
  // Moves model positions for cage vertex i displaced by delta: x += w_i * delta (one column).
  void apply_vertex_displacement(Eigen::MatrixXf& model_positions, int cage_vertex, const Vec3& delta) const;
  // Full product into a float matrix (#model x 3), the editor's per-frame path.
  void deform_into(const Eigen::MatrixXf& cage_positions, Eigen::MatrixXf& model_positions) const;

 private:
  Mesh rest_cage_;
  Eigen::MatrixXf weights_;
  bool encloses_ = true;
};

}  // namespace cagekit
