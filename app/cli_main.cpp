// cagekit-cli: cage generation and evaluation without a window. Usage: see usage() below.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iomanip>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include "core/animate/animation_export.hpp"
#include "core/animate/cage_animation.hpp"
#include "core/deform/cage_deformer.hpp"
#include "core/deform/cage_folds.hpp"
#include "core/edit/cage_validity.hpp"
#include "core/edit/edit_script.hpp"
#include "core/mesh/symmetry_plane.hpp"
#include "core/evaluate/evaluate.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/evaluate/report_json.hpp"

namespace {

using namespace cagekit;

const char* kUsage =
    "usage:\n"
    "  cagekit-cli generate MESH -o CAGE.(obj|off|ply|stl) [--voxel-size S | --resolution N | --auto]\n"
    "                       [--mu0 A --mu1 B] [--delta D] [--max-vertices N] [--union corefine|nef] [--no-refine]\n"
    "                       [--no-tighten] [--drop-far-pieces] [--symmetry auto|off|x|y|z] [--report R.json]\n"
    "  cagekit-cli evaluate MESH CAGE [--report R.json]\n"
    "  cagekit-cli deform MESH CAGE DEFORMED_CAGE -o OUT.(obj|off|ply|stl) [--coordinates mvc|green]\n"
    "                       [--report R.json]\n"
    "  cagekit-cli animate MESH CAGE (--key T POSE ... | --animation A.json) -o OUT.glb | -o FOLDER/\n"
    "                       [--fps N] [--interpolation linear|smooth|constant] [--coordinates mvc|green]\n"
    "                       [--cage-frames] [--report R.json]\n"
    "  cagekit-cli edit MESH CAGE -o OUT.(obj|off|ply|stl) --ops OPS.json [--mirror auto|x|y|z|off]\n"
    "                       [--mirror-tolerance F] [--report R.json]\n"
    "exit status: 0 cage written and all checks pass; 3 cage written but a check failed;\n"
    "             1 bad input or failure (message on stderr); 2 bad command line (any bad option value)\n";

// --help: every option's meaning and default (docs/cli.md has the whole story).
const char* kHelp =
    "\ncommands:\n"
    "  generate MESH -o CAGE     build a cage that strictly encloses MESH and check it\n"
    "    --voxel-size S          voxel edge in model units (default: automatic, Algorithm 1)\n"
    "    --resolution N          N voxels along the model box's longest edge instead\n"
    "    --auto                  automatic voxel size (the default)\n"
    "    --mu0 A --mu1 B         Algorithm 1's range for f (default 0.8 and 1.2)\n"
    "    --delta D               refinement's merge distance (default: the voxel size; negative: no merges)\n"
    "    --max-vertices N        the tightest verified cage with at most N vertices (default: no budget)\n"
    "    --union corefine|nef    CGAL's union (default corefine, Nef as its fallback)\n"
    "    --no-refine             keep the union as it is (no merges, no tightening)\n"
    "    --no-tighten            keep the method's own cage (no tightened wrap)\n"
    "    --drop-far-pieces       cage the model without pieces far from the rest (stray triangles,\n"
    "                            outliers; they are always reported)\n"
    "    --symmetry auto|off|x|y|z  a cage exactly mirror-symmetric across the model's plane (auto:\n"
    "                            when the model is symmetric), across the plane normal to a world\n"
    "                            axis (x, y, z: always), or not (off, the default: up to 3% looser)\n"
    "    --report R.json         write the stages, timings, E_c and checks as JSON\n"
    "  evaluate MESH CAGE        E_c, volume ratio and the checks of any closed cage\n"
    "    --report R.json         write them as JSON\n"
    "  deform MESH CAGE DEFORMED_CAGE -o OUT   MESH moved by the moved cage\n"
    "    --coordinates mvc|green mean value (default; affine, defined outside) or Green coordinates\n"
    "    --report R.json         counts, enclosure, folds of the deformed cage, timings\n"
    "  animate MESH CAGE --key T POSE ... -o OUT.glb | -o FOLDER/   play the cage through poses\n"
    "    --key T POSE            the cage is POSE at T seconds (times increase; repeat for each key)\n"
    "    --animation A.json      the keys of an editor animation file instead\n"
    "    --fps N                 frames per second of baked playback and OBJ frames (default 24)\n"
    "    --interpolation linear|smooth|constant   between keys (default linear; the file's own per key)\n"
    "    --coordinates mvc|green (default mvc); --cage-frames also writes the cage per frame\n"
    "    --report R.json         counts, frames, sizes, timings\n"
    "  edit MESH CAGE -o OUT --ops OPS.json   apply cage edits; write OUT only when every check passes\n"
    "    --ops OPS.json          a list of move, split_edge, subdivide_face, collapse_edge, delete_vertex,\n"
    "                            flip_edge ops by vertex numbers of the cage at that step\n"
    "    --mirror auto|x|y|z|off repeat each op on the mirror partners (default off)\n"
    "    --mirror-tolerance F    partners within F of the model's diagonal (default 0.02)\n"
    "    --report R.json         the ops, the result's counts and checks, the op that broke one\n"
    "  -o and --output are the same option; each option is given once (but --key).\n"
    "  Files: .obj, .off, .ply or .stl; every output is written whole or not at all.\n"
    "  More: docs/cli.md\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void note_point_cloud(const std::string& path, const Mesh& model) {
  if (model.F.rows() == 0)
    std::fprintf(stderr, "cagekit-cli: note: '%s' has no faces: its points are caged as a point cloud, and the "
                 "volume ratio, S and E_c (which need the model's volume) are not defined\n", path.c_str());
}

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// A decimal number (digits, an optional point and exponent): strtod alone also took "0x10" as 16
// and "inf" or "nan" as numbers.
double parse_number(const std::string& flag, const char* text) {
  static const std::regex decimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  if (!std::regex_match(text, decimal)) throw UsageError(flag + " needs a decimal number, got '" + text + "'");
  const double v = std::strtod(text, nullptr);
  if (!std::isfinite(v)) throw UsageError(flag + " needs a finite number, got '" + text + "'");
  return v;
}

