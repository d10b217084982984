// cagekit-bench-files: large models as a user runs them, from a file. Not a test: it prints figures.
// Writes bunny00 and armadillo, each subdivided twice (four times the triangles twice over), as
// ASCII OFF, binary PLY and binary STL into a folder (kept between runs), then per file:
//   - loading in this process (load_mesh, the fastest of 3);
//   - cagekit-cli generate as a child process, --auto and at the auto size: whole process
//     (wall clock), the report's stages, and the child's peak memory.
// Usage: cagekit-bench-files [--folder DIR] [--cli PATH] [--formats off,ply,stl] [--models bunny00,armadillo]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "core/mesh/mesh_io.hpp"

using namespace cagekit;
namespace fs = std::filesystem;

namespace {

// Binary little-endian PLY with float positions and int indices (save_mesh writes ASCII PLY).
void write_binary_ply(const Mesh& m, const std::string& path) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.V.rows()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.F.rows()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bytes = h.str();
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) {
      const float c = float(m.V(v, k));
      bytes.append(reinterpret_cast<const char*>(&c), 4);
    }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    bytes.push_back(char(3));
    bytes.append(reinterpret_cast<const char*>(&m.F(f, 0)), 12);
  }
  write_file_atomically(path, bytes);
}

// A number from the report: the first "key": value after "section" (from the start when empty).
double report_number(const std::string& json, const std::string& section, const std::string& key) {
  const size_t s = section.empty() ? 0 : json.find("\"" + section + "\"");
  if (s == std::string::npos) return -1;
  const size_t k = json.find("\"" + key + "\":", s);
  if (k == std::string::npos) return -1;
  return std::strtod(json.c_str() + k + key.size() + 3, nullptr);  // after "key":
}

struct Run {
  double wall_ms = -1, peak_mib = -1;
  std::string report;
  int code = -1;
};

// Runs the CLI and measures it from outside: wall clock and the child's peak resident memory.
Run run_cli(const std::string& cli, const std::vector<std::string>& args) {
  Run r;
  const double t0 = bench::now_ms();
  std::fflush(stdout);  // else the child would write out what is buffered
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(cli.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout)) _exit(127);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.wall_ms = bench::now_ms() - t0;
  r.peak_mib = double(usage.ru_maxrss) / 1024.0;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string folder = "bench-files", cli = (fs::path(argv[0]).parent_path() / "cagekit-cli").string();
  std::vector<std::string> formats{"off", "ply", "stl"}, models{"bunny00", "armadillo"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--folder") folder = argv[++i];
    else if (i + 1 < argc && a == "--cli") cli = argv[++i];
    else if (i + 1 < argc && a == "--formats") formats = split(argv[++i]);
    else if (i + 1 < argc && a == "--models") models = split(argv[++i]);
    else {
      std::fprintf(stderr, "usage: cagekit-bench-files [--folder DIR] [--cli PATH] [--formats off,ply,stl] [--models bunny00,armadillo]\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  fs::create_directories(folder);
  std::printf("| file | V | F | MiB | load ms | run | whole ms | cli load | auto size | vox+dec | partial+union | refine | tighten | checks | peak MiB | cage V | exit |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& model : models) {
    const std::string base = (fs::path(folder) / (model + "-x16")).string();
    bool have_all = true;
    for (const std::string& f : formats) have_all &= fs::exists(base + "." + f);
    if (!have_all) {
      const Mesh dense = bench::subdivide(bench::subdivide(load_mesh(std::string(CAGEKIT_DATA_DIR) + "/" + model + ".off")));
      save_mesh(dense, base + ".off");
      write_binary_ply(dense, base + ".ply");
      save_mesh(dense, base + ".stl");
    }
    double auto_size = 0.0;
    for (const std::string& f : formats) {
      const std::string file = base + "." + f;
      double load_ms = 1e300;
      Mesh m;
      for (int i = 0; i < 3; ++i) {
        const double t0 = bench::now_ms();
        m = load_mesh(file);
        load_ms = std::min(load_ms, bench::now_ms() - t0);
      }
      const double mib = double(fs::file_size(file)) / (1024.0 * 1024.0);
      for (const bool automatic : {true, false}) {
        const std::string report = base + "-" + f + "-report.json", cage = base + "-" + f + "-cage.obj";
        std::vector<std::string> args{"generate", file, "-o", cage, "--report", report};
        char size[32];
        std::snprintf(size, sizeof size, "%.17g", auto_size);
        if (automatic) args.push_back("--auto");
        else args.insert(args.end(), {"--voxel-size", size});
        if (!automatic && !(auto_size > 0.0)) continue;
        Run r = run_cli(cli, args);
        r.report = read_text(report);
        if (automatic && f == formats.front()) auto_size = report_number(r.report, "", "voxel_size");
        auto t = [&](const char* key) { return report_number(r.report, "timings_ms", key); };
        std::printf("| %s | %ld | %ld | %.1f | %.0f | %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %d |\n",
                    fs::path(file).filename().c_str(), long(m.V.rows()), long(m.F.rows()), mib, load_ms,
                    automatic ? "auto" : "fixed", r.wall_ms, t("load"), t("auto_size"), t("voxelize") + t("decompose"),
                    t("partial_cages") + t("union"), t("refine"), t("tighten"), t("evaluate"), r.peak_mib,
                    report_number(r.report, "cage", "vertices"), r.code);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
