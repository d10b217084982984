// prototype
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/evaluate.hpp"
#include "core/generate_cage.hpp"
#include "core/mesh_io.hpp"
#include "core/model_clearance.hpp"
#include "core/tighten_cage.hpp"
#include "core/wrap_model.hpp"
#include "core/mesh_topology.hpp"
#include "bench_support.hpp"
#include "stock_cage.hpp"

using namespace cagekit;
using bench::now_ms;

int main(int argc, char** argv) {
  double alpha = std::atof(getenv("ALPHA") ? getenv("ALPHA") : "0.05");
  double offset = std::atof(getenv("OFFSET") ? getenv("OFFSET") : "0.003");
  for (int i = 1; i < argc; ++i) {
    const Mesh model = load_mesh(std::string(CAGEKIT_DATA_DIR) + "/" + argv[i] + ".off");
    const double vm = std::abs(signed_volume(model));
    double t0 = now_ms();
    bench::StockCage st = bench::stock_cage(model);
    double stock_ms = now_ms() - t0;
    const double sr = std::abs(signed_volume(st.cage)) / vm;
    const int N = int(st.cage.V.rows());
    t0 = now_ms();
    const double diag = bounding_diagonal(model.V);
    Mesh wrap = wrap_model(model, alpha * diag, offset * diag);
    double wrap_ms = now_ms() - t0;
    ModelClearance clear(model);
    double cl_ms = now_ms() - t0 - wrap_ms;
    TightenOptions o;
    if (getenv("SWEEPS")) o.sweeps = atoi(getenv("SWEEPS"));
    o.max_vertices = N;
    o.margin = 1e-4 * diag;
    TightenStats ts;
    Mesh cage = tighten_cage(wrap, model.V, clear, o, &ts);
    double ms = now_ms() - t0;
    const double r = std::abs(signed_volume(cage)) / vm;
    CageChecks ch = check_cage(cage, model);
    if (getenv("TODAY")) {
      GenerateOptions g; g.max_cage_vertices = N;
      const double t1 = now_ms();
      CageResult today = generate_cage(model, g);
      const TriangleQuality tq = triangle_quality(today.cage);
      std::printf("  today: V %d ratio %.3f ms %.0f min angle %.2f median AR %.2f\n", int(today.cage.V.rows()), today.evaluation.volume_ratio, now_ms() - t1, tq.min_angle_degrees, tq.median_aspect_ratio);
    }
    { const TriangleQuality q1 = triangle_quality(cage), q2 = triangle_quality(st.cage);
      std::printf("  ours min angle %.2f AR %.2f | stock min angle %.2f AR %.2f\n", q1.min_angle_degrees, q1.median_aspect_ratio, q2.min_angle_degrees, q2.median_aspect_ratio); }
    std::printf("%-10s stock V %d ratio %.3f ms %.0f (wrap %.0f) | ours V %d ratio %.3f ms %.0f (wrap %d V %.0f ms, ratio %.3f; clear %.0f) coll %d (%.0f ms) sweeps %.0f ms moves %d flips %d refused %d checks %s\n",
                argv[i], N, sr, stock_ms, st.wrap_ms, int(cage.V.rows()), r, ms, int(wrap.V.rows()), wrap_ms,
                std::abs(signed_volume(wrap)) / vm, cl_ms, ts.collapses, ts.collapse_ms, ts.sweep_ms, ts.moves, ts.flips, ts.refused,
                ch.encloses ? "pass" : ch.failures().c_str());
    std::fflush(stdout);
  }
}
