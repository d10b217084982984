// cagekit-bench-deform: binding and deformation speed (not a test; prints figures).
// Per model: generate its cage (auto size), bind, full deform (every cage vertex moved), update
// for one dragged cage vertex (one column), weight memory. Then armadillo subdivided to 1.66M
// vertices with the armadillo cage. Usage: cagekit-bench-deform [--no-big]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/deform/cage_deformer.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "bench_support.hpp"

using namespace cagekit;
using bench::now_ms;
using bench::subdivide;

namespace {

void row(const std::string& name, const Mesh& model, const Mesh& cage) {
  int progress_calls = 0;
  BindOptions opt;
  opt.progress = [&](double) { return ++progress_calls, true; };
  const double t0 = now_ms();
  const CageDeformer d(cage, model.V, opt);
  const double bind = now_ms() - t0;
  Eigen::MatrixXf c = cage.V.cast<float>(), x;
  d.deform_into(c, x);
  c.array() += 0.01f;
  double full = 1e300, one = 1e300;
  for (int r = 0; r < 5; ++r) {
    const double t1 = now_ms();
    d.deform_into(c, x);
    full = std::min(full, now_ms() - t1);
    const double t2 = now_ms();
    d.apply_vertex_displacement(x, r % d.cage_vertices(), Vec3(0.01, 0.0, -0.01));
    one = std::min(one, now_ms() - t2);
  }
  const double bytes = double(d.weights().size()) * sizeof(float);
  std::printf("| %-16s | %8d | %6d | %6d | %9.1f | %7.2f | %7.3f | %8.1f | %4.1f | %5d |\n", name.c_str(),
              int(model.V.rows()), int(cage.V.rows()), int(cage.F.rows()), bind, full, one, bytes / 1048576.0,
              bytes / (double(model.V.rows()) * cage.V.rows()), progress_calls);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const bool big = !(argc > 1 && !std::strcmp(argv[1], "--no-big"));
  std::printf("| model            | model V  | cage V | cage F | bind ms   | full ms | one ms  | weights MiB | B/(v*c) | progress calls |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  Mesh armadillo, armadillo_cage;
  for (const char* n : {"cow", "bunny00", "armadillo"}) {
    try {
      const Mesh m = load_mesh(std::string(CAGEKIT_DATA_DIR) + "/" + n + ".off");
      const Mesh cage = generate_cage(m, GenerateOptions{}).cage;
      row(n, m, cage);
      if (std::string(n) == "armadillo") armadillo = m, armadillo_cage = cage;
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s\n", n, e.what());
    }
  }
  if (big && armadillo.V.rows() > 0) row("armadillo x64", subdivide(subdivide(subdivide(armadillo))), armadillo_cage);
  return 0;
}
