// The Python module `cagekit`: core's cage generation, evaluation, deformers and mesh files on
// numpy arrays, the same functions cagekit-cli calls (so the same options give the same cage,
// bit for bit). Contract of every function:
// - arrays are checked first (array_conversion.hpp): ValueError saying what is wrong;
// - core's Error (bad input: a flat model, a grid over the cap, a cage that is not closed, an
//   unreadable file) becomes ValueError with core's message, other failures RuntimeError;
// - long work runs with the GIL released; Ctrl+C stops generate and binding at their next
//   progress point (KeyboardInterrupt), leaving nothing changed;
// - the CLI's warnings (a missed vertex budget, far pieces, a cage that does not enclose the
//   model) are Python warnings (UserWarning).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>

#include "array_conversion.hpp"
#include "core/deform/cage_deformer.hpp"
#include "core/deform/cage_folds.hpp"
#include "core/evaluate/evaluate.hpp"
#include "core/evaluate/report_json.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "generate_keywords.hpp"

namespace py = pybind11;
using namespace cagekit;
using namespace cagekit::python;

namespace {

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0) throw py::error_already_set();
}

// Ctrl+C while the GIL is released: progress callbacks look for a pending signal (only the main
// thread sees one) and cancel the core call, which then throws Cancelled.
struct InterruptCheck {
  std::atomic<bool> interrupted{false};
  bool operator()() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
    }
    return !interrupted;
  }
  [[noreturn]] void raise() const {
    if (interrupted)
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    else
      PyErr_SetString(PyExc_RuntimeError, "cancelled");
    throw py::error_already_set();
  }
};

// What cagekit.generate returns.
struct CageOut {
  py::array_t<double> vertices;
  py::array_t<int32_t> faces;
  py::object report;
  bool checks_pass = false;
};

CageOut generate(const py::object& V_in, const py::object& F_in, const GenerateKeywords& k) {
  Mesh model;
  model.V = to_points(V_in, "V");
  model.F =
      to_triangles(F_in, "F", model.V.rows(), /*allow_empty=*/true);  // no faces: a point cloud
  const GenerateOptions opt = generate_options(k);
  InterruptCheck interrupt;
  CageResult result;
  double total = 0.0;
  {
    py::gil_scoped_release release;
    const double t0 = now_ms();
    try {
      result = generate_cage(model, opt, [&](double, const char*) { return interrupt(); });
    } catch (
        const GridCapError& e) {  // the advice names the keyword given, as the CLI's names its flag
      throw Error(e.grid + "; " + grid_cap_advice(k));
    } catch (const Cancelled&) {
      py::gil_scoped_acquire gil;
      interrupt.raise();
    }
    total = now_ms() - t0;
  }
  ModelInfo info;
  info.vertices = int(model.V.rows());
  info.faces = int(model.F.rows());
  CageOut out;
  out.vertices = from_points(result.cage.V);
  out.faces = from_triangles(result.cage.F);
  out.report = json_loads(generation_report_json(info, result, total));
  out.checks_pass = result.evaluation.checks.all_pass();
  if (!result.far_pieces.empty())
    warn(far_pieces_text(result.far_pieces) +
         (result.far_pieces_dropped
              ? " dropped: the cage encloses the rest and is checked against it"
              : ": the cage encloses it too; drop_far_pieces=True cages the rest"));
  if (!result.vertex_budget_met)
    warn("the cage has " + std::to_string(result.evaluation.cage_vertices) +
         " vertices, over the budget of " + std::to_string(k.max_vertices) +
         (!opt.refine || opt.delta < 0.0
              ? ": refinement is off (refine=False or a negative delta), so the budget does not "
                "apply"
              : ": refinement could remove no more while keeping the model enclosed"));
  return out;
}

