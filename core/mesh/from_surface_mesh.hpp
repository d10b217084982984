// A CGAL::Surface_mesh as a Mesh (vertices in the mesh's order, faces as triangles). Header
// only, for the files that already compile CGAL: it needs <CGAL/Surface_mesh.h>.
#pragma once
#include <CGAL/number_utils.h>

#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// Precondition: a triangle mesh (every face has three corners) without removed elements.
template <class SurfaceMesh>
Mesh from_surface_mesh(const SurfaceMesh& sm) {
  Mesh m;
  m.V.resize(Eigen::Index(sm.number_of_vertices()), 3);
  std::vector<int> id(sm.num_vertices(), -1);
  int n = 0;
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    m.V.row(n) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
    id[v.idx()] = n++;
  }
  m.F.resize(Eigen::Index(sm.number_of_faces()), 3);
  int f = 0;
  for (auto face : sm.faces()) {
    int k = 0;
    for (auto v : vertices_around_face(sm.halfedge(face), sm)) m.F(f, k++) = id[v.idx()];
    ++f;
  }
  return m;
}

}  // namespace cagekit
