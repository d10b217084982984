// cagekit-sweep: generate --auto on every closed mesh of a folder (default: libcgal-demo's
// data/meshes) in four poses (as given, a random rotation, a non-uniform scale, a translation far
// away) and print a table with every check, failures first, then pose stability.
// Usage: cagekit-sweep [--data DIR] [--only NAME,...] [--out TABLE.md] [--keep-failures DIR] [--jobs N]
//                      [--seed N]
// (--keep-failures writes the posed input of every failed row, to reproduce it; --seed N draws
// other rotations and translations, 0 being those of the ctest run.)
// Exit status: 0 when every row passes every check, 1 otherwise.
#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>

#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/mesh_topology.hpp"

using namespace cagekit;
namespace fs = std::filesystem;

namespace {

struct Row {
  std::string model, pose;
  int model_vertices = 0, cage_vertices = 0;
  double voxel_size = 0, quality = 0, volume_ratio = 0, min_angle = 0, ms = 0;
  std::string source;
  std::string result;  // "pass", the failed checks, or the error
  bool ok = false;
};

Mesh posed(const Mesh& m, const std::string& pose, unsigned seed) {
  Mesh out = m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 centre = 0.5 * (m.V.colwise().maxCoeff() + m.V.colwise().minCoeff()).transpose();
  const double size = bounding_diagonal(m.V);
  Mat3 A = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  if (pose == "rotated") {
    A = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  } else if (pose == "scaled") {
    A = Eigen::Vector3d(1.0, 0.55, 1.7).asDiagonal();
  } else if (pose == "far") {
    t = Vec3(u(rng), u(rng), u(rng)).normalized() * 1e4 * size;
  }
  if (pose == "as given") return out;  // untouched: (v - c) + c is not always v in floating point
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    out.V.row(i) = (A * (vertex(m, int(i)) - centre) + centre + t).transpose();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = CAGEKIT_DATA_DIR, out_path, keep_dir;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> only;
  unsigned seed = 0;  // varies the random rotation and translation (0: the table in the README)
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out_path = argv[++i];
    else if (!std::strcmp(argv[i], "--keep-failures") && i + 1 < argc) keep_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--jobs") && i + 1 < argc) jobs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = unsigned(std::strtoul(argv[++i], nullptr, 10));
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      std::stringstream ss(argv[++i]);
      for (std::string n; std::getline(ss, n, ',');) only.push_back(n);
    } else {
      const bool help = !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h");
      std::fprintf(help ? stdout : stderr, "usage: cagekit-sweep [--data DIR] [--only NAME,...] [--out TABLE.md] [--keep-failures DIR] [--jobs N] [--seed N]\n");
      return help ? 0 : 2;
    }
  }
  std::vector<fs::path> files;
  try {
    if (!keep_dir.empty()) fs::create_directories(keep_dir);
    for (const auto& e : fs::directory_iterator(data))
      if (e.is_regular_file() && is_supported_mesh_extension(e.path().string())) files.push_back(e.path());
  } catch (const fs::filesystem_error& e) {
    std::fprintf(stderr, "cagekit-sweep: %s\n", e.what());
    return 1;
  }
  std::sort(files.begin(), files.end());
  // --only takes file names with or without their extension; one that names no file is an
  // error (a misspelt name gave "0 of 0 rows pass" and exit 0).
  for (std::string& n : only) {
    const auto named = [&](const fs::path& f) { return f.filename().string() == n || f.stem().string() == n; };
    const auto it = std::find_if(files.begin(), files.end(), named);
    if (it == files.end()) {
      std::fprintf(stderr, "cagekit-sweep: --only %s: no such mesh in %s\n", n.c_str(), data.c_str());
      return 2;
    }
    n = it->filename().string();
  }
  std::mutex results;  // guards rows, skipped, stability and stderr
  std::vector<Row> rows;
  std::vector<std::string> skipped;
  std::vector<std::pair<std::string, double>> stability;
  auto sweep_one = [&](const fs::path& p) {
    const std::string name = p.filename().string();
    if (!only.empty() && std::find(only.begin(), only.end(), p.filename().string()) == only.end()) return;
    Mesh m;
    try {
      m = load_mesh(p.string());
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(results);
      skipped.push_back(name + " (cannot load: " + e.what() + ")");
      return;
    }
    const TopologyReport topo = check_topology(m);
    if (m.F.rows() == 0 || topo.border_edges > 0) {  // closed: no border (non-manifold edges are fine)
      std::lock_guard<std::mutex> lock(results);
      skipped.push_back(name + (m.F.rows() == 0 ? std::string(" (no faces: a point cloud)")
                                                : " (open: " + std::to_string(topo.border_edges) + " border edges)"));
      return;
    }
    int lo = 1 << 30, hi = 0;
    for (const char* pose : {"as given", "rotated", "scaled", "far"}) {
      Row r;
      r.model = name;
      r.pose = pose;
      r.model_vertices = int(m.V.rows());
      const auto t0 = std::chrono::steady_clock::now();
      const Mesh input = posed(m, pose, unsigned(std::hash<std::string>()(name)) ^ (seed * 2654435761u));
      try {
        const CageResult c = generate_cage(input, GenerateOptions{});
        r.cage_vertices = int(c.cage.V.rows());
        r.voxel_size = c.voxel_size;
        r.quality = c.evaluation.quality;
        r.volume_ratio = c.evaluation.volume_ratio;
        r.min_angle = c.evaluation.min_angle_degrees;
        r.source = c.cage_source;
        r.ok = c.evaluation.checks.all_pass();
        r.result = r.ok ? "pass" : c.evaluation.checks.failures();
        lo = std::min(lo, r.cage_vertices);
        hi = std::max(hi, r.cage_vertices);
      } catch (const std::exception& e) {
        r.result = std::string("error: ") + e.what();
      }
      if (!r.ok && !keep_dir.empty()) {
        std::string file = p.stem().string() + "-" + pose + ".off";
        std::replace(file.begin(), file.end(), ' ', '_');
        save_mesh(input, (fs::path(keep_dir) / file).string());
      }
      r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(results);
      std::fprintf(stderr, "%-28s %-9s %6d -> %5d  %s\n", name.c_str(), pose, r.model_vertices, r.cage_vertices,
                   r.result.c_str());
      rows.push_back(r);
    }
    std::lock_guard<std::mutex> lock(results);
    if (hi > 0) stability.emplace_back(name, double(hi) / std::max(1, lo));
  };
  // Models in parallel (each generation is mostly single-threaded); rows sorted afterwards.
  std::atomic<size_t> next{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < jobs; ++t)
    workers.emplace_back([&] {
      for (size_t i; (i = next++) < files.size();) sweep_one(files[i]);
    });
  for (auto& w : workers) w.join();
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.model < b.model; });
  std::sort(skipped.begin(), skipped.end());
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return !a.ok && b.ok; });
  std::ostringstream t;
  int passed = 0;
  for (const Row& r : rows) passed += r.ok;
  t << "| model | pose | model V | cage V | voxel | E_c | volume ratio | min angle | cage from | ms | checks |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int tightened = 0;
  for (const Row& r : rows) {
    char line[640];
    std::snprintf(line, sizeof line, "| %s | %s | %d | %d | %.4g | %.3f | %.3f | %.1f | %s | %.0f | %s |\n",
                  r.model.c_str(), r.pose.c_str(), r.model_vertices, r.cage_vertices, r.voxel_size, r.quality,
                  r.volume_ratio, r.min_angle, r.source.c_str(), r.ms, r.result.c_str());
    t << line;
    tightened += r.source == "tightened wrap";
  }
  std::sort(stability.begin(), stability.end(), [](auto& a, auto& b) { return a.second > b.second; });
  t << "\n" << passed << " of " << rows.size() << " rows pass every check; " << tightened
    << " cages come from the tightened wrap.\n";
  if (!stability.empty())
    t << "Worst pose stability (largest / smallest cage vertex count over the poses): " << stability[0].first
      << " " << stability[0].second << "; models over 1.25: "
      << std::count_if(stability.begin(), stability.end(), [](auto& s) { return s.second > 1.25; }) << " of "
      << stability.size() << ".\n";
  t << "Skipped (" << skipped.size() << "):";
  for (const auto& s : skipped) t << " " << s << ";";
  t << "\n";
  std::fputs(t.str().c_str(), stdout);
  if (!out_path.empty()) write_file_atomically(out_path, t.str());
  return passed == int(rows.size()) ? 0 : 1;
}
