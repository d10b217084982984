// cagekit-bench: the paper's Table 1 on this machine. Not a test: it prints figures.
// Per model: auto-sized run (voxel size chosen by Algorithm 1), then fixed-size runs at that
// size (the fastest of 5, of 2 for models over 200000 faces: the timings in the table), then the
// Nef union of the same partial cages.
// Usage: cagekit-bench [--no-nef] [--no-big] [--iterations] [MODEL.off ...]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "bench_support.hpp"

using namespace cagekit;
using bench::now_ms;
using bench::subdivide;

namespace {

bool g_iterations = false;  // --iterations: print Algorithm 1's steps per model

struct Model {
  std::string name;
  Mesh mesh;
  double load_ms;
};

void row(const Model& m, bool nef) {
  try {
    GenerateOptions autoopt;
    const double t0 = now_ms();
    const CageResult a = generate_cage(m.mesh, autoopt);
    const double auto_ms = now_ms() - t0;
    if (g_iterations)
      for (const auto& it : a.auto_size.iterations)
        std::printf("|   s %.4g f %.3f narrow %d inner %lld broad %.2f volume %.4g\n", it.voxel_size, it.f,
                    it.narrow_parts, (long long)it.inner_voxels, it.broad_fraction, it.partial_volume);

    // The fixed-size run repeated (timings vary by 10-40% from run to run here): the fastest.
    GenerateOptions fixed;
    fixed.voxel_size = a.voxel_size;
    CageResult r;
    double fixed_ms = 0.0;
    const int runs = m.mesh.F.rows() > 200000 ? 2 : 5;
    for (int run = 0; run < runs; ++run) {
      const double t1 = now_ms();
      CageResult c = generate_cage(m.mesh, fixed);
      const double ms = now_ms() - t1;
      if (run == 0 || ms - c.ms.evaluate < fixed_ms - r.ms.evaluate) r = std::move(c), fixed_ms = ms;
    }

    double nef_ms = -1;
    if (nef) {
      const std::vector<Mesh> pieces = union_inputs(r.partial);
      const double t2 = now_ms();
      (void)union_meshes(pieces, UnionMethod::Nef);
      nef_ms = now_ms() - t2;
    }
    const Eigen::Vector3i g = r.grid.frame.interior_dims();
    char grid[32];
    std::snprintf(grid, sizeof grid, "%dx%dx%d", g.x(), g.y(), g.z());
    const double gen_ms = fixed_ms - r.ms.evaluate;  // generation without the verification
    std::printf("| %-14s | %8d | %8d | %5d | %-9s | %8.4g | %7.1f | %7.1f | %7.1f | %7.1f | %7.1f | %8.1f | %8.1f | %5.1f | %5.3f | %-5s |\n",
                m.name.c_str(), int(m.mesh.V.rows()), int(m.mesh.F.rows()), int(r.cage.V.rows()), grid,
                r.voxel_size, m.load_ms, r.ms.voxelize, r.ms.union_, r.ms.refine, gen_ms,
                r.ms.evaluate, nef_ms, auto_ms / fixed_ms, r.evaluation.quality,
                r.evaluation.checks.encloses ? "pass" : "FAIL");
    if (nef_ms >= 0) std::printf("|   (union: corefine %.1f ms, nef %.1f ms, %.1fx)\n", r.ms.union_, nef_ms, nef_ms / r.ms.union_);
  } catch (const std::exception& e) {
    std::printf("| %-14s | error: %s\n", m.name.c_str(), e.what());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bool nef = true, big = true;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-nef")) nef = false;
    else if (!std::strcmp(argv[i], "--no-big")) big = false;
    else if (!std::strcmp(argv[i], "--iterations")) g_iterations = true;
    else if (argv[i][0] == '-') {
      std::fprintf(stderr, "usage: cagekit-bench [--no-nef] [--no-big] [--iterations] [MODEL ...]\n"
                           "  default models: cow dino hand elephant camel bunny00 armadillo (CGAL data)\n"
                           "  --no-nef: skip the Nef union; --no-big: skip the subdivided x16 models;\n"
                           "  --iterations: print Algorithm 1's steps\n");
      return std::strcmp(argv[i], "--help") && std::strcmp(argv[i], "-h") ? 2 : 0;
    } else paths.push_back(argv[i]);
  }
  if (paths.empty())
    for (const char* n : {"cow", "dino", "hand", "elephant", "camel", "bunny00", "armadillo"})
      paths.push_back(std::string(CAGEKIT_DATA_DIR) + "/" + n + ".off");
  std::printf("| model          | model V  | model F  | cage V| grid      | voxel    | load ms | vox ms  | union ms| refine ms| gen ms  | check ms | nef ms   | auto/fixed | E_c | checks |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Model> models;
  for (const std::string& p : paths) {
    const double t0 = now_ms();
    try {
      Model m{p.substr(p.find_last_of('/') + 1), load_mesh(p), 0};
      m.load_ms = now_ms() - t0;
      m.name = m.name.substr(0, m.name.find('.'));
      row(m, nef);
      if (big && m.name == "armadillo") {
        Model b{"armadillo x16", subdivide(subdivide(m.mesh)), 0};
        row(b, false);
      }
      if (big && m.name == "bunny00") {
        Model b{"bunny00 x16", subdivide(subdivide(m.mesh)), 0};
        row(b, false);
      }
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s\n", p.c_str(), e.what());
    }
  }
  return 0;
}
