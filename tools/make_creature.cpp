// Makes assets/creature.off, cagekit's default model: a four-legged creature (body, legs, neck,
// head, ears, tail) as the CGAL union of ellipsoids, so it has clear broad parts (body, head)
// and narrow parts (legs, tail, ears). Usage: make_creature OUT.off
#include <cmath>
#include <cstdio>

#include "core/generate/cage_union.hpp"
#include "core/mesh/icosphere.hpp"
#include "core/mesh/mesh_io.hpp"

using namespace cagekit;

namespace {

// Ellipsoid with semi-axes r, its first axis turned towards `dir`, centred at c.
Mesh ellipsoid(const Vec3& c, const Vec3& r, const Vec3& dir) {
  Mesh m = icosphere(3);
  const Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), dir.normalized()).toRotationMatrix();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    m.V.row(i) = (c + R * m.V.row(i).transpose().cwiseProduct(r)).transpose();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_creature OUT.off\n");
    return 2;
  }
  std::vector<Mesh> parts = {
      ellipsoid({0, 0, 0}, {1.0, 0.45, 0.42}, {1, 0, 0}),              // body
      ellipsoid({0.95, 0, 0.45}, {0.42, 0.13, 0.13}, {0.6, 0, 1}),     // neck
      ellipsoid({1.25, 0, 0.85}, {0.32, 0.22, 0.22}, {1, 0, -0.3}),    // head
      ellipsoid({1.18, 0.12, 1.08}, {0.16, 0.03, 0.06}, {0, 0.4, 1}),  // ears
      ellipsoid({1.18, -0.12, 1.08}, {0.16, 0.03, 0.06}, {0, -0.4, 1}),
      ellipsoid({-1.25, 0, 0.15}, {0.55, 0.05, 0.05}, {-1, 0, 0.5}),   // tail
  };
  for (double x : {-0.6, 0.6})  // legs
    for (double y : {-0.22, 0.22}) parts.push_back(ellipsoid({x, y, -0.6}, {0.5, 0.09, 0.09}, {0.05, 0, -1}));
  try {
    const UnionResult u = union_meshes(parts, UnionMethod::Corefine);
    save_mesh(u.mesh, argv[1]);
    std::printf("%s: %d vertices, %d faces\n", argv[1], int(u.mesh.V.rows()), int(u.mesh.F.rows()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_creature: %s\n", e.what());
    return 1;
  }
  return 0;
}