py::object evaluate(const py::object& V_in, const py::object& F_in, const py::object& cV_in,
                    const py::object& cF_in) {
  Mesh model, cage;
  model.V = to_points(V_in, "V");
  model.F = to_triangles(F_in, "F", model.V.rows(), /*allow_empty=*/true);
  cage.V = to_points(cV_in, "cage_V");
  cage.F = to_triangles(cF_in, "cage_F", cage.V.rows(), /*allow_empty=*/false);
  Evaluation e;
  double ms = 0.0;
  {
    py::gil_scoped_release release;
    const double t0 = now_ms();
    e = evaluate_cage(cage, model);
    ms = now_ms() - t0;
  }
  ModelInfo info;
  info.vertices = int(model.V.rows());
  info.faces = int(model.F.rows());
  return json_loads(evaluation_report_json(info, "", e, ms));
}

// A model bound to a cage, with the pose it was last given (float, the editor's per-frame path).
class Deformer {
 public:
  Deformer(const py::object& V_in, const py::object& cV_in, const py::object& cF_in,
           const std::string& coordinates) {
    BindOptions bind;
    if (coordinates == "mvc")
      bind.coordinates = Coordinates::MeanValue;
    else if (coordinates == "green")
      bind.coordinates = Coordinates::Green;
    else
      throw py::value_error("coordinates takes 'mvc' or 'green', got '" + coordinates + "'");
    const Points model = to_points(V_in, "V");
    Mesh cage;
    cage.V = to_points(cV_in, "cage_V");
    cage.F = to_triangles(cF_in, "cage_F", cage.V.rows(), /*allow_empty=*/false);
    InterruptCheck interrupt;
    bind.progress = [&](double) { return interrupt(); };
    {
      py::gil_scoped_release release;
      try {
        deformer_ = std::make_unique<CageDeformer>(cage, model, bind);
      } catch (const Cancelled&) {
        py::gil_scoped_acquire gil;
        interrupt.raise();
      }
    }
    cage_pose_ = cage.V.cast<float>();
    model_pose_ = model.cast<float>();
    if (!deformer_->encloses())
      warn(std::string("the cage does not enclose every model vertex; those vertices follow the "
                       "cage less predictably") +
           (bind.coordinates == Coordinates::Green
                ? " (Green coordinates hold only inside the cage)"
                : ""));
  }

  py::array_t<double> deform(const py::object& posed_in) {
    const Points posed = checked_pose(posed_in);
    Points out;
    {
      py::gil_scoped_release release;
      out = deformer_->deform(posed);
    }
    cage_pose_ = posed.cast<float>();
    model_pose_ = out.cast<float>();
    return from_points(out);
  }

  py::array_t<double> move_vertex(int i, const py::object& to_in) {
    if (i < 0 || i >= deformer_->cage_vertices())
      throw py::value_error("cage vertex " + std::to_string(i) + " does not exist: the cage has " +
                            std::to_string(deformer_->cage_vertices()) + " vertices (0-based)");
    const py::object numpy = py::module_::import("numpy");
    const py::ssize_t size = to_in.is_none() ? 0 : py::array(numpy.attr("asarray")(to_in)).size();
    if (size != 3)
      throw py::value_error("to must be one position, 3 numbers, got " + std::to_string(size));
    const Points to = to_points(numpy.attr("reshape")(to_in, py::make_tuple(1, 3)), "to");
    deformer_->move_vertex(cage_pose_, model_pose_, i, to.row(0).transpose().cast<float>());
    return from_points(model_pose_.cast<double>());
  }

  py::object folds(const py::object& posed_in) const {
    const Points posed = checked_pose(posed_in);
    const CageFolds f = find_cage_folds(deformer_->rest_cage(), posed);
    py::dict d;
    d["self_intersecting"] = f.self_intersecting;
    d["intersecting_faces"] = py::cast(f.intersecting_faces);
    d["inverted_faces"] = py::cast(f.inverted_faces);
    return std::move(d);
  }

