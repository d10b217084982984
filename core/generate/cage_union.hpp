// Boolean union of the partial cages with CGAL (paper, section 3.4).
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

enum class UnionMethod {
  Corefine,  // PMP::corefine_and_compute_union, exact constructions, parts that are clearly
             // apart united in one step; fast
  Nef,       // Nef_polyhedron_3 (the paper's choice); robust, slow
};

struct UnionResult {
  Mesh mesh;            // closed, outward oriented triangle mesh
  std::string path;     // what ran: "corefine", "nef", or "corefine->nef" after a fallback
  std::string fallback_reason;  // why the first method was abandoned, if it was
};

// Union of closed, 2-manifold, self-intersection-free, outward oriented triangle meshes.
// The preferred method runs first; if it fails the other one is tried. Computations are exact
// (Epeck); only the result is rounded to double. Throws Error when `parts` is empty or both
// methods fail.
UnionResult union_meshes(const std::vector<Mesh>& parts, UnionMethod preferred);

const char* to_string(UnionMethod m);

}  // namespace cagekit