// Each option once: a repeated -o silently took the last. `repeatable` options (animate's --key)
// may come again.
void check_once(std::set<std::string>& seen, const std::string& option, const char* repeatable = nullptr) {
  if (option.size() < 2 || option[0] != '-' || (repeatable && option == repeatable)) return;
  const std::string name = option == "--output" ? "-o" : option;
  if (!seen.insert(name).second) throw UsageError(option + " is given twice: give each option once");
}

// An output mesh path: a folder, then an unsupported extension, are refused before any work.
void check_mesh_output(const std::string& path) {
  std::error_code ec;
  if (!path.empty() && (path.back() == '/' || std::filesystem::is_directory(path, ec)))
    throw Error("cannot write '" + path + "': it is a folder; give a file name");
  if (!is_supported_mesh_extension(path))
    throw Error("cannot write '" + path + "': unsupported format (use .obj, .off, .ply or .stl)");
}

// Error unless `moved` is `cage` with its vertices moved (the same vertex count and faces).
// `what` names `moved` in the message, `rule` ends it.
void check_moves_cage(const Mesh& moved, const std::string& what, const Mesh& cage, const std::string& cage_path,
                      const char* rule) {
  if (moved.V.rows() != cage.V.rows() || moved.F.rows() != cage.F.rows())
    throw Error(what + " does not match the cage '" + cage_path + "': it has " + std::to_string(moved.V.rows()) +
                " vertices and " + std::to_string(moved.F.rows()) + " faces (cage: " + std::to_string(cage.V.rows()) +
                " and " + std::to_string(cage.F.rows()) + "); " + rule);
  if (moved.F != cage.F) {
    Eigen::Index f = 0;
    while (moved.F.row(f) == cage.F.row(f)) ++f;
    Eigen::RowVector3i a = moved.F.row(f), b = cage.F.row(f);
    std::sort(a.data(), a.data() + 3);
    std::sort(b.data(), b.data() + 3);
    if (a == b)  // the same corners in another order: one face turned, not another numbering
      throw Error(what + " does not match the cage '" + cage_path + "': its face " + std::to_string(f) +
                  " has the cage's corners in another order (turned over); " + rule + ", its faces as they are");
    throw Error(what + " does not match the cage '" + cage_path + "': the same counts, but its faces use other vertex " +
                "numbers (from face " + std::to_string(f) + " on; STL keeps no vertex order: save both as OBJ, OFF or " +
                "PLY); " + rule);
  }
}

Coordinates parse_coordinates(const std::string& c) {
  if (c == "mvc") return Coordinates::MeanValue;
  if (c == "green") return Coordinates::Green;
  throw UsageError("--coordinates takes mvc or green, got '" + c + "'");
}

struct Loaded {
  Mesh mesh;
  ModelInfo info;
};

Loaded load(const std::string& path) {
  const double t0 = now_ms();
  Loaded l;
  std::vector<std::string> warnings;
  l.mesh = load_mesh(path, {}, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "cagekit-cli: warning: %s\n", w.c_str());
  l.info.path = path;
  l.info.vertices = int(l.mesh.V.rows());
  l.info.faces = int(l.mesh.F.rows());
  l.info.load_ms = now_ms() - t0;
  return l;
}

