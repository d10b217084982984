// Measures readings of Algorithm 1's f over voxel sizes (docs/method.md, auto size): a tool for
// the measurements, not part of the product.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/generate/decompose.hpp"
#include "tools/searched_model.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/generate/partial_cages.hpp"
#include "core/generate/voxelize.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/unit_scale.hpp"

using namespace cagekit;

static double mean(const std::vector<double>& v) {
  if (v.empty()) return 0;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
static double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int main(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    const auto [model, box, unit] = searched_model(argv[a]);
    const double L = 2 * box.half_extents.maxCoeff(), vol = 8 * box.half_extents.prod();
    const double sf = std::min(L / 8, std::cbrt(vol / 8000)), sc = L / 3;
    std::printf("%s  s_f %.4g s_c %.4g (unit-scaled)\n", argv[a], sf, sc);
    std::printf("%8s %5s %5s %4s | %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s\n", "s", "comp", "parts", "all", "aV", "aVmed", "aVw", "cV", "pV", "pBox",
                "cC", "pC", "cVmed", "pVmed", "pVw", "cVw");
    const int n = 14;
    for (int i = 0; i < n; ++i) {
      const double s = sf * std::pow(2.0, double(i - 3) / 4.0);
      const VoxelGrid grid = voxelize(model, make_voxel_frame(box, s));
      const Decomposition d = decompose(model, grid);
      const int nc = d.narrow_components, np = d.narrow_parts;
      std::vector<std::vector<Vec3>> cv(nc), pv(np), cc(nc), pc(np), av(d.paper_narrow_parts);
      for (Eigen::Index v = 0; v < model.V.rows(); ++v)
        if (d.vertex_paper_narrow_part[v] >= 0) av[d.vertex_paper_narrow_part[v]].push_back(vertex(model, int(v)));
      for (Eigen::Index v = 0; v < model.V.rows(); ++v) {
        if (d.vertex_narrow_component[v] >= 0) cv[d.vertex_narrow_component[v]].push_back(vertex(model, int(v)));
        if (d.vertex_narrow_part[v] >= 0) pv[d.vertex_narrow_part[v]].push_back(vertex(model, int(v)));
      }
      // component of each narrow voxel: via vertices is not available; use narrow_part -> component map from vertices
      std::vector<int> part_comp(np, -1);
      for (Eigen::Index v = 0; v < model.V.rows(); ++v)
        if (d.vertex_narrow_part[v] >= 0) part_comp[d.vertex_narrow_part[v]] = d.vertex_narrow_component[v];
      for (size_t id = 0; id < d.narrow_part.size(); ++id) {
        const int p = d.narrow_part[id];
        if (p < 0) continue;
        const Eigen::Vector3i c = grid.frame.cell(int64_t(id));
        const Vec3 w = grid.frame.to_world(c.cast<double>() + Vec3::Constant(0.5));
        pc[p].push_back(w);
        if (part_comp[p] >= 0) cc[part_comp[p]].push_back(w);
      }
      auto edges = [&](const std::vector<std::vector<Vec3>>& sets, std::vector<double>* w = nullptr) {
        std::vector<double> e;
        for (const auto& pts : sets)
          if (pts.size() >= 1) {
            e.push_back(pca_oriented_box(pts).shortest_edge() / s);
            if (w) w->push_back(double(pts.size()));
          }
        return e;
      };
      auto wmean = [](const std::vector<double>& e, const std::vector<double>& w) {
        double s = 0, t = 0;
        for (size_t i = 0; i < e.size(); ++i) s += e[i] * w[i], t += w[i];
        return t > 0 ? s / t : 0.0;
      };
      std::vector<double> wc, wp;
      std::vector<double> wa;
      const auto eav = edges(av, &wa);
      const auto ecv = edges(cv, &wc), epv = edges(pv, &wp), ecc = edges(cc), epc = edges(pc);
      std::vector<double> epb;
      for (const auto& b : d.narrow_boxes) epb.push_back(b.shortest_edge() / s);
      const bool inner = grid.count(VoxelClass::Inner) > 0;
      std::printf("%8.4g %5d %5d %4d | %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f%s\n", s * unit, nc, np, d.paper_narrow_parts, mean(eav), median(eav), wmean(eav, wa),
                  mean(ecv), mean(epv), mean(epb), mean(ecc), mean(epc), median(ecv), median(epv), wmean(epv, wp),
                  wmean(ecv, wc), inner ? "" : "  (no inner)");
    }
  }
}
