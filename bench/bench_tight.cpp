// cagekit-bench-tight: tightness against the stock CGAL recipe (stock_cage.hpp), in one process
// on the same models. Not a test: it prints figures. Per model: the stock cage's vertex count,
// volume ratio and time; cagekit's (`generate --max-vertices N`) at that count, timed without
// the verification (the stock recipe verifies nothing); cagekit at budgets 40, 65, 100, 150 and
// at --auto; then the paper's Table 1 sizes with the volume ratios its E_c allows (S <= 1).
// Usage: cagekit-bench-tight [--sweeps N] [--wrap-alpha A] [--wrap-offset O] [MODEL ...]
// (names in the CGAL data, or paths; the options set GenerateOptions' tightening, to compare).
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include "core/evaluate/evaluate.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "bench_support.hpp"
#include "stock_cage.hpp"

using namespace cagekit;
using bench::now_ms;

namespace {

struct Run {
  int vertices = 0;
  double ratio = 0, ms = 0, min_angle = 0, aspect = 0;
  double wrap_ms = 0;  // of ms: the alpha wrap both recipes start from
  bool pass = false;
  std::string source;
};

Run measure(const Mesh& cage, const Mesh& model, const ModelMeasure& measured, double ms) {
  Run r;
  const Evaluation e = evaluate_quality(cage, measured);
  r.vertices = e.cage_vertices;
  r.ratio = e.volume_ratio;
  r.min_angle = e.min_angle_degrees;
  r.aspect = e.median_aspect_ratio;
  r.pass = check_cage(cage, model).encloses;
  r.ms = ms;
  return r;
}

GenerateOptions g_options;  // --sweeps, --wrap-alpha, --wrap-offset change its tightening

Run cagekit_run(const Mesh& model, const ModelMeasure& measured, int budget) {
  GenerateOptions opt = g_options;
  opt.max_cage_vertices = budget;
  opt.evaluate = false;
  const double t0 = now_ms();
  const CageResult c = generate_cage(model, opt);
  Run r = measure(c.cage, model, measured, now_ms() - t0);
  r.source = c.cage_source;
  r.wrap_ms = c.ms.wrap;
  return r;
}

std::string path_of(const std::string& name) {
  return name.find('/') != std::string::npos ? name : std::string(CAGEKIT_DATA_DIR) + "/" + name + ".off";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--sweeps") g_options.tighten_sweeps = std::atoi(argv[++i]);
    else if (i + 1 < argc && a == "--wrap-alpha") g_options.wrap_alpha = std::atof(argv[++i]);
    else if (i + 1 < argc && a == "--wrap-offset") g_options.wrap_offset = std::atof(argv[++i]);
    else if (a[0] == '-') {
      std::fprintf(stderr, "usage: cagekit-bench-tight [--sweeps N] [--wrap-alpha A] [--wrap-offset O] [MODEL ...]\n"
                           "  default: cow armadillo dino elephant camel bunny00 hand (CGAL data)\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    } else names.push_back(a);
  }
  if (names.empty()) names = {"cow", "armadillo", "dino", "elephant", "camel", "bunny00", "hand"};
  std::printf("| model | stock V | stock ratio | stock ms (wrap) | cagekit V | ratio | ms (wrap) | excess / stock | time / stock "
              "| min angle stock / cagekit | checks | 40 | 65 | 100 | 150 | auto |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double excess_sum = 0.0;
  int models = 0, tighter = 0;
  struct Paper {
    const char* model;
    int vertices;
    double bound;
  };
  const Paper paper[] = {{"cow", 65, 1.408}, {"bunny00", 94, 1.148}, {"armadillo", 139, 1.197}};
  std::vector<std::string> paper_rows;
  for (const std::string& name : names) {
    try {
      const Mesh model = load_mesh(path_of(name));
      const ModelMeasure measured = measure_model(model);
      const double t0 = now_ms();
      const bench::StockCage stock_result = bench::stock_cage(model);
      Run stock = measure(stock_result.cage, model, measured, now_ms() - t0);
      stock.wrap_ms = stock_result.wrap_ms;
      const Run at_stock = cagekit_run(model, measured, stock.vertices);
      std::string budgets;
      for (int b : {40, 65, 100, 150, 0}) {
        const Run r = cagekit_run(model, measured, b);
        char cell[64];
        std::snprintf(cell, sizeof cell, " %d V %.3f%s |", r.vertices, r.ratio, r.pass ? "" : " FAIL");
        budgets += cell;
      }
      const double excess = (at_stock.ratio - 1.0) / (stock.ratio - 1.0);
      excess_sum += excess, ++models;
      tighter += at_stock.ratio < stock.ratio;
      std::printf("| %s | %d | %.3f | %.0f (%.0f) | %d | %.3f | %.0f (%.0f) | %.2f | %.2f | %.1f / %.1f | %s |%s\n", name.c_str(),
                  stock.vertices, stock.ratio, stock.ms, stock.wrap_ms, at_stock.vertices, at_stock.ratio, at_stock.ms,
                  at_stock.wrap_ms, excess,
                  at_stock.ms / stock.ms, stock.min_angle, at_stock.min_angle, at_stock.pass ? "pass" : "FAIL",
                  budgets.c_str());
      for (const Paper& p : paper)
        if (name == p.model) {
          const Run r = cagekit_run(model, measured, p.vertices);
          char row[160];
          std::snprintf(row, sizeof row, "| %s | %d | <= %.3f | %d | %.3f | %s | %s |", p.model, p.vertices, p.bound,
                        r.vertices, r.ratio, r.ratio <= p.bound ? "within" : "over", r.pass ? "pass" : "FAIL");
          paper_rows.push_back(row);
        }
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s |\n", name.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  if (models > 0)
    std::printf("\n%d of %d models tighter than the stock recipe; excess volume (ratio - 1) on average %.2f of the "
                "stock one\n",
                tighter, models, excess_sum / models);
  if (!paper_rows.empty()) {
    std::printf("\n| paper size | vertices | ratio bound | cagekit V | ratio | | checks |\n|---|---|---|---|---|---|---|\n");
    for (const std::string& r : paper_rows) std::printf("%s\n", r.c_str());
  }
  return 0;
}
