#include "app/editor_actions.hpp"
#include "core/mesh/cage_checks.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/editor_deform.hpp"
#include "app/editor_files.hpp"
#include "app/editor_project.hpp"
#include "core/mesh/mesh_io.hpp"

namespace cagekit::editor {

namespace {

// Puts a loaded model in the editor, in place of the open one and its cage.
void show_model(EditorState& s, const std::string& path, const std::shared_ptr<Mesh>& mesh, const OrientedBox& box) {
  s.generation.cancel();
  s.preview_job.cancel();
  clear_deform(s);  // a new model: the old binding and its edits mean nothing for it
  s.model_path = path;
  s.model = mesh;
  s.model_box = box;
  s.model_extent = 2.0 * box.half_extents.maxCoeff();
  s.result.reset();
  s.preview.reset();
  s.error.clear();
  s.notice.clear();
  s.generation_failed = false;
  s.slice = SliceControl{};
  // A new model starts from the default settings (a budget set for another model gave armadillo
  // a 12-vertex cage), or from its project's.
  s.params = CageParams{};
  s.params.auto_size = !(s.open_voxel_size > 0.0);
  s.params.voxel_size = s.params.auto_size ? s.model_extent / 20.0 : s.open_voxel_size;
  s.open_voxel_size = 0.0;
  s.project_path.clear();
  s.saved_project.reset();
  // The up axis chosen for this model before, else the preference (a project brings its own).
  s.camera.z_up = remembered_z_up(path).value_or(s.prefs.z_up);
  if (s.opening_project) apply_project_settings(s, *s.opening_project);
  s.model_dirty = s.voxels_dirty = s.cage_dirty = true;
  s.opened_at = Clock::now();
  s.awaiting_first_cage = true;
  s.stats = Stats{};
  remember_recent(s.recent, s.opening_project ? s.opening_project_path : path);
  save_recent_files(s.recent);
  frame_model(s);
  if (s.opening_project) apply_project_view(s, *s.opening_project);
  request_generation(s);
}

}  // namespace

bool open_model(EditorState& s, const std::string& path) {
  try {
    check_mesh_file(path);  // what can be refused at once is (the Open dialog shows it)
  } catch (const std::exception& e) {
    s.error = e.what();
    return false;
  }
  s.error.clear();
  s.load_failed = false;
  s.loading_path = path;
  s.load_job.request([path](const LatestJob<std::shared_ptr<const EditorState::LoadedModel>>::Progress& p) {
    std::vector<std::string> warnings;
    auto mesh = std::make_shared<Mesh>(load_mesh(path, [&p](double f) { return p(0.95 * f, "reading"); }, &warnings));
    if (!p(0.95, "checking the model")) throw Cancelled();
    const OrientedBox box = validated_model_box(*mesh);
    std::string warning;
    for (const std::string& w : warnings)  // shown under the file's name
      warning += (warning.empty() ? "" : "\n") + without_path(w, path, "the file");
    int64_t bytes = 0;
    const std::string hash = file_fingerprint(path, &bytes);
    return std::make_shared<const EditorState::LoadedModel>(EditorState::LoadedModel{path, mesh, box, warning, bytes, hash});
  });
  return true;
}

void groups_layer_changed(EditorState& s) {
  const bool groups = s.layers.inner_groups || s.layers.broad_groups;
  if (groups && s.layers.model) {
    s.layers.model = false;
    s.model_hidden_for_groups = true;
    s.notice = "model hidden: the groups lie inside it (M shows it again)";
  } else if (!groups && s.model_hidden_for_groups) {
    s.layers.model = true;
    s.model_hidden_for_groups = false;
    s.notice.clear();
  }
}

void frame_model(EditorState& s) {
  if (!s.model) return;
  // What is shown: the model as deformed (at rest in Edit mode) and the cage around it; the rest
  // model's box cut off a stretched cage and the model's tail.
  const DeformState& d = s.deform;
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY), hi = -lo;
  auto add = [&](const auto& points) {
    if (points.rows() == 0) return;
    lo = lo.cwiseMin(points.colwise().minCoeff().template cast<double>());
    hi = hi.cwiseMax(points.colwise().maxCoeff().template cast<double>());
  };
  const bool deformed = deform_bound(s) && d.mode != CageMode::Edit && d.model.rows() == s.model->V.rows();
  if (deformed) add(d.model);
  else add(s.model->V);
  if (deform_bound(s)) add(d.cage);
  else if (s.result) add(s.result->cage.V);
  const Eigen::RowVector3d c = 0.5 * (lo + hi);
  s.camera.frame(glm::vec3(float(c.x()), float(c.y()), float(c.z())), float(0.5 * (hi - lo).norm()));
}

