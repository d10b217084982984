#include "generate_keywords.hpp"

#include <pybind11/pybind11.h>

#include <cmath>
#include <sstream>

namespace cagekit::python {

GenerateOptions generate_options(const GenerateKeywords& k) {
  namespace py = pybind11;
  auto fail = [](const std::string& m) { throw py::value_error(m); };
  GenerateOptions opt;
  if (!std::isfinite(k.voxel_size) || k.voxel_size < 0.0)
    fail("voxel_size needs a positive finite number (0: automatic), got " +
         std::to_string(k.voxel_size));
  if (k.resolution < 0 || k.resolution > 1000000)
    fail("resolution needs a whole number of voxels from 1 to 1000000 (0: automatic), got " +
         std::to_string(k.resolution));
  if (k.voxel_size > 0.0 && k.resolution > 0) fail("give at most one of voxel_size and resolution");
  if (!(k.mu0 > 0.0) || !(k.mu1 >= k.mu0) || !std::isfinite(k.mu1))
    fail((std::ostringstream() << "mu0 and mu1 must satisfy 0 < mu0 <= mu1 (got mu0 " << k.mu0
                               << ", mu1 " << k.mu1 << ")")
             .str());
  if (!std::isfinite(k.delta))
    fail("delta needs a finite number (0: the voxel size, negative: no collapses)");
  if (k.max_vertices != 0 && (k.max_vertices < 4 || k.max_vertices > 1000000000))
    fail("max_vertices needs a whole number of cage vertices, at least 4 (0: no budget), got " +
         std::to_string(k.max_vertices));
  if (k.union_method == "corefine")
    opt.union_method = UnionMethod::Corefine;
  else if (k.union_method == "nef")
    opt.union_method = UnionMethod::Nef;
  else
    fail("union takes 'corefine' or 'nef', got '" + k.union_method + "'");
  const char* modes[] = {"auto", "off", "x", "y", "z"};
  const SymmetryMode mode_of[] = {SymmetryMode::Auto, SymmetryMode::Off, SymmetryMode::X, SymmetryMode::Y,
                                  SymmetryMode::Z};
  bool known = false;
  for (int i = 0; i < 5; ++i)
    if (k.symmetry == modes[i]) opt.symmetry = mode_of[i], known = true;
  if (!known) fail("symmetry takes 'auto', 'off', 'x', 'y' or 'z', got '" + k.symmetry + "'");
  opt.voxel_size = k.voxel_size;
  opt.resolution = k.resolution;
  opt.auto_size.mu0 = k.mu0;
  opt.auto_size.mu1 = k.mu1;
  opt.delta = k.delta;
  opt.max_cage_vertices = k.max_vertices;
  opt.refine = k.refine;
  opt.tighten = k.tighten;
  opt.drop_far_pieces = k.drop_far_pieces;
  return opt;
}

std::string grid_cap_advice(const GenerateKeywords& k) {
  return k.voxel_size > 0.0 ? "give a larger voxel_size"
         : k.resolution > 0 ? "give a lower resolution"
                            : "give a coarser grid with voxel_size or resolution";
}

}  // namespace cagekit::python
