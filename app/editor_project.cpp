#include "app/editor_project.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/editor_actions.hpp"
#include "app/editor_animation.hpp"
#include "app/editor_deform.hpp"
#include "app/editor_edit.hpp"
#include "app/editor_files.hpp"
#include "core/mesh/mesh_io.hpp"

namespace cagekit::editor {
namespace {

namespace fs = std::filesystem;

fs::path autosave_path() { return config_dir() / "autosave.cagekit"; }
fs::path autosave_marker() { return config_dir() / "autosave.json"; }

double autosave_seconds() {
  if (const char* v = std::getenv("CAGEKIT_AUTOSAVE_SECONDS"); v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (end && *end == '\0' && s > 0.0) return s;
  }
  return 60.0;
}

// The autosave and its marker: which project it was (if any), when, and whether the session
// quit (then nothing is offered at the next start).
void write_autosave(const EditorState& s, bool clean_exit) {
  if (config_dir().empty() || !s.model) return;
  try {
    std::error_code ec;
    fs::create_directories(config_dir(), ec);
    save_project(current_project(s), autosave_path().string());
    nlohmann::json m = {{"project_path", s.project_path}, {"model", s.model_path},
                        {"time", std::time(nullptr)}, {"clean_exit", clean_exit}};
    write_file_atomically(autosave_marker().string(), m.dump() + "\n");
  } catch (const std::exception&) {  // a read-only home: no autosave, nothing else lost
  }
}

}  // namespace

bool is_project_path(const std::string& path) { return fs::path(path).extension() == ".cagekit"; }

bool open_path(EditorState& s, const std::string& path) {
  return is_project_path(path) ? open_project_file(s, path).empty() : open_model(s, path);
}

Project current_project(const EditorState& s) {
  Project p;
  const DeformState& d = s.deform;
  p.model_path = s.model_path.empty() ? "" : absolute_path(s.model_path);
  p.model_bytes = s.model_bytes;
  p.model_hash = s.model_hash;
  const CageParams& c = s.params;
  p.settings.auto_size = c.auto_size;
  p.settings.voxel_size = c.voxel_size;
  p.settings.mu0 = c.mu0;
  p.settings.mu1 = c.mu1;
  p.settings.delta_is_voxel = c.delta_is_voxel;
  p.settings.delta = c.delta;
  p.settings.nef_union = c.union_method == 1;
  p.settings.max_vertices = c.max_vertices;
  p.settings.drop_far_pieces = c.drop_far_pieces;
  p.settings.symmetry = kSymmetryNames[std::clamp(c.symmetry, 0, 4)];
  p.z_up = s.camera.z_up;
  p.green = d.coordinates == Coordinates::Green;
  p.cage_source = d.source.empty() ? "generated" : d.source;
  if (deform_bound(s) && d.mode == CageMode::Edit) {
    Mesh cage;
    edited_cage_document(s, cage, p.pose, p.animation);
    p.cage = std::move(cage);
  } else if (deform_bound(s)) {
    p.cage = *d.rest;
    p.pose = d.cage;
    p.animation = s.anim.animation;
  } else if (rebinding_with_pose(s)) {
    p.cage = *d.binding;
    p.pose = d.binding_pose;
    p.animation = d.binding_animation;
  } else if (s.result && s.result->cage.F.rows() > 0) {
    p.cage = s.result->cage;
    p.pose = s.result->cage.V;
    p.animation = CageAnimation(int(p.cage->V.rows()), int(p.cage->F.rows()));
  }
  if (p.cage && p.animation.cage_vertices() != p.cage->V.rows())
    p.animation = CageAnimation(int(p.cage->V.rows()), int(p.cage->F.rows()));
  p.time = s.anim.time;
  const glm::vec3& t = s.camera.target;
  p.view.target = Vec3(t.x, t.y, t.z);
  p.view.distance = s.camera.distance;
  p.view.yaw = s.camera.yaw;
  p.view.pitch = s.camera.pitch;
  return p;
}

std::vector<std::string> project_changes(const Project& a, const Project& b) {
  std::vector<std::string> out;
  auto same = [](const Points& x, const Points& y) { return x.rows() == y.rows() && x == y; };
  if (a.cage.has_value() != b.cage.has_value() ||
      (a.cage && (!same(a.cage->V, b.cage->V) || a.cage->F.rows() != b.cage->F.rows() || a.cage->F != b.cage->F)))
    out.push_back("the edited cage (" + std::to_string(b.cage ? b.cage->V.rows() : 0) + " vertices)");
  if (a.animation != b.animation)
    out.push_back("the animation (" + std::to_string(b.animation.keys().size()) + " keys)");
  if (!same(a.pose, b.pose)) out.push_back("the cage's pose");
  if (!(a.settings == b.settings) || a.z_up != b.z_up || a.green != b.green) out.push_back("the settings");
  if (out.empty() && !same_document(a, b)) out.push_back("changes");
  return out;
}

bool project_dirty(const EditorState& s) {
  if (s.opening_project) return false;  // being opened: nothing of it is lost yet
  if (s.saved_project) return !same_document(current_project(s), *s.saved_project);
  return deform_edited(s) || animation_unsaved(s);
}

std::string save_project_file(EditorState& s, const std::string& path) {
  if (!s.model) return s.error = "open a model before saving a project";
  try {
    const Project p = current_project(s);
    save_project(p, path);
    s.project_path = absolute_path(path);
    s.saved_project = std::make_shared<const Project>(p);
    s.anim.saved = s.anim.animation;  // the keys are in the project
    remember_recent(s.recent, s.project_path);
    save_recent_files(s.recent);
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  s.notice = "saved the project " + file_name(path);
  return "";
}

std::string open_project_file(EditorState& s, const std::string& path) {
  Project p;
  try {
    p = load_project(path);
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  std::error_code ec;
  if (!fs::is_regular_file(p.model_path, ec))
    return s.error = file_name(path) + ": its model '" + p.model_path + "' is missing: put it back, or open the model "
                     "and load the cage by hand";
  auto project = std::make_shared<const Project>(std::move(p));
  const std::string absolute = absolute_path(path);
  confirm_discard_edits(s, [&s, project, absolute]() {
    if (!open_model(s, project->model_path)) return;
    s.opening_project = project;
    s.opening_project_path = absolute;
  });
  return "";
}

void apply_project_settings(EditorState& s, const Project& p) {
  CageParams& c = s.params;
  c.auto_size = p.settings.auto_size;
  c.voxel_size = p.settings.voxel_size > 0.0 ? p.settings.voxel_size : c.voxel_size;
  c.mu0 = float(p.settings.mu0);
  c.mu1 = float(p.settings.mu1);
  c.delta_is_voxel = p.settings.delta_is_voxel;
  c.delta = float(p.settings.delta);
  c.union_method = p.settings.nef_union ? 1 : 0;
  c.max_vertices = p.settings.max_vertices;
  c.drop_far_pieces = p.settings.drop_far_pieces;
  c.symmetry = 1;
  for (int i = 0; i < 5; ++i)
    if (p.settings.symmetry == kSymmetryNames[i]) c.symmetry = i;
  s.camera.z_up = p.z_up;
  s.deform.coordinates = p.green ? Coordinates::Green : Coordinates::MeanValue;
  const std::string change = model_change(p);
  if (!change.empty()) s.model_warning = change;
}

void apply_project_view(EditorState& s, const Project& p) {
  s.camera.target = glm::vec3(float(p.view.target.x()), float(p.view.target.y()), float(p.view.target.z()));
  s.camera.distance = float(p.view.distance);
  s.camera.yaw = float(p.view.yaw);
  s.camera.pitch = float(p.view.pitch);
}

void bind_project_cage(EditorState& s, const Project& p) {
  if (!p.cage) return;
  const Points pose = p.pose.rows() == p.cage->V.rows() ? p.pose : p.cage->V;
  rebind_with_pose(s, std::make_shared<const Mesh>(*p.cage), pose, p.animation);
  s.deform.binding_source = p.cage_source;
  s.anim.time = p.time;  // the pose is the cage at that time
  s.anim.edit_pending = false;
}

bool opening_project_model_shown(const EditorState& s) {
  return s.opening_project && s.model && !s.load_job.busy() &&
         absolute_path(s.model_path) == absolute_path(s.opening_project->model_path);
}

bool update_project(EditorState& s) {
  // An opened project is the saved state once its model is in and its cage bound (a model
  // opened before it may still be generating or binding meanwhile).
  if (opening_project_model_shown(s) && deform_bound(s) && !s.generation.busy() && !s.deform.bind_job.busy()) {
    s.model_warning = model_change(*s.opening_project);
    s.project_path = s.opening_project_path;
    s.deform.params_committed = s.params;
    s.opening_project.reset();
    if (s.opening_restored) {  // unsaved work: compared with its project as saved (if it had one)
      s.opening_restored = false;
      s.saved_project.reset();
      try {
        if (!s.project_path.empty()) s.saved_project = std::make_shared<const Project>(load_project(s.project_path));
      } catch (const std::exception&) {
        s.project_path.clear();
      }
      s.notice = "restored the unsaved work of the last session";
    } else {
      s.saved_project = std::make_shared<const Project>(current_project(s));
      s.anim.saved = s.anim.animation;
      s.notice = "opened the project " + file_name(s.project_path);
    }
  }
  if (s.opening_project && (s.load_failed || s.generation_failed)) s.opening_project.reset();
  // The first unsaved change is saved at once (a crash in the first minute lost it), then every
  // period while there are unsaved changes.
  const auto now = Clock::now();
  const bool due = std::chrono::duration<double>(now - s.last_autosave).count() >= autosave_seconds();
  const bool dirty = s.model && project_dirty(s);
  if (dirty && (due || !s.autosaved_dirty)) {
    write_autosave(s, false);
    s.last_autosave = now;
  }
  s.autosaved_dirty = dirty;
  return dirty;
}

void autosave_at_quit(EditorState& s) {
  std::error_code ec;
  if (project_dirty(s)) write_autosave(s, true);
  else fs::remove(autosave_marker(), ec);  // nothing unsaved: nothing to offer
}

std::string crashed_session_time() {
  try {
    std::ifstream in(autosave_marker());
    if (!in) return "";
    const nlohmann::json m = nlohmann::json::parse(in);
    std::error_code ec;
    if (m.value("clean_exit", true) || !fs::exists(autosave_path(), ec)) return "";
    const std::time_t t = m.value("time", std::time_t(0));
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    const std::string project = m.value("project_path", std::string());
    return std::string(text) + (project.empty() ? "" : ", of the project " + file_name(project));
  } catch (const std::exception&) {
    return "";
  }
}

void restore_autosave(EditorState& s) {
  std::string project_path;
  try {
    std::ifstream in(autosave_marker());
    project_path = nlohmann::json::parse(in).value("project_path", std::string());
  } catch (const std::exception&) {
  }
  open_project_file(s, autosave_path().string());
  // The restored work is unsaved: it is the project's (if it had one) once saved again.
  s.opening_project_path = project_path;
  s.opening_restored = true;
  discard_autosave();
}

void discard_autosave() {
  std::error_code ec;
  fs::remove(autosave_marker(), ec);
}

}  // namespace cagekit::editor
