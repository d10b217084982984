// Simulates Algorithm 1's bisection with the paper's f (all P_j^n, shell remnants included; without the
// shell rule and the thin-model probe) for several fine bounds and intervals: a measuring tool.
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "core/generate/decompose.hpp"
#include "tools/searched_model.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/generate/partial_cages.hpp"
#include "core/generate/voxelize.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/unit_scale.hpp"

using namespace cagekit;

int main(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    const auto [model, box, unit] = searched_model(argv[a]);
    const double L = 2 * box.half_extents.maxCoeff(), vol = 8 * box.half_extents.prod();
    std::map<double, double> cache;
    auto f_of = [&](double s) {
      auto it = cache.find(s);
      if (it != cache.end()) return it->second;
      const VoxelGrid grid = voxelize(model, make_voxel_frame(box, s));
      const Decomposition d = decompose(model, grid);
      double f;
      if (grid.count(VoxelClass::Inner) == 0) f = std::numeric_limits<double>::infinity();
      else if (d.paper_narrow_parts == 0) f = 0;
      else {
        std::vector<std::vector<Vec3>> av(d.paper_narrow_parts);
        for (Eigen::Index v = 0; v < model.V.rows(); ++v)
          if (d.vertex_paper_narrow_part[v] >= 0) av[d.vertex_paper_narrow_part[v]].push_back(vertex(model, int(v)));
        double sum = 0;
        int n = 0;
        for (auto& p : av)
          if (!p.empty()) sum += pca_oriented_box(p).shortest_edge() / s, ++n;
        f = n ? sum / n : 0;
      }
      cache[s] = f;
      return f;
    };
    std::printf("%s\n", argv[a]);
    for (double voxels : {64000.0, 4096000.0, double(kMaxVoxels)}) {
      for (auto iv : {std::pair<double, double>{0.5, 0.8}, {0.8, 1.2}, {1.2, 2.0}}) {
        double fine = std::min(L / 8, std::cbrt(vol / voxels)), coarse = L / 3;
        std::printf("  %6.0f [%.1f,%.1f]:", voxels, iv.first, iv.second);
        double chosen = 0;
        bool first = false;
        for (int it = 0; it < 14; ++it) {
          const double s = first ? fine : std::sqrt(fine * coarse);
          first = false;
          const double f = f_of(s);
          std::printf(" %.4g:%.2f", s * unit, f);
          if (f >= iv.first && f <= iv.second) { chosen = s; break; }
          if (f < iv.first) fine = s; else coarse = s;
          if (coarse < 1.01 * fine) break;
        }
        std::printf("  => %s %.4g\n", chosen > 0 ? "PAPER" : "none", chosen * unit);
      }
    }
  }
}