int run_generate(int argc, char** argv) {
  std::string mesh_path, out_path, report_path;
  GenerateOptions opt;
  int size_options = 0;
  std::set<std::string> seen;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    check_once(seen, a);
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "-o" || a == "--output") out_path = value();
    else if (a == "--voxel-size") {
      opt.voxel_size = parse_number(a, value());
      if (!(opt.voxel_size > 0.0) || !std::isfinite(opt.voxel_size))  // 0 would mean "automatic" to generate_cage
        throw UsageError("--voxel-size needs a positive finite number (got " + std::string(argv[i]) + ")");
      ++size_options;
    }
    else if (a == "--resolution") {
      const double r = parse_number(a, value());
      if (r != std::floor(r) || r < 1 || r > 1e6)
        throw UsageError("--resolution needs a whole number of voxels, at least 1");
      opt.resolution = int(r);
      ++size_options;
    } else if (a == "--auto") ++size_options;
    else if (a == "--mu0") opt.auto_size.mu0 = parse_number(a, value());
    else if (a == "--mu1") opt.auto_size.mu1 = parse_number(a, value());
    else if (a == "--delta") {
      opt.delta = parse_number(a, value());
      if (!std::isfinite(opt.delta)) throw UsageError("--delta needs a finite number (negative: no collapses)");
    }
    else if (a == "--max-vertices") {
      const double n = parse_number(a, value());
      if (n != std::floor(n) || n < 4 || n > 1e9)
        throw UsageError("--max-vertices needs a whole number of cage vertices, at least 4");
      opt.max_cage_vertices = int(n);
    }
    else if (a == "--no-refine") opt.refine = false;
    else if (a == "--no-tighten") opt.tighten = false;
    else if (a == "--drop-far-pieces") opt.drop_far_pieces = true;
    else if (a == "--symmetry") {
      const std::string m = value();
      if (m == "auto") opt.symmetry = SymmetryMode::Auto;
      else if (m == "off") opt.symmetry = SymmetryMode::Off;
      else if (m == "x") opt.symmetry = SymmetryMode::X;
      else if (m == "y") opt.symmetry = SymmetryMode::Y;
      else if (m == "z") opt.symmetry = SymmetryMode::Z;
      else throw UsageError("--symmetry takes auto, off, x, y or z, got '" + m + "'");
    }
    else if (a == "--union") {
      const std::string m = value();
      if (m == "corefine") opt.union_method = UnionMethod::Corefine;
      else if (m == "nef") opt.union_method = UnionMethod::Nef;
      else throw UsageError("--union takes corefine or nef, got '" + m + "'");
    } else if (a == "--report") report_path = value();
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (mesh_path.empty()) mesh_path = a;
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (mesh_path.empty()) throw UsageError("generate needs a MESH");
  if (out_path.empty()) throw UsageError("generate needs -o CAGE");
  if (size_options > 1) throw UsageError("give at most one of --voxel-size, --resolution, --auto");
  if (!(opt.auto_size.mu0 > 0.0) || !(opt.auto_size.mu1 >= opt.auto_size.mu0))  // a bad value is a bad command line
    throw UsageError((std::ostringstream() << "--mu0 and --mu1 must satisfy 0 < mu0 <= mu1 (got mu0 "
                                           << opt.auto_size.mu0 << ", mu1 " << opt.auto_size.mu1 << ")")
                         .str());
  check_mesh_output(out_path);
  // Refused before the work, so that a bad report path leaves no cage behind either; so is a
  // cage that would replace the model, or a report that would replace the cage.
  if (same_file(out_path, mesh_path)) throw Error("cannot write '" + out_path + "': it is the input mesh; give the cage another name");
  if (!report_path.empty() && (same_file(report_path, out_path) || same_file(report_path, mesh_path)))
    throw Error("cannot write the report to '" + report_path + "': it is the cage or the input mesh");
  check_writable(out_path);
  if (!report_path.empty()) check_writable(report_path);

  const double t0 = now_ms();
  Loaded model = load(mesh_path);
  CageResult result;
  try {
    result = generate_cage(model.mesh, opt);
  } catch (const GridCapError& e) {  // the advice names the option given
    const char* advice = opt.voxel_size > 0.0 ? "give a larger --voxel-size"
                         : opt.resolution > 0 ? "give a lower --resolution"
                                              : "give a coarser grid with --voxel-size or --resolution";
    throw Error(e.grid + "; " + advice);
  }
  save_mesh(result.cage, out_path);
  const double total = now_ms() - t0;
  if (!report_path.empty())
    write_file_atomically(report_path, generation_report_json(model.info, result, total));

  const Evaluation& e = result.evaluation;
  const Eigen::Vector3i g = result.grid.frame.interior_dims();
  note_point_cloud(mesh_path, model.mesh);
  std::printf("%s: %d vertices -> cage %d vertices, %d faces; voxel %.4g (%dx%dx%d%s), %d broad + %d narrow parts, union %s%s, %s, %.0f ms; %s\n",
              mesh_path.c_str(), model.info.vertices, e.cage_vertices, e.cage_faces, result.voxel_size,
              g.x(), g.y(), g.z(), !result.auto_sized ? ""
              : (", auto by the " + result.auto_size.rule + " rule" +
                 (result.auto_finalists.empty() ? "" : ", better of 2 sizes")).c_str(), result.parts.broad_parts,
              result.parts.narrow_parts, result.union_path.c_str(),
              (std::string(result.cage_source == "voxels" ? "" : "; cage from the " + result.cage_source) +
               (result.symmetry.symmetric_cage ? "; symmetric (" + std::to_string(result.symmetry.pairs.size()) +
                                                     " pairs, " + std::to_string(result.symmetry.on_plane.size()) +
                                                     " on the plane)"
                                               : ""))
                  .c_str(),
              measure_text("E_c", e.quality).c_str(), total,
              (std::string(e.checks.all_pass() ? "all checks pass" : "CHECK FAILED: " + e.checks.failures()) +
               (result.far_pieces.empty() ? ""
                : "; " + far_pieces_text(result.far_pieces) + (result.far_pieces_dropped ? ", dropped" : ", enclosed")))
                  .c_str());
  if (!result.far_pieces.empty()) {
    const std::string pieces = far_pieces_text(result.far_pieces);
    if (result.far_pieces_dropped)
      std::fprintf(stderr, "cagekit-cli: note: %s dropped: the cage encloses the rest and is checked against it "
                   "(the report lists what was dropped)\n", pieces.c_str());
    else
      std::fprintf(stderr, "cagekit-cli: warning: %s: the cage encloses it too, over the whole span; "
                   "--drop-far-pieces cages the rest\n", pieces.c_str());
  }
  if (opt.symmetry != SymmetryMode::Auto && opt.symmetry != SymmetryMode::Off && !result.symmetry.symmetric_cage)
    std::fprintf(stderr, "cagekit-cli: warning: no symmetric cage: %s; the cage is not symmetric\n",
                 result.symmetry.reason.c_str());
  if (!result.vertex_budget_met && (!opt.refine || opt.delta < 0.0))
    std::fprintf(stderr, "cagekit-cli: warning: the cage has %d vertices, over the budget of %d: refinement is off "
                 "(--no-refine or a negative --delta), so the budget does not apply\n", e.cage_vertices, opt.max_cage_vertices);
  else if (!result.vertex_budget_met)
    std::fprintf(stderr, "cagekit-cli: warning: the cage has %d vertices, over the budget of %d: refinement could "
                 "remove no more while keeping the model enclosed (a coarser voxel size may get lower)\n",
                 e.cage_vertices, opt.max_cage_vertices);
  return e.checks.all_pass() ? 0 : 3;
}

