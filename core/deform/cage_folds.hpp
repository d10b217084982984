// Where a deformation folds the cage: faces that meet other faces (the deformed cage intersects
// itself) and faces turned over from their rest orientation. A folded cage still deforms the
// model, but not as the user expects: the editor warns while editing, `deform --report` says so.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct CageFolds {
  bool self_intersecting = false;
  std::vector<int> intersecting_faces;  // meet another face but in shared corners and edges
  std::vector<int> inverted_faces;      // normal turned by more than 90 degrees, or collapsed
  std::vector<int> folded;              // faces in either list, ascending, each once
  int folded_faces() const { return int(folded.size()); }
};

// rest: the closed cage at rest; deformed: its vertex positions after the edit (#V x 3, the
// rest cage's vertex count). Throws Error when the counts differ.
CageFolds find_cage_folds(const Mesh& rest, const Points& deformed);

}  // namespace cagekit