  const CageDeformer& core() const { return *deformer_; }
  py::array_t<double> cage_pose() const { return from_points(cage_pose_.cast<double>()); }
  py::array_t<double> model_pose() const { return from_points(model_pose_.cast<double>()); }

 private:
  Points checked_pose(const py::object& posed_in) const {
    Points posed = to_points(posed_in, "posed_cage_V");
    if (posed.rows() != deformer_->cage_vertices())
      throw py::value_error("posed_cage_V has " + std::to_string(posed.rows()) +
                            " vertices, the cage " + std::to_string(deformer_->cage_vertices()) +
                            ": give the cage's vertices moved (the same count, in the same order)");
    return posed;
  }

  std::unique_ptr<CageDeformer> deformer_;
  Eigen::MatrixXf cage_pose_, model_pose_;  // #cage x 3, #model x 3
};

py::tuple load(const py::object& path_in) {
  const std::string path = to_path(path_in);
  Mesh m;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    m = load_mesh(path, {}, &warnings);
  }
  for (const std::string& w : warnings) warn(w);
  return py::make_tuple(from_points(m.V), from_triangles(m.F));
}

void save(const py::object& path_in, const py::object& V_in, const py::object& F_in) {
  const std::string path = to_path(path_in);
  Mesh m;
  m.V = to_points(V_in, "V");
  m.F = to_triangles(F_in, "F", m.V.rows(), /*allow_empty=*/true);
  if (!is_supported_mesh_extension(path))
    throw py::value_error("cannot write '" + path +
                          "': unsupported format (use .obj, .off, .ply or .stl)");
  py::gil_scoped_release release;
  save_mesh(m, path);
}

}  // namespace

