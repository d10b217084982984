// Cage quality E_c (paper, section 4) and the enclosure checks.
#pragma once
#include <string>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh.hpp"
#include "core/evaluate/shape_similarity.hpp"

namespace cagekit {

struct Evaluation {
  int model_vertices = 0;
  int cage_vertices = 0;
  int cage_faces = 0;
  double model_volume = 0.0;   // |volume| of the model solid (0 for a point cloud)
  double cage_volume = 0.0;
  double volume_ratio = 0.0;   // Vc / Vm (NaN when Vm = 0)
  double similarity = 0.0;     // S(C, M), see shape_similarity.hpp
  double quality = 0.0;        // E_c = (1 - Nc/Nm) exp(1 - Vc/Vm) S (NaN when Vm = 0)
  double min_angle_degrees = 0.0;    // the cage's smallest triangle angle
  double median_aspect_ratio = 0.0;  // over its triangles: circumradius / (2 inradius), 1 when equilateral
  CageChecks checks;
};

Evaluation evaluate_cage(const Mesh& cage, const Mesh& model);

// "name 0.685" (3 decimals), or "name n/a" for a measure that is not defined (NaN: the model has
// no faces, so no volume), for printing.
std::string measure_text(const char* name, double value);

// What E_c needs of the model, computed once when several cages are compared.
struct ModelMeasure {
  int vertices = 0;
  VolumeMoments solid;  // of the model with its faces oriented outwards (0 volume: point cloud)
};
ModelMeasure measure_model(const Mesh& model);

// E_c and its terms (Evaluation without the checks), the cage in the measured model's frame.
Evaluation evaluate_quality(const Mesh& cage, const ModelMeasure& model);

// The smallest angle (degrees) and the median aspect ratio of a triangle mesh's faces (a
// degenerate face: angle 0, aspect ratio infinite; no face: 0 and 0).
struct TriangleQuality {
  double min_angle_degrees = 0.0, median_aspect_ratio = 0.0;
};
TriangleQuality triangle_quality(const Mesh& mesh);

// E_c alone (Evaluation::quality, without the checks), to compare candidate cages.
double cage_quality(const Mesh& cage, const ModelMeasure& model);
double cage_quality(const Mesh& cage, const Mesh& model);

// Choosing between two cages of one model by E_c (q) and vertex count (n): a wins when its E_c
// is over 5% higher, or within 5% with fewer vertices (or as many and a higher E_c). Near ties
// go to the simpler cage: E_c differences that small flip with the pose. With a vertex budget
// (> 0), a cage within it beats one over it whatever their E_c, and of two over it the one
// with fewer vertices wins.
bool better_cage(double q_a, int n_a, double q_b, int n_b, int budget = 0);

}  // namespace cagekit