void request_generation(EditorState& s) {
  if (!s.model) return;
  if (deform_edited(s)) {  // a new cage would throw the edits away: ask first
    confirm_discard_edits(s, [&s]() { request_generation(s); });
    return;
  }
  s.deform.params_committed = s.requested_params = s.params;
  s.notice.clear();  // a cancellation or export notice, or an error, is about earlier work
  s.error.clear();
  GenerateOptions opt;
  if (!s.params.auto_size) opt.voxel_size = s.params.voxel_size;
  opt.auto_size.mu0 = s.params.mu0;
  opt.auto_size.mu1 = s.params.mu1;
  opt.delta = s.params.delta_is_voxel ? 0.0 : (s.params.delta == 0.0f ? -1.0 : double(s.params.delta));
  opt.union_method = s.params.union_method == 1 ? UnionMethod::Nef : UnionMethod::Corefine;
  opt.max_cage_vertices = s.params.max_vertices;
  opt.drop_far_pieces = s.params.drop_far_pieces;
  const SymmetryMode symmetry_modes[] = {SymmetryMode::Auto, SymmetryMode::Off, SymmetryMode::X, SymmetryMode::Y,
                                         SymmetryMode::Z};
  opt.symmetry = symmetry_modes[std::clamp(s.params.symmetry, 0, 4)];
  std::shared_ptr<const Mesh> model = s.model;
  s.generation.request([model, opt](const LatestJob<std::shared_ptr<const CageResult>>::Progress& p) {
    return std::shared_ptr<const CageResult>(
        std::make_shared<CageResult>(generate_cage(*model, opt, p)));
  });
  s.generation_failed = false;
}

void request_preview(EditorState& s, double voxel_size) {
  if (!s.model) return;
  std::shared_ptr<const Mesh> model = s.model;
  s.preview_job.request([model, voxel_size](const LatestJob<std::shared_ptr<const Preview>>::Progress&) {
    auto p = std::make_shared<Preview>();
    p->voxel_size = voxel_size;
    p->layers = compute_voxel_layers(*model, voxel_size);
    return std::shared_ptr<const Preview>(p);
  });
}

void cancel_generation(EditorState& s) {
  s.generation.cancel();
  cancel_bind(s);
}

bool generation_pending(const EditorState& s) { return s.generation.busy() || s.deform.bind_job.busy(); }

void collect_jobs(EditorState& s) {
  collect_bind(s);
  if (auto o = s.load_job.poll()) {
    if (o->value) {
      const std::shared_ptr<const EditorState::LoadedModel> m = *o->value;
      // Another model throws the cage edits away: ask first.
      confirm_discard_edits(s, [&s, m]() {
        show_model(s, m->path, m->mesh, m->box);
        s.model_warning = m->warning;
        s.model_bytes = m->bytes;
        s.model_hash = m->hash;
      });
    } else if (!o->cancelled) {
      // The open model stays.
      s.error = without_path(o->error, s.loading_path, "'" + file_name(s.loading_path) + "'");
      s.load_failed = true;
    }
  }
  if (auto o = s.preview_job.poll()) {
    if (o->value) {
      s.preview = *o->value;
      ++s.stats.previews;
      s.voxels_dirty = true;
      s.stats.preview_arrived = true;  // latency measured once the frame showing it is swapped
      s.stats.preview_requested = o->requested;
      s.stats.preview_compute_ms = o->run_ms;
    } else if (!o->cancelled) {
      s.error = o->error;
    }
  }
  if (auto o = s.generation.poll()) {
    s.stats.last_generation_ms = o->run_ms;
    if (o->value) {
      // The new cage replaces the one on screen only when the model is bound to it: over cage
      // edits the user is asked first, and "Keep editing" leaves the cage, the status, the
      // controls and both exports as they were (bug: the panel and "generated cage" export had
      // moved on to a cage the model was not bound to).
      s.stats.cage_arrived = true;
      confirm_discard_edits(s, [&s, result = *o->value, made_with = s.requested_params]() {
        s.result = result;
        ++s.stats.generations;
        // A preview requested after this generation started stays (the user is still dragging).
        if (!s.preview_job.busy()) s.preview.reset();
        s.error.clear();
        s.generation_failed = false;
        if (s.params.auto_size) s.params.voxel_size = s.result->voxel_size;
        s.result_params = made_with;
        s.result_params.voxel_size = s.result->voxel_size;
        s.voxels_dirty = s.cage_dirty = true;
        s.model_dirty = true;  // narrow-part colours
        if (s.result->symmetry.symmetric_cage) {  // mirrored editing across the cage's own plane: exact pairs
          s.deform.symmetry = std::make_shared<const SymmetryPlane>(s.result->symmetry.plane);
          s.deform.mirror_axis = 3;
          set_mirror(s, true);
        }
        if (!s.result->evaluation.checks.all_pass() && s.result->evaluation.cage_vertices > 0)
          s.error = "the cage fails a check: " + s.result->evaluation.checks.failures();
        if (opening_project_model_shown(s) && s.opening_project->cage) bind_project_cage(s, *s.opening_project);
        else if (s.result->cage.F.rows() > 0)
          request_bind(s, std::shared_ptr<const Mesh>(s.result, &s.result->cage), "generated");
      });
    } else if (!o->cancelled) {
      s.error = "generation failed: " + o->error;
      s.generation_failed = true;
      s.awaiting_first_cage = false;
      if (s.result && !s.generation.busy()) s.params = s.result_params;  // the controls: the cage on screen
    } else if (!s.generation.busy()) {
      // Cancelled, and nothing newer runs: the controls go back to the cage on screen.
      s.awaiting_first_cage = false;
      s.preview_job.cancel();
      s.preview.reset();
      s.voxels_dirty = true;
      if (s.result) {
        s.params = s.result_params;
        char text[96];
        std::snprintf(text, sizeof text, "generation cancelled: the cage shown is for voxel size %.4g", s.result->voxel_size);
        s.notice = text;
      } else {
        s.notice = "generation cancelled: no cage yet (change a setting to generate one)";
      }
    }
  }
}

