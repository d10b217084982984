// Makes assets/creature.off, cagekit's default model: a four-legged creature (body, legs, neck,
// head, ears, tail) as the CGAL union of ellipsoids, so it has clear broad parts (body, head)
// and narrow parts (legs, tail, ears). Usage: make_creature OUT.off
#include <cmath>
#include <cstdio>
#include <map>

#include "core/cage_union.hpp"
#include "core/mesh_io.hpp"

using namespace cagekit;

namespace {

// Unit sphere: icosahedron subdivided `levels` times, vertices projected onto the sphere.
Mesh icosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                       {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (auto [a, b, c] : f) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = next;
  }
  Mesh m;
  m.V.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(Eigen::Index(i)) = v[i].transpose();
  m.F.resize(Eigen::Index(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(Eigen::Index(i)) << f[i][0], f[i][1], f[i][2];
  return m;
}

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
