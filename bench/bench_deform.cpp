// cagekit-bench-deform: binding and deformation speed (not a test; prints figures).
// Per model and coordinates (mean value, then Green): generate its cage (auto size), bind, full
// deform (every cage vertex moved), update for one dragged cage vertex (MVC: one column; Green:
// also the psi columns of its faces; the fastest of 5 frames of one drag), weight memory, and Green's bind time over MVC's. Then
// armadillo subdivided to 1.66M vertices with the armadillo cage. Usage: cagekit-bench-deform [--no-big]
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

// Prints one row; returns the bind time.
double row(const std::string& name, const Mesh& model, const Mesh& cage, Coordinates kind, double mvc_bind) {
  int progress_calls = 0;
  BindOptions opt;
  opt.coordinates = kind;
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
  }
  for (int r = 0; r < 5; ++r) {  // the frames of one drag: the same vertex, nothing else between
    const Eigen::Vector3f to = c.row(0).transpose() + Eigen::Vector3f(0.01f, 0.0f, -0.01f);
    const double t2 = now_ms();
    d.move_vertex(c, x, 0, to);
    one = std::min(one, now_ms() - t2);
  }
  const double bytes = double(d.weight_bytes());
  char ratio[16] = "";
  if (mvc_bind > 0.0) std::snprintf(ratio, sizeof ratio, "%.2f", bind / mvc_bind);
  std::printf("| %-16s | %-5s | %8d | %6d | %6d | %9.1f | %5s | %7.2f | %7.3f | %8.1f | %6.0f | %5d |\n", name.c_str(),
              coordinates_name(kind), int(model.V.rows()), int(cage.V.rows()), int(cage.F.rows()), bind, ratio, full, one,
              bytes / 1048576.0, bytes / double(model.V.rows()), progress_calls);
  std::fflush(stdout);
  return bind;
}

void rows(const std::string& name, const Mesh& model, const Mesh& cage) {
  const double mvc = row(name, model, cage, Coordinates::MeanValue, 0.0);
  row(name, model, cage, Coordinates::Green, mvc);
}

}  // namespace

int main(int argc, char** argv) {
  const bool big = !(argc > 1 && !std::strcmp(argv[1], "--no-big"));
  std::printf("| model            | coordinates | model V  | cage V | cage F | bind ms   | bind / MVC | full ms | one ms  | weights MiB | bytes per vertex | progress calls |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  Mesh armadillo, armadillo_cage;
  for (const char* n : {"cow", "bunny00", "armadillo"}) {
    try {
      const Mesh m = load_mesh(std::string(CAGEKIT_DATA_DIR) + "/" + n + ".off");
      const Mesh cage = generate_cage(m, GenerateOptions{}).cage;
      rows(n, m, cage);
      if (std::string(n) == "armadillo") armadillo = m, armadillo_cage = cage;
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s\n", n, e.what());
    }
  }
  if (big && armadillo.V.rows() > 0) rows("armadillo x64", subdivide(subdivide(subdivide(armadillo))), armadillo_cage);
  return 0;
}