int run_evaluate(int argc, char** argv) {
  std::string mesh_path, cage_path, report_path;
  std::set<std::string> seen;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    check_once(seen, a);
    if (a == "--report") {
      if (i + 1 >= argc) throw UsageError("--report needs a value");
      report_path = argv[++i];
    } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (mesh_path.empty()) mesh_path = a;
    else if (cage_path.empty()) cage_path = a;
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (cage_path.empty()) throw UsageError("evaluate needs MESH and CAGE");
  if (!report_path.empty() && (same_file(report_path, mesh_path) || same_file(report_path, cage_path)))
    throw Error("cannot write the report to '" + report_path + "': it is an input (the mesh or the cage)");
  if (!report_path.empty()) check_writable(report_path);
  Loaded model = load(mesh_path);
  Loaded cage = load(cage_path);
  if (cage.mesh.F.rows() == 0) throw Error("'" + cage_path + "' has no faces: a cage must be a closed triangle mesh");
  const double t0 = now_ms();
  const Evaluation e = evaluate_cage(cage.mesh, model.mesh);
  const double ms = now_ms() - t0;
  if (!report_path.empty())
    write_file_atomically(report_path, evaluation_report_json(model.info, cage_path, e, ms));
  note_point_cloud(mesh_path, model.mesh);
  std::printf("%s in %s: cage %d vertices, %d faces, %s, %s, %s; %s\n", mesh_path.c_str(), cage_path.c_str(),
              e.cage_vertices, e.cage_faces, measure_text("volume ratio", e.volume_ratio).c_str(),
              measure_text("S", model.mesh.F.rows() > 0 ? e.similarity : NAN).c_str(), measure_text("E_c", e.quality).c_str(),
              e.checks.all_pass() ? "all checks pass" : ("CHECK FAILED: " + e.checks.failures()).c_str());
  return e.checks.all_pass() ? 0 : 3;
}

