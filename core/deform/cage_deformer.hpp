// Cage-based deformation: bind a model to a cage once (mean value or Green coordinates), then map
// cage positions to model positions as often as needed. A class because binding is the
// expensive, one-time part and deforming is repeated every frame.
// Mean value coordinates follow the cage affinely (a stretch of the cage stretches the model's
// details); Green coordinates add a term per face along its normal and keep details' shape
// (quasi-conformal), but reproduce the model only inside the cage.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

enum class Coordinates { MeanValue, Green };
const char* coordinates_name(Coordinates c);  // "mvc" or "green", as the CLI and reports spell them

struct BindOptions {
  Coordinates coordinates = Coordinates::MeanValue;
  // Called now and then from the binding threads' coordinator with the fraction done; returning
  // false cancels the binding (the constructor then throws Cancelled).
  std::function<bool(double fraction)> progress;
};

// Throws Error (saying what is wrong) unless `cage` can be bound: a closed, consistently
// oriented triangle mesh with finite coordinates. The constructor below checks it first.
void check_bindable_cage(const Mesh& cage);

class CageDeformer {
 public:
  // Computes the weights of every model point for every cage vertex (and, for Green coordinates,
  // every face), in parallel (OpenMP). `cage` must be a closed triangle mesh (Error otherwise:
  // "the cage is not closed ..."). A cage that does not enclose every point is still bound (MVC
  // are defined outside; Green coordinates there do not reproduce the point); encloses() says so.
  CageDeformer(const Mesh& cage, const Points& model_points, const BindOptions& options = {});

  int model_points() const { return int(weights_.rows()); }
  int cage_vertices() const { return int(weights_.cols()); }
  bool encloses() const { return encloses_; }        // every model point strictly inside
  Coordinates coordinates() const { return coordinates_; }
  const Mesh& rest_cage() const { return rest_cage_; }
  // #model x #cage, float, column-major: column i is the influence of cage vertex i (MVC's
  // weights, or Green's phi).
  const Eigen::MatrixXf& weights() const { return weights_; }
  // Green's psi: #model x #faces (column j multiplies face j's stretched normal); empty for MVC.
  // A length: in units of unit() (psi in model units is unit() times it; kept so, a float holds
  // it at any magnitude the readers take).
  const Eigen::MatrixXf& face_weights() const { return face_weights_; }
  double unit() const { return unit_; }  // unit_scale of the cage and model bound (a power of two)
  int64_t weight_bytes() const { return int64_t(weights_.size() + face_weights_.size()) * int64_t(sizeof(float)); }

  // Model positions for the given cage positions (same vertex count as the rest cage; Error
  // otherwise). Full product: every column.
  Points deform(const Points& cage_positions) const;
  // Full product into a float matrix (#model x 3), the editor's per-frame path.
  void deform_into(const Eigen::MatrixXf& cage_positions, Eigen::MatrixXf& model_positions) const;
  // Moves cage vertex i of `cage_positions` to `to` and updates `model_positions` (the
  // deformation of `cage_positions`) without a full product: MVC's column i; for Green also the
  // psi columns of the faces around i, whose stretched normals changed.
  void move_vertex(Eigen::MatrixXf& cage_positions, Eigen::MatrixXf& model_positions, int i,
                   const Eigen::Vector3f& to) const;

 private:
  // Green: s_j n_j' of face j for the cage positions given.
  Eigen::Vector3f face_term(const Eigen::MatrixXf& cage_positions, int face) const;

  Coordinates coordinates_ = Coordinates::MeanValue;
  Mesh rest_cage_;
  Mesh rest_unit_;      // rest_cage_ divided by unit_: what the weights were computed on
  double unit_ = 1.0;   // unit_scale of the cage and model bound
  Eigen::MatrixXf weights_, face_weights_;
  std::vector<std::vector<int>> vertex_faces_;  // Green: the faces around each cage vertex
  bool encloses_ = true;
};

}  // namespace cagekit
