// cagekit-bench-deform: binding and deformation speed (not a test; prints figures).
// Per model: generate its cage (auto size), bind, full deform (every cage vertex moved), update
// for one dragged cage vertex (one column), weight memory. Then armadillo subdivided to 1.66M
// vertices with the armadillo cage. Usage: cagekit-bench-deform [--no-big]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/cage_deformer.hpp"
#include "core/generate_cage.hpp"
#include "core/mesh_io.hpp"

using namespace cagekit;

namespace {

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

Mesh subdivide(const Mesh& m) {  // each triangle into four (midpoints)
  std::map<std::pair<int, int>, int> mid;
  std::vector<Vec3> v;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) v.push_back(vertex(m, int(i)));
  auto midpoint = [&](int a, int b) {
    auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    v.push_back(0.5 * (v[a] + v[b]));
    return mid[key] = int(v.size()) - 1;
  };
  Mesh out;
  out.F.resize(m.F.rows() * 4, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << b, bc, ab;
    out.F.row(4 * f + 2) << c, ca, bc;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  out.V.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) out.V.row(Eigen::Index(i)) = v[i].transpose();
  return out;
}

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