// Binds MESH to CAGE and writes MESH deformed by DEFORMED_CAGE (same vertex order and faces).
int run_deform(int argc, char** argv) {
  std::string paths[3], out_path, report_path;
  BindOptions bind;
  int n = 0;
  std::set<std::string> seen;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    check_once(seen, a);
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "-o" || a == "--output") out_path = value();
    else if (a == "--report") report_path = value();
    else if (a == "--coordinates") bind.coordinates = parse_coordinates(value());
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (n < 3) paths[n++] = a;
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (n < 3) throw UsageError("deform needs MESH, CAGE and DEFORMED_CAGE");
  if (out_path.empty()) throw UsageError("deform needs -o OUT");
  check_mesh_output(out_path);
  for (const std::string& input : paths)
    if (same_file(out_path, input) || (!report_path.empty() && same_file(report_path, input)))
      throw Error("cannot write over the input '" + input + "': give the output another name");
  if (!report_path.empty() && same_file(report_path, out_path))
    throw Error("cannot write the report to '" + report_path + "': it is the output mesh");
  check_writable(out_path);
  if (!report_path.empty()) check_writable(report_path);
  const Loaded model = load(paths[0]), cage = load(paths[1]), moved = load(paths[2]);
  check_moves_cage(moved.mesh, "'" + paths[2] + "'", cage.mesh, paths[1],
                   "the deformed cage must be the cage with moved vertices");
  const double t0 = now_ms();
  const CageDeformer deformer(cage.mesh, model.mesh.V, bind);
  const double t1 = now_ms();
  Mesh out = model.mesh;
  out.V = deformer.deform(moved.mesh.V);
  const double t2 = now_ms();
  const CageFolds folds = find_cage_folds(cage.mesh, moved.mesh.V);
  save_mesh(out, out_path);
  if (!report_path.empty()) {
    auto list = [](const std::vector<int>& faces) {
      std::string s = "[";
      for (size_t i = 0; i < faces.size(); ++i) s += (i ? ", " : "") + std::to_string(faces[i]);
      return s + "]";
    };
    std::ostringstream j;
    j << "{\"model\": {\"vertices\": " << model.info.vertices << ", \"faces\": " << model.info.faces
      << "}, \"cage\": {\"vertices\": " << cage.info.vertices << ", \"faces\": " << cage.info.faces
      << "}, \"coordinates\": \"" << coordinates_name(deformer.coordinates()) << "\""
      << ", \"encloses\": " << (deformer.encloses() ? "true" : "false")
      << ", \"weights_bytes\": " << deformer.weight_bytes()
      << ", \"deformed_cage\": {\"self_intersecting\": " << (folds.self_intersecting ? "true" : "false")
      << ", \"intersecting_faces\": " << list(folds.intersecting_faces)
      << ", \"inverted_faces\": " << list(folds.inverted_faces) << "}"
      << ", \"timings_ms\": {\"bind\": " << t1 - t0 << ", \"deform\": " << t2 - t1 << "}}\n";
    write_file_atomically(report_path, j.str());
  }
  if (folds.folded_faces() > 0)
    std::fprintf(stderr, "cagekit-cli: warning: the deformed cage folds: %d faces meet other faces, %d are turned "
                         "over; the model follows it less predictably there\n",
                 int(folds.intersecting_faces.size()), int(folds.inverted_faces.size()));
  if (!deformer.encloses())
    std::fprintf(stderr, "cagekit-cli: warning: the cage does not enclose every model vertex; those vertices follow "
                         "the cage less predictably%s\n",
                 bind.coordinates == Coordinates::Green ? " (Green coordinates hold only inside the cage)" : "");
  std::printf("%s: %d vertices bound to %d cage vertices (%s) in %.0f ms, deformed in %.1f ms -> %s\n",
              paths[0].c_str(), model.info.vertices, cage.info.vertices,
              bind.coordinates == Coordinates::Green ? "Green coordinates" : "mean value coordinates", t1 - t0,
              t2 - t1, out_path.c_str());
  return 0;
}

// The cage's vertices moved to `pose_path`'s (same vertex count and faces), or Error.
Points pose_of(const Mesh& cage, const std::string& cage_path, const std::string& pose_path) {
  const Mesh pose = load_mesh(pose_path);
  check_moves_cage(pose, "the pose '" + pose_path + "'", cage, cage_path, "a pose is the cage with moved vertices");
  return pose.V;
}

