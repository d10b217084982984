// cagekit.generate's keyword arguments -> GenerateOptions, checked as cagekit-cli generate checks
// its flags (the same rules, messages naming the keywords). Bad values raise ValueError.
#pragma once
#include <string>

#include "core/generate/generate_cage.hpp"

namespace cagekit::python {

// One field per cagekit-cli generate option; defaults are the CLI's.
struct GenerateKeywords {
  int max_vertices = 0;     // --max-vertices N: 0 no budget, else at least 4
  double voxel_size = 0.0;  // --voxel-size S: 0 automatic (or resolution), else positive, finite
  int resolution = 0;       // --resolution N: 0 automatic (or voxel_size), else 1 to 1e6
  double mu0 = AutoSizeOptions{}.mu0;  // --mu0 --mu1 (0.8, 1.2): 0 < mu0 <= mu1, checked even
  double mu1 = AutoSizeOptions{}.mu1;  // when unused
  double delta = 0.0;                  // --delta D: finite; 0 the voxel size, negative no collapses
  bool tighten = true;                 // false: --no-tighten
  bool refine = true;                  // false: --no-refine
  std::string union_method = "corefine";  // --union corefine|nef
  bool drop_far_pieces = false;           // --drop-far-pieces
  std::string symmetry = "off";           // --symmetry auto|off|x|y|z
};

GenerateOptions generate_options(const GenerateKeywords& k);

// The CLI's advice for a grid over the voxel cap, with the keyword given.
std::string grid_cap_advice(const GenerateKeywords& k);

}  // namespace cagekit::python
