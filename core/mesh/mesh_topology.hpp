// Combinatorial checks of triangle meshes: closed, 2-manifold, consistently oriented.
#pragma once
#include <cstdint>
#include <vector>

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
// check_topology(mesh).oriented, without the vertex fans (half the time on a large mesh).
bool consistently_oriented(const Mesh& mesh);

// The mesh's vertices in connected pieces (two vertices are connected when a face holds both; a
// vertex no face uses is a piece of its own): per piece, one of its vertices and its size.
struct MeshPieces {
  std::vector<int> representative;
  std::vector<int64_t> size;
  std::vector<int> piece_of_vertex;  // per vertex, its piece's index
};
MeshPieces vertex_pieces(const Mesh& mesh);

// Volume enclosed by a closed, oriented mesh (divergence theorem; positive when outward).
double signed_volume(const Mesh& mesh);

}  // namespace cagekit