int run_animate(int argc, char** argv) {
  std::string mesh_path, cage_path, out_path, report_path, animation_path;
  std::vector<std::pair<double, std::string>> keys;
  BindOptions bind;
  Interpolation interpolation = Interpolation::Linear;
  bool interpolation_given = false, cage_frames = false;
  double fps = 24.0;
  std::set<std::string> seen;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    check_once(seen, a, "--key");
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "-o" || a == "--output") out_path = value();
    else if (a == "--report") report_path = value();
    else if (a == "--animation") animation_path = value();
    else if (a == "--cage-frames") cage_frames = true;
    else if (a == "--key") {
      const double t = parse_number(a, value());
      if (!std::isfinite(t)) throw UsageError("--key needs a finite time in seconds");
      if (!keys.empty() && !(t > keys.back().first))
        throw UsageError((std::ostringstream() << "--key times must strictly increase (" << t << " s after "
                                               << keys.back().first << " s)")
                             .str());
      keys.emplace_back(t, value());
    } else if (a == "--fps") {
      fps = parse_number(a, value());
      if (!(fps > 0.0) || fps > 1000.0) throw UsageError("--fps needs a number of frames per second above 0, at most 1000");
    } else if (a == "--interpolation") {
      const std::string v = value();
      if (v == "linear") interpolation = Interpolation::Linear;
      else if (v == "smooth") interpolation = Interpolation::Smooth;
      else if (v == "constant") interpolation = Interpolation::Constant;
      else throw UsageError("--interpolation takes linear, smooth or constant, got '" + v + "'");
      interpolation_given = true;
    } else if (a == "--coordinates") bind.coordinates = parse_coordinates(value());
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (mesh_path.empty()) mesh_path = a;
    else if (cage_path.empty()) cage_path = a;
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (cage_path.empty()) throw UsageError("animate needs MESH and CAGE");
  if (keys.empty() && animation_path.empty()) throw UsageError("animate needs --key T POSE (at least one) or --animation");
  if (!keys.empty() && !animation_path.empty()) throw UsageError("give --key or --animation, not both");
  if (out_path.empty()) throw UsageError("animate needs -o OUT.glb or -o FOLDER/");
  // Everything is checked before any work: nothing is written on bad input.
  const bool to_folder = out_path.back() == '/' || std::filesystem::is_directory(out_path);
  const std::string ext = std::filesystem::path(out_path).extension().string();
  if (!to_folder && ext != ".glb" && ext != ".GLB")
    throw UsageError("-o takes a .glb file or a folder (ending in /), got '" + out_path + "'");
  if (to_folder) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::path(out_path);
    const std::filesystem::path existing = std::filesystem::exists(dir, ec) ? dir : dir.parent_path().parent_path();
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
      throw Error("cannot write frames to '" + out_path + "': it is a file, not a folder");
    if (access((existing.empty() ? std::filesystem::path(".") : existing).c_str(), W_OK) != 0)
      throw Error("cannot write frames to '" + out_path + "': its folder is not writable or does not exist");
  } else {
    check_writable(out_path);
  }
  if (!report_path.empty()) check_writable(report_path);
  std::vector<std::string> inputs{mesh_path, cage_path};
  if (!animation_path.empty()) inputs.push_back(animation_path);
  for (const auto& key : keys) inputs.push_back(key.second);
  for (const std::string& input : inputs)
    if (same_file(out_path, input) || (!report_path.empty() && same_file(report_path, input)))
      throw Error("cannot write over the input '" + input + "': give the output another name");
  if (to_folder) {  // frames already there would be overwritten or left stale beside the new ones
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(out_path, ec)) {
      const std::string name = entry.path().filename().string();
      if ((name.rfind("frame_", 0) == 0 || name.rfind("cage_", 0) == 0) && entry.path().extension() == ".obj")
        throw Error("the folder '" + out_path + "' already holds frames (" + name +
                    "): give a new or empty folder, or remove its frame_*.obj and cage_*.obj files");
    }
  }

  const double t0 = now_ms();
  const Loaded model = load(mesh_path), cage = load(cage_path);
  CageAnimation animation(int(cage.mesh.V.rows()), int(cage.mesh.F.rows()));
  if (!animation_path.empty()) animation = load_animation(animation_path, animation.cage_vertices(), animation.cage_faces());
  for (const auto& [t, pose] : keys) animation.set_key(t, pose_of(cage.mesh, cage_path, pose));
  if (interpolation_given || animation_path.empty()) animation.interpolation = interpolation;
  check_export_size(animation, fps, model.mesh.V.rows(), model.mesh.F.rows(), !to_folder,
                    bind.coordinates == Coordinates::MeanValue && animation.all_linear(),
                    out_path);
  const double t1 = now_ms();
  const CageDeformer deformer(cage.mesh, model.mesh.V, bind);
  const double t2 = now_ms();
  const AnimationExport e = to_folder ? export_obj_frames(model.mesh, deformer, animation, fps, out_path, cage_frames)
                                      : export_glb(model.mesh, deformer, animation, fps, out_path);
  const double t3 = now_ms();
  if (!report_path.empty()) {
    std::ostringstream j;
    j << "{\"model\": {\"vertices\": " << model.info.vertices << ", \"faces\": " << model.info.faces
      << "}, \"cage\": {\"vertices\": " << cage.info.vertices << ", \"faces\": " << cage.info.faces
      << "}, \"coordinates\": \"" << coordinates_name(bind.coordinates) << "\", \"interpolation\": \""
      << interpolation_name(animation.interpolation) << "\", \"keys\": " << animation.keys().size()
      << ", \"duration_s\": " << animation.end() - animation.start() << ", \"fps\": " << fps
      << ", \"output\": {\"kind\": \"" << (to_folder ? "obj frames" : "glb") << "\", \"frames\": " << e.frames
      << ", \"morph_targets\": " << e.morph_targets << ", \"exact\": " << (e.exact ? "true" : "false")
      << ", \"max_error\": " << e.max_error << ", \"bytes\": " << e.bytes << "}"
      << ", \"timings_ms\": {\"load\": " << t1 - t0 << ", \"bind\": " << t2 - t1 << ", \"export\": " << t3 - t2
      << ", \"total\": " << t3 - t0 << "}}\n";
    write_file_atomically(report_path, j.str());
  }
  if (!deformer.encloses())
    std::fprintf(stderr, "cagekit-cli: warning: the cage does not enclose every model vertex; those vertices follow "
                         "the cage less predictably\n");
  if (!to_folder && !e.exact)
    std::fprintf(stderr, "cagekit-cli: note: %s playback baked as %d frames; between frames it strays up to %.2g of "
                         "the model's size\n",
                 bind.coordinates == Coordinates::Green ? "Green-coordinate" : "smooth", e.frames, e.max_error);
  std::printf("%s: %d vertices, %d keys over %.3g s -> %s (%d %s, %.1f MB) in %.0f ms\n", mesh_path.c_str(),
              model.info.vertices, int(animation.keys().size()), animation.end() - animation.start(), out_path.c_str(),
              to_folder ? e.frames : e.morph_targets, to_folder ? "OBJ frames" : "morph targets",
              double(e.bytes) / 1e6, t3 - t0);
  return 0;
}

