// Inner loop of the mean value coordinate binding, vectorised over cage faces (SIMD math from
// glibc's libmvec). Compiled twice, for AVX2+FMA and for plain x86-64, and chosen at run time.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit::detail {

// The cage in structure-of-arrays form, and per-thread scratch space.
struct MvcCage {
  std::vector<double> px, py, pz;  // vertices
  std::vector<int> i0, i1, i2;     // faces
  double vertex_eps = 0.0;         // a point this close to a vertex takes its unit weights
  explicit MvcCage(const Mesh& cage);
};

struct MvcScratch {
  std::vector<double> d, ux, uy, uz;           // per vertex
  std::vector<double> face_out;                // per face: on-face flag, 3 weight contributions
  std::vector<double> corners;                 // per face: gathered corner data (12 x faces)
  std::vector<double> w;                       // result, per vertex
  explicit MvcScratch(const MvcCage& cage);
};

// Fills scratch.w with the normalised weights of x. Same formulas as mean_value_coordinates()
// (Ju et al. 2005).
void mvc_evaluate(const MvcCage& cage, const Vec3& x, MvcScratch& scratch);
// The two builds mvc_evaluate() chooses from (AVX2 only where the CPU has it); for tests.
void mvc_evaluate_avx2(const MvcCage& cage, const Vec3& x, MvcScratch& scratch);
void mvc_evaluate_generic(const MvcCage& cage, const Vec3& x, MvcScratch& scratch);

}  // namespace cagekit::detail
