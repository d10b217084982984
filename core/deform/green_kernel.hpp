// Inner loop of the Green coordinate binding (green_coordinates.hpp gives the formulas), in
// closed form: the integral of 1/r over a face is sum_e d_e L_e - |h| Omega (L_e a log per edge,
// shared by the edge's two faces, Omega the face's solid angle), and over the triangle from x to
// an edge it is rho_e L_e. Vectorised over edges and faces like the MVC kernel; compiled for
// AVX2+FMA and for plain x86-64, chosen at run time.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit::detail {

// The cage in structure-of-arrays form: vertices, unique edges with unit directions, faces with
// unit normals, their edges (index into the edge arrays) and in-plane outward edge normals.
struct GreenCage {
  int vertices = 0, edges = 0, faces = 0;
  std::vector<double> px, py, pz;                   // per vertex
  std::vector<int> ea, eb;                          // per edge: its ends (direction a -> b)
  std::vector<double> dx, dy, dz;                   // per edge: unit direction
  std::vector<int> f0, f1, f2;                      // per face: corners
  std::vector<int> fe0, fe1, fe2;                   // per face: edges (corner k -> k+1)
  std::vector<double> nx, ny, nz;                   // per face: outward unit normal
  std::vector<double> mx[3], my[3], mz[3];          // per face and edge k: in-plane outward normal
  double tiny = 0.0;                                // lengths below this are zero
  explicit GreenCage(const Mesh& cage);
};

struct GreenScratch {
  std::vector<double> rx, ry, rz, r;  // per vertex: corner minus x, and its length
  std::vector<double> log_term, rho;  // per edge: L_e, distance from x to the edge's line
  std::vector<double> gather;         // per face: corner and edge data, 18 arrays
  std::vector<double> out;            // per face: psi and the three phi contributions
  std::vector<double> phi, psi;       // the result
  explicit GreenScratch(const GreenCage& cage);
};

// Fills scratch.phi and scratch.psi with the Green coordinates of x (inside the cage).
void green_evaluate(const GreenCage& cage, const Vec3& x, GreenScratch& scratch);
// The two builds green_evaluate() chooses from (AVX2 only where the CPU has it); for tests.
void green_evaluate_avx2(const GreenCage& cage, const Vec3& x, GreenScratch& scratch);
void green_evaluate_generic(const GreenCage& cage, const Vec3& x, GreenScratch& scratch);

}  // namespace cagekit::detail