// Applies OPS.json's edits to CAGE in order and writes the result when it passes every check.
int run_edit(int argc, char** argv) {
  std::string mesh_path, cage_path, out_path, report_path, ops_path, mirror = "off";
  double tolerance = 0.02;  // of the model's bounding-box diagonal
  std::set<std::string> seen;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    check_once(seen, a);
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "-o" || a == "--output") out_path = value();
    else if (a == "--report") report_path = value();
    else if (a == "--ops") ops_path = value();
    else if (a == "--mirror") {
      mirror = value();
      if (mirror != "auto" && mirror != "x" && mirror != "y" && mirror != "z" && mirror != "off")
        throw UsageError("--mirror takes auto, x, y, z or off, got '" + mirror + "'");
    } else if (a == "--mirror-tolerance") {
      tolerance = parse_number(a, value());
      if (!(tolerance >= 0.0) || tolerance > 1.0) throw UsageError("--mirror-tolerance needs a fraction of the model's size, 0 to 1");
    } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (mesh_path.empty()) mesh_path = a;
    else if (cage_path.empty()) cage_path = a;
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (cage_path.empty()) throw UsageError("edit needs MESH and CAGE");
  if (out_path.empty()) throw UsageError("edit needs -o OUT");
  if (ops_path.empty()) throw UsageError("edit needs --ops OPS.json");
  check_mesh_output(out_path);
  check_writable(out_path);
  if (!report_path.empty()) check_writable(report_path);
  for (const std::string& input : {mesh_path, cage_path, ops_path})
    if (same_file(out_path, input) || (!report_path.empty() && same_file(report_path, input)))
      throw Error("cannot write over the input '" + input + "': give the output another name");
  if (!report_path.empty() && same_file(report_path, out_path)) throw Error("the report and the cage are the same file");

  const double t0 = now_ms();
  const Loaded model = load(mesh_path), cage = load(cage_path);
  if (cage.mesh.F.rows() == 0) throw Error("'" + cage_path + "' has no faces: a cage must be a closed triangle mesh");
  std::ifstream in(ops_path, std::ios::binary);
  if (!in) throw Error("cannot read '" + ops_path + "': " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<EditOp> ops = parse_edit_ops(text.str(), ops_path);

  std::optional<MirrorPlane> plane;
  const double diag = bounding_diagonal(model.mesh.V);
  if (mirror == "auto" && model.mesh.F.rows() > 0) {  // the model's own plane when it is symmetric
    if (const SymmetryPlane sp = find_symmetry_plane(model.mesh); sp.symmetric) plane = sp.plane, mirror = "model";
  }
  if (mirror != "off" && mirror != "model") {
    const int axis = mirror == "auto" ? best_mirror_axis(cage.mesh.V, model.mesh.V, tolerance * diag)
                                      : mirror == "x" ? 0 : mirror == "y" ? 1 : 2;
    plane = axis_mirror_plane(model.mesh.V, axis);
    mirror = std::string(1, "xyz"[axis]);
  }
  // Every op's result is kept: when the last fails a check, the op that broke it is named.
  std::vector<Mesh> states{cage.mesh};
  int mirrored = 0;
  std::string refused;  // an op refused (exit 3): its position, name and reason
  for (size_t n = 0; n < ops.size() && refused.empty(); ++n) {
    bool was_mirrored = false;
    try {
      states.push_back(apply_edit_op(states.back(), ops[n], plane, tolerance * diag, &was_mirrored).cage);
    } catch (const EditRefused& e) {
      const std::string where = "'" + ops_path + "', op " + std::to_string(n + 1) + " (" + edit_op_name(ops[n].kind) + ")";
      if (e.names_nothing) throw Error(where + ": " + e.what());
      refused = where + " refused: " + e.what();
    }
    mirrored += was_mirrored ? 1 : 0;
  }
  // The checks with counts (the editor's live check): "12 model vertices outside, ...".
  const ModelClearance clearance(model.mesh);
  const auto check = [&](const Mesh& m) { return check_cage_validity(m, model.mesh, clearance); };
  const CageValidity final_check = refused.empty() ? check(states.back()) : CageValidity{};
  const bool pass = refused.empty() && final_check.checks.all_pass();
  const double t1 = now_ms();
  int broke = 0;  // the op after the last state that passed (0: none broke it)
  std::string broke_what = refused.empty() ? "" : refused;
  if (refused.empty() && !pass) {
    int last_good = -1;
    for (int k = int(states.size()) - 2; k >= 0 && last_good < 0; --k)
      if (check(states[size_t(k)]).checks.all_pass()) last_good = k;
    broke = last_good + 1;
    broke_what = final_check.summary();
  } else if (!refused.empty()) {
    broke = int(states.size());  // the op after the last state reached
  }
  if (!report_path.empty()) {  // on exit 3 too
    std::ostringstream j;
    j << "{\"model\": {\"vertices\": " << model.info.vertices << ", \"faces\": " << model.info.faces
      << "}, \"cage\": {\"vertices\": " << cage.mesh.V.rows() << ", \"faces\": " << cage.mesh.F.rows()
      << "}, \"ops\": " << ops.size() << ", \"mirror\": \"" << mirror << "\", \"mirrored_ops\": " << mirrored
      << ", \"result\": {\"vertices\": " << states.back().V.rows() << ", \"faces\": " << states.back().F.rows()
      << "}, \"checks\": {\"all_pass\": " << (pass ? "true" : "false") << ", \"failures\": " << std::quoted(broke_what)
      << ", \"broken_by_op\": " << broke << ", \"refused\": " << (refused.empty() ? "false" : "true")
      << "}, \"written\": " << (pass ? "true" : "false") << ", \"timings_ms\": {\"total\": " << t1 - t0 << "}}\n";
    write_file_atomically(report_path, j.str());
  }
  if (!refused.empty()) {
    std::fprintf(stderr, "cagekit-cli: %s; nothing written\n", refused.c_str());
    return 3;
  }
  if (!pass) {
    if (broke == 0)
      std::fprintf(stderr, "cagekit-cli: the input cage already fails: %s; nothing written\n", broke_what.c_str());
    else
      std::fprintf(stderr, "cagekit-cli: '%s', op %d (%s) broke a guarantee: %s; nothing written\n", ops_path.c_str(),
                   broke, edit_op_name(ops[size_t(broke - 1)].kind), broke_what.c_str());
    return 3;
  }
  save_mesh(states.back(), out_path);
  std::printf("%s: %zu ops (%d mirrored, mirror %s) -> cage %d vertices, %d faces -> %s; all checks pass\n",
              cage_path.c_str(), ops.size(), mirrored, mirror.c_str(), int(states.back().V.rows()),
              int(states.back().F.rows()), out_path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) return std::fputs(kUsage, stderr), 2;
    for (int i = 1; i < argc; ++i)
      if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help"))
        return std::fputs(kUsage, stdout), std::fputs(kHelp, stdout), 0;
    const std::string cmd = argv[1];
    if (cmd == "generate") return run_generate(argc - 2, argv + 2);
    if (cmd == "evaluate") return run_evaluate(argc - 2, argv + 2);
    if (cmd == "deform") return run_deform(argc - 2, argv + 2);
    if (cmd == "animate") return run_animate(argc - 2, argv + 2);
    if (cmd == "edit") return run_edit(argc - 2, argv + 2);
    throw UsageError("unknown command '" + cmd + "'");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "cagekit-cli: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const cagekit::Error& e) {
    std::fprintf(stderr, "cagekit-cli: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cagekit-cli: internal error: %s\n", e.what());
    return 1;
  }
}
