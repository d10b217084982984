// Combinatorial checks of triangle meshes: closed, 2-manifold, consistently oriented.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct TopologyReport {
  bool closed = false;      // every edge has exactly two faces (no border)
  bool manifold = false;    // every edge has at most two faces and every vertex one fan
  bool oriented = false;    // neighbouring faces traverse their shared edge in opposite ways
  int components = 0;       // connected components of faces
  int border_edges = 0;
  int nonmanifold_edges = 0;
  int nonmanifold_vertices = 0;
};

TopologyReport check_topology(const Mesh& mesh);

// Volume enclosed by a closed, oriented mesh (divergence theorem; positive when outward).
double signed_volume(const Mesh& mesh);

}  // namespace cagekit