Mesh cage_to_export(const EditorState& s) {
  const DeformState& d = s.deform;
  if (deform_bound(s) && d.mode == CageMode::Edit) return Mesh{d.cage, d.edit.faces};
  if (deform_bound(s)) return *d.rest;
  if (s.result) return s.result->cage;
  return Mesh();
}

std::string export_cage(EditorState& s, const std::string& path) {
  const Mesh cage = cage_to_export(s);
  if (cage.F.rows() == 0) {
    s.error = "no cage to export yet";
    return s.error;
  }
  try {
    save_mesh(cage, path);
  } catch (const std::exception& e) {
    s.error = e.what();
    return s.error;
  }
  return "";
}

std::string export_verdict(const EditorState& s) {
  if (!s.model) return "";
  const Mesh cage = cage_to_export(s);
  if (cage.F.rows() == 0) return "";
  const CageChecks c = check_cage(cage, *s.model);
  return c.all_pass() ? ": every check passes" : ": CHECK FAILED: " + c.failures();
}

std::string apply_layer_list(LayerToggles& l, const std::string& list) {
  LayerToggles n;
  n.model = n.wireframe = n.voxels = n.inner_groups = n.broad_groups = n.narrow_parts = n.obbs =
      n.initial_cage = n.cage = false;
  bool classes_named = false;
  bool cage_parts_named = false;
  std::stringstream ss(list);
  std::string name;
  auto classes = [&]() {
    if (!classes_named) n.voxels_surface = n.voxels_inner = n.voxels_outer = false;
    classes_named = true;
    n.voxels = true;
  };
  auto cage_parts = [&]() {
    if (!cage_parts_named) n.cage_faces = n.cage_edges = n.cage_vertices = false;
    cage_parts_named = true;
    n.cage = true;
  };
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    if (name == "model") n.model = true;
    else if (name == "wireframe") n.wireframe = true, n.model = true;
    else if (name == "voxels") n.voxels = true;
    else if (name == "surface") classes(), n.voxels_surface = true;
    else if (name == "inner") classes(), n.voxels_inner = true;
    else if (name == "outer") classes(), n.voxels_outer = true;
    else if (name == "groups") n.inner_groups = true;
    else if (name == "broad") n.broad_groups = true;
    else if (name == "narrow") n.narrow_parts = true, n.model = true;
    else if (name == "obbs") n.obbs = true;
    else if (name == "initial") n.initial_cage = true;
    else if (name == "cage") n.cage = true;
    else if (name == "cage-faces") cage_parts(), n.cage_faces = true;
    else if (name == "cage-edges") cage_parts(), n.cage_edges = true;
    else if (name == "cage-vertices") cage_parts(), n.cage_vertices = true;
    else return name;
  }
  l = n;
  return "";
}

}  // namespace cagekit::editor