PYBIND11_MODULE(cagekit, m) {
  const GenerateKeywords kDefaults;  // generate's defaults: the CLI's (generate_keywords.hpp)
  m.doc() =
      "cagekit: cages for cage-based deformation (Xian, Lin, Gao; then tightened), on numpy "
      "arrays.\n\n"
      "generate() builds a verified cage, evaluate() measures one, Deformer binds a model to a "
      "cage\n"
      "(mean value or Green coordinates), load_mesh()/save_mesh() read and write OBJ, OFF, PLY, "
      "STL.\n"
      "The functions are the ones cagekit-cli calls: the same options give the same cage, bit for "
      "bit.\n"
      "Bad input raises ValueError (the message says what is wrong and what to do), other "
      "failures\n"
      "RuntimeError. Vertices are (n, 3) float64 arrays, faces (m, 3) integer arrays of 0-based "
      "indices.";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Cancelled& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<CageOut>(
      m, "Cage",
      "A generated cage: vertices, faces, and the report cagekit-cli generate --report writes.")
      .def_readonly("vertices", &CageOut::vertices,
                    "(k, 3) float64: the cage's vertex positions, in the model's units")
      .def_readonly("faces", &CageOut::faces,
                    "(l, 3) int32: its triangles, counter-clockwise seen from outside")
      .def_readonly("report", &CageOut::report,
                    "dict: the JSON report of cagekit-cli generate --report (docs/cli.md lists its "
                    "keys); model.path is \"\"")
      .def_readonly("checks_pass", &CageOut::checks_pass,
                    "bool: every check passed (closed, manifold, outward, no self-intersection, "
                    "encloses the model)")
      .def("__repr__", [](const CageOut& c) {
        return "<cagekit.Cage " + std::to_string(c.vertices.shape(0)) + " vertices, " +
               std::to_string(c.faces.shape(0)) + " faces, " +
               (c.checks_pass ? "all checks pass" : "CHECK FAILED") + ">";
      });

  m.def(
      "generate",
      [](const py::object& V, const py::object& F, int max_vertices, double voxel_size,
         int resolution, double mu0, double mu1, double delta, bool tighten, bool refine,
         const std::string& union_method, bool drop_far_pieces, const std::string& symmetry) {
        GenerateKeywords k;
        k.max_vertices = max_vertices;
        k.voxel_size = voxel_size;
        k.resolution = resolution;
        k.mu0 = mu0;
        k.mu1 = mu1;
        k.delta = delta;
        k.tighten = tighten;
        k.refine = refine;
        k.union_method = union_method;
        k.drop_far_pieces = drop_far_pieces;
        k.symmetry = symmetry;
        return generate(V, F, k);
      },
      py::arg("V"), py::arg("F"), py::kw_only(), py::arg("max_vertices") = kDefaults.max_vertices,
      py::arg("voxel_size") = kDefaults.voxel_size, py::arg("resolution") = kDefaults.resolution,
      py::arg("mu0") = kDefaults.mu0, py::arg("mu1") = kDefaults.mu1,
      py::arg("delta") = kDefaults.delta, py::arg("tighten") = kDefaults.tighten,
      py::arg("refine") = kDefaults.refine, py::arg("union") = kDefaults.union_method,
      py::arg("drop_far_pieces") = kDefaults.drop_far_pieces, py::arg("symmetry") = kDefaults.symmetry,
      "generate(V, F, *, max_vertices=0, voxel_size=0.0, resolution=0, mu0=0.8, mu1=1.2, "
      "delta=0.0,\n"
      "         tighten=True, refine=True, union='corefine', drop_far_pieces=False, symmetry='off') -> Cage\n\n"
      "Builds a cage that strictly encloses the model (V: (n, 3) positions; F: (m, 3) vertex "
      "indices,\n"
      "or an empty array for a point cloud) and checks it. The keywords are cagekit-cli "
      "generate's\n"
      "options, with its defaults and rules:\n"
      "  max_vertices   --max-vertices: the tightest verified cage with at most N vertices (0: no "
      "budget; else >= 4)\n"
      "  voxel_size     --voxel-size: voxel edge in model units (0: automatic, Algorithm 1)\n"
      "  resolution     --resolution: voxels along the model box's longest edge (0: automatic)\n"
      "  mu0, mu1       --mu0/--mu1: Algorithm 1's range for f (0 < mu0 <= mu1)\n"
      "  delta          --delta: refinement's merge distance (0: the voxel size; negative: no "
      "merges)\n"
      "  tighten        False is --no-tighten: the method's own cage, no tightened wrap\n"
      "  refine         False is --no-refine: the union as it is (no merges, no tightening)\n"
      "  union          --union: 'corefine' (Nef as its fallback) or 'nef'\n"
      "  drop_far_pieces  --drop-far-pieces: cage the model without pieces far from the rest\n"
      "  symmetry       --symmetry: 'auto', 'off', 'x', 'y' or 'z' (an exactly mirror-symmetric cage)\n"
      "Triangles with a repeated vertex are dropped, as the file readers drop them. Returns a "
      "Cage\n"
      "(vertices, faces, report, checks_pass). ValueError for bad arrays or options and for a "
      "model\n"
      "that cannot be caged (core's message); a missed budget or far pieces give a UserWarning.");

  m.def("evaluate", &evaluate, py::arg("V"), py::arg("F"), py::arg("cage_V"), py::arg("cage_F"),
        "evaluate(V, F, cage_V, cage_F) -> dict\n\n"
        "Measures a cage (any closed triangle mesh) against the model: the report of cagekit-cli\n"
        "evaluate --report as a dict (cage {vertices, faces, volume}, model_volume, volume_ratio, "
        "S, E_c,\n"
        "min_angle_degrees, median_aspect_ratio, checks, timings_ms; model.path and cage_path are "
        "\"\").\n"
        "F may be empty (a point cloud: volume measures are None); cage_F may not.");

  py::class_<Deformer>(
      m, "Deformer",
      "A model bound to a cage: the weights are computed once (in the constructor), then\n"
      "deform() maps cage positions to model positions, as cagekit-cli deform does.")
      .def(py::init<const py::object&, const py::object&, const py::object&, const std::string&>(),
           py::arg("V"), py::arg("cage_V"), py::arg("cage_F"), py::arg("coordinates") = "mvc",
           "Deformer(V, cage_V, cage_F, coordinates='mvc')\n\n"
           "Binds the model points V ((n, 3)) to the cage (cage_V (k, 3), cage_F (l, 3): a closed, "
           "consistently\n"
           "oriented triangle mesh). coordinates: 'mvc' (mean value: affine, defined outside the "
           "cage too) or\n"
           "'green' (Green coordinates: keep details' shape, hold only inside the cage). A cage "
           "that does not\n"
           "enclose every point is still bound, with a UserWarning. ValueError for a cage that "
           "cannot be bound.")
      .def("deform", &Deformer::deform, py::arg("posed_cage_V"),
           "deform(posed_cage_V) -> (n, 3) float64\n\n"
           "The model moved by the cage posed at posed_cage_V (the cage's k vertices moved, in "
           "their order):\n"
           "the full product, as cagekit-cli deform computes it. The pose becomes the current one.")
      .def("move_vertex", &Deformer::move_vertex, py::arg("i"), py::arg("to"),
           "move_vertex(i, to) -> (n, 3) float64\n\n"
           "Moves cage vertex i of the current pose (the rest cage at first, else the last "
           "deform() or\n"
           "move_vertex()) to `to` (3 numbers) and returns the model in the new pose, updated by "
           "vertex i's\n"
           "weights alone (the editor's per-drag path). Computed in float: it agrees with deform() "
           "of the\n"
           "same pose to float precision (about 1e-6 of the model's size), not bit for bit.")
      .def(
          "folds", &Deformer::folds, py::arg("posed_cage_V"),
          "folds(posed_cage_V) -> dict\n\n"
          "Where a posed cage folds, as cagekit-cli deform --report gives it: {self_intersecting,\n"
          "intersecting_faces, inverted_faces} (face indices).")
      .def_property_readonly("cage_pose", &Deformer::cage_pose,
                             "(k, 3) float64: the current cage positions")
      .def_property_readonly("model_pose", &Deformer::model_pose,
                             "(n, 3) float64: the model in the current pose")
      .def_property_readonly(
          "encloses", [](const Deformer& d) { return d.core().encloses(); },
          "bool: every model point is strictly inside the rest cage")
      .def_property_readonly(
          "coordinates", [](const Deformer& d) { return coordinates_name(d.core().coordinates()); },
          "'mvc' or 'green'")
      .def_property_readonly(
          "model_points", [](const Deformer& d) { return d.core().model_points(); }, "n")
      .def_property_readonly(
          "cage_vertices", [](const Deformer& d) { return d.core().cage_vertices(); }, "k")
      .def_property_readonly(
          "weights_bytes", [](const Deformer& d) { return d.core().weight_bytes(); },
          "bytes of the weights (4 per model point per cage vertex, Green also per cage face)");

  m.def("load_mesh", &load, py::arg("path"),
        "load_mesh(path) -> (V, F)\n\n"
        "Reads an OBJ, OFF, PLY or STL file with cagekit's readers (exact doubles; polygons "
        "fan-triangulated;\n"
        "triangles with a repeated vertex dropped): V (n, 3) float64, F (m, 3) int32 (empty for a "
        "point\n"
        "cloud). ValueError (one line: the file and its problem) for a missing, unreadable or "
        "corrupt file;\n"
        "things that look wrong but are no reason to refuse the file give a UserWarning.");
  m.def(
      "save_mesh", &save, py::arg("path"), py::arg("V"), py::arg("F"),
      "save_mesh(path, V, F)\n\n"
      "Writes a triangle mesh; the extension (.obj .off .ply .stl) decides the format. OBJ, OFF "
      "and PLY\n"
      "are ASCII with 17 digits (doubles round-trip), STL binary float. The file is written to a\n"
      "temporary sibling and renamed into place: a failure never leaves a half-written file.");
}
