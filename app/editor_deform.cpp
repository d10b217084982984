#include "app/editor_deform.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "app/editor_animation.hpp"
#include "app/editor_edit.hpp"
#include "app/editor_project.hpp"
#include "app/editor_files.hpp"
#include "core/edit/mirror_pairs.hpp"
#include "core/edit/soft_selection.hpp"
#include "core/mesh/mesh_io.hpp"
#include "render/layer_data.hpp"

namespace cagekit::editor {
namespace {

constexpr size_t kUndoLimit = 500;

glm::vec3 g3(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }
Vec3 v3(const glm::vec3& v) { return Vec3(v.x, v.y, v.z); }

// The mouse ray through window pixel `pos`: origin and unit direction.
void mouse_ray(const ViewportInfo& v, glm::vec2 pos, glm::vec3& origin, glm::vec3& dir) {
  const float x = (pos.x - v.x0) / v.w * 2.0f - 1.0f;
  const float y = 1.0f - (pos.y - v.y0) / v.h * 2.0f;
  const glm::mat4 inv = glm::inverse(v.proj * v.view);
  glm::vec4 a = inv * glm::vec4(x, y, -1.0f, 1.0f), b = inv * glm::vec4(x, y, 1.0f, 1.0f);
  a /= a.w;
  b /= b.w;
  origin = glm::vec3(a);
  dir = glm::normalize(glm::vec3(b - a));
}

glm::vec3 toward_camera(const ViewportInfo& v) {
  const glm::mat4 inv = glm::inverse(v.view);
  return glm::normalize(glm::vec3(inv[2]));  // the view's +Z axis, in world coordinates
}

// Where the mouse ray meets the plane through `p` facing the camera.
glm::vec3 on_view_plane(const ViewportInfo& v, glm::vec2 pos, const glm::vec3& p) {
  glm::vec3 o, d;
  mouse_ray(v, pos, o, d);
  const glm::vec3 n = toward_camera(v);
  const float den = glm::dot(d, n);
  if (std::abs(den) < 1e-8f) return p;
  return o + d * (glm::dot(p - o, n) / den);
}

// Parameter along the line (p, axis) of the point closest to the mouse ray.
float on_axis(const ViewportInfo& v, glm::vec2 pos, const glm::vec3& p, const glm::vec3& axis) {
  glm::vec3 o, d;
  mouse_ray(v, pos, o, d);
  const glm::vec3 w = p - o;
  const float b = glm::dot(axis, d), den = 1.0f - b * b;
  if (den < 1e-6f) return 0.0f;  // axis along the view: no motion
  return (b * glm::dot(d, w) - glm::dot(axis, w)) / den;
}

Vec3 selection_centroid(const DeformState& d, const Points& p) {
  Vec3 c = Vec3::Zero();
  int n = 0;
  for (int i = 0; i < p.rows(); ++i)
    if (d.selected[size_t(i)]) c += p.row(i).transpose(), ++n;
  return n ? Vec3(c / n) : c;
}

Vec3 axis_vector(int axis) { return axis >= 0 ? Vec3(Vec3::Unit(axis)) : Vec3::Zero(); }

bool has_selection(const DeformState& d) {
  return std::find(d.selected.begin(), d.selected.end(), char(1)) != d.selected.end();
}

// What the tool does at mouse `pos`: selected vertices x of d.start go to c + m (x - c) + t, c
// their centroid; `angle` (radians) and `factor` are the rotation's and the scale's amounts.
struct ToolMotion {
  Mat3 m = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  double angle = 0.0, factor = 1.0;
  Vec3 axis = Vec3::UnitZ();  // a rotation's axis (m turns by angle about it)
};


// The value typed during a tool, if it reads as a number (Blender's "G X 10").
bool typed_value(const DeformState& d, double* value) {
  if (d.typed.empty() || d.typed == "-" || d.typed == "." || d.typed == "-.") return false;
  char* end = nullptr;
  *value = std::strtod(d.typed.c_str(), &end);
  return end && *end == '\0' && std::isfinite(*value);
}

ToolMotion tool_motion(const EditorState& s, glm::vec2 pos) {
  const DeformState& d = s.deform;
  const ViewportInfo& v = d.viewport;
  const Vec3 c = selection_centroid(d, d.start);
  ToolMotion tm;
  Mat3& m = tm.m;
  Vec3& t = tm.t;
  // A typed value replaces the mouse: a distance along the axis (X when none is locked),
  // degrees about it (the view axis when none), or a scale factor (uniform when none).
  if (double value; typed_value(d, &value)) {
    if (d.tool == CageTool::Grab) {
      t = axis_vector(std::max(d.axis, 0)) * value;
    } else if (d.tool == CageTool::Rotate) {
      tm.angle = value * M_PI / 180.0;
      m = Eigen::AngleAxisd(tm.angle, d.axis >= 0 ? axis_vector(d.axis) : v3(toward_camera(v))).toRotationMatrix();
    } else {
      tm.factor = value;
      if (d.axis < 0) m *= value;
      else m(d.axis, d.axis) = value;
    }
    return tm;
  }
  if (d.tool == CageTool::Grab) {
    if (d.axis < 0) {
      t = v3(on_view_plane(v, pos, g3(c)) - on_view_plane(v, d.mouse_start, g3(c)));
    } else {
      const glm::vec3 a = g3(axis_vector(d.axis));
      const float facing = glm::dot(a, toward_camera(v));
      if (std::abs(facing) > 0.95f) {
        // The axis points nearly at the camera: the point on it closest to the mouse ray runs
        // off as the mouse moves (60 px moved the cow's vertex 4.6 units). Vertical mouse motion
        // moves along it instead, up toward the camera, a pixel per pixel at the selection.
        const float pixel = glm::length(on_view_plane(v, d.mouse_start + glm::vec2(0.0f, 1.0f), g3(c)) -
                                        on_view_plane(v, d.mouse_start, g3(c)));
        t = axis_vector(d.axis) * double((facing > 0 ? 1.0f : -1.0f) * (d.mouse_start.y - pos.y) * pixel);
      } else {
        t = axis_vector(d.axis) * double(on_axis(v, pos, g3(c), a) - on_axis(v, d.mouse_start, g3(c), a));
      }
    }
  } else {
    glm::vec2 cs;
    if (!project_to_window(v, c, cs)) return tm;
    const glm::vec2 a = d.mouse_start - cs, b = pos - cs;
    if (d.tool == CageTool::Rotate) {
      // Screen y points down: negate it for counter-clockwise-positive angles.
      double angle = std::atan2(-b.y, b.x) - std::atan2(-a.y, a.x);
      Vec3 axis = v3(toward_camera(v));
      if (d.axis >= 0) {
        axis = axis_vector(d.axis);
        if (glm::dot(g3(axis), toward_camera(v)) < 0) angle = -angle;
      }
      m = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      tm.angle = angle;
      tm.axis = axis;
    } else {
      const double f = std::max(glm::length(b), 1.0f) / std::max(glm::length(a), 1.0f);
      if (d.axis < 0) m *= f;
      else m(d.axis, d.axis) = f;
      tm.factor = f;
    }
  }
  // Ctrl snaps (grid step, 5 degrees, 0.1 of scale); Shift gives a tenth of the mouse's motion.
  const ImGuiIO& io = ImGui::GetIO();
  if (d.tool == CageTool::Grab) {
    if (io.KeyShift) t *= 0.1;
    if (io.KeyCtrl) {
      const double step = grab_grid_step(s);
      for (int k = 0; k < 3; ++k) t[k] = std::round(t[k] / step) * step;
    }
  } else if (d.tool == CageTool::Rotate) {
    const double mouse_angle = tm.angle;
    double angle = mouse_angle;
    if (io.KeyShift) angle *= 0.1;
    if (io.KeyCtrl) angle = std::round(angle / (5.0 * M_PI / 180.0)) * (5.0 * M_PI / 180.0);
    if (angle != mouse_angle) {
      m = Eigen::AngleAxisd(angle, tm.axis).toRotationMatrix();
      tm.angle = angle;
    }
  } else {
    double f = tm.factor;
    if (io.KeyShift) f = 1.0 + 0.1 * (f - 1.0);
    if (io.KeyCtrl) f = std::round(f / 0.1) * 0.1;
    if (f != tm.factor) {
      m = Mat3::Identity();
      if (d.axis < 0) m *= f;
      else m(d.axis, d.axis) = f;
      tm.factor = f;
    }
  }
  return tm;
}

// Cage positions for the motion `tm` about the selection's centroid, from d.start: the selected
// vertices all the way; with proportional editing the others within the radius of the nearest
// selected one by the falloff; with mirroring each moved vertex's partner by the mirror image of
// its motion (unless the motion moves the partner itself).
Points moved_positions(const EditorState& s, const ToolMotion& tm) {
  const DeformState& d = s.deform;
  const Vec3 c = selection_centroid(d, d.start);
  Points p = d.start;
  const std::vector<double> weight =
      soft_selection_weights(d.start, d.selected, d.proportional ? d.radius : 0.0, Falloff(d.falloff));
  for (int i = 0; i < p.rows(); ++i)
    if (weight[size_t(i)] > 0.0) {
      const Vec3 x = d.start.row(i).transpose();
      p.row(i) = (x + weight[size_t(i)] * (c + tm.m * (x - c) + tm.t - x)).transpose();
    }
  if (d.mirror && d.partners.size() == size_t(p.rows())) {
    const MirrorPlane plane = editor_mirror_plane(s);
    for (int i = 0; i < p.rows(); ++i) {
      const int q = d.partners[size_t(i)];
      if (weight[size_t(i)] > 0.0 && q >= 0 && q != i && weight[size_t(q)] == 0.0) {
        // The mirror image of the motion: a pair only nearly symmetric keeps its difference.
        p.row(q) = d.start.row(q) + plane.reflect_direction((p.row(i) - d.start.row(i)).transpose()).transpose();
      }
    }
  }
  return p;
}

// Cage positions for the tool at mouse `pos`, from d.start.
Points tool_positions(const EditorState& s, glm::vec2 pos) { return moved_positions(s, tool_motion(s, pos)); }

// A tool or drag begins at the cage as it is: its starting positions and mirror partners.
void begin_motion(EditorState& s) {
  DeformState& d = s.deform;
  d.start = d.cage;
  d.partners = d.mirror ? mirror_partners(d.cage, editor_mirror_plane(s), kMirrorTolerance * s.model_extent)
                        : std::vector<int>();
  if (d.proportional && !(d.radius > 0.0)) d.radius = 0.2 * s.model_extent;
}

void end_tool(EditorState& s, bool confirm) {
  DeformState& d = s.deform;
  if (d.gesture == CageGesture::Dragging) {  // a mouse drag: commit or take back, as for a tool
    if (!confirm) set_cage_positions(s, d.start, true);
    else if (d.cage != d.start) push_undo(s, d.start), set_cage_positions(s, d.cage, true);
    d.gesture = CageGesture::None;
  }
  if (!confirm) d.gesture = CageGesture::None;
  if (d.tool == CageTool::None) return;
  if (confirm) {
    if (d.cage != d.start) push_undo(s, d.start);
    set_cage_positions(s, d.cage, true);  // one full product: no float drift from many columns
  } else {
    set_cage_positions(s, d.start, true);
  }
  d.tool = CageTool::None;
  d.axis = -1;
  d.typed.clear();
}

void select_only(DeformState& d, int v) {
  std::fill(d.selected.begin(), d.selected.end(), char(0));
  if (v >= 0) d.selected[size_t(v)] = 1;
}

}  // namespace

void cancel_cage_transform(EditorState& s) { end_tool(s, false); }

double grab_grid_step(const EditorState& s) {
  return std::pow(10.0, std::floor(std::log10(std::max(s.model_extent, 1e-12))) - 1.0);
}

bool project_to_window(const ViewportInfo& v, const Vec3& p, glm::vec2& out, float* depth) {
  const glm::vec4 c = v.proj * v.view * glm::vec4(g3(p), 1.0f);
  if (c.w <= 1e-12f) return false;
  const glm::vec3 n = glm::vec3(c) / c.w;
  out = glm::vec2(v.x0 + (n.x * 0.5f + 0.5f) * v.w, v.y0 + (0.5f - n.y * 0.5f) * v.h);
  if (depth) *depth = n.z;
  return n.z > -1.0f && n.z < 1.0f;
}

int pick_cage_vertex(const EditorState& s, glm::vec2 pos, float radius_px) {
  const DeformState& d = s.deform;
  int best = -1;
  float best_dist = radius_px, best_depth = 2.0f;
  for (int i = 0; i < d.cage.rows(); ++i) {
    glm::vec2 q;
    float z = 0;
    if (!project_to_window(d.viewport, d.cage.row(i).transpose(), q, &z)) continue;
    const float dist = glm::length(q - pos);
    if (dist > radius_px) continue;
    // The nearest on screen; among (almost) equally near ones, the one in front.
    if (dist < best_dist - 2.0f || (dist < best_dist + 2.0f && z < best_depth)) {
      best = i;
      best_dist = std::min(dist, best_dist);
      best_depth = z;
    }
  }
  return best;
}

int well_separated_cage_vertex(const EditorState& s, glm::vec2* where, const std::function<bool(int)>& among) {
  const DeformState& d = s.deform;
  const ViewportInfo& v = d.viewport;
  const int n = int(d.cage.rows());
  std::vector<glm::vec2> q(static_cast<size_t>(n));
  std::vector<char> ok(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    if (!project_to_window(v, d.cage.row(i).transpose(), q[size_t(i)])) continue;
    if (among && !among(i)) continue;
    const glm::vec2 p = q[size_t(i)];
    const float m = 80.0f;  // room to drag
    ok[size_t(i)] = p.x > v.x0 + m && p.x < v.x0 + v.w - m && p.y > v.y0 + m && p.y < v.y0 + v.h - m;
  }
  int best = -1;
  float best_sep = -1;
  for (int i = 0; i < n; ++i) {
    if (!ok[size_t(i)]) continue;
    float sep = 1e30f;
    for (int j = 0; j < n; ++j)
      if (j != i) sep = std::min(sep, glm::length(q[size_t(j)] - q[size_t(i)]));
    if (sep > best_sep) best_sep = sep, best = i;
  }
  if (best >= 0 && where) *where = q[size_t(best)];
  return best;
}

void clear_deform(EditorState& s) {
  DeformState& d = s.deform;
  d.bind_job.cancel();
  d.deformer.reset();
  d.rest.reset();
  d.binding.reset();
  d.source.clear();
  d.warning.clear();
  d.bind_failed = false;
  d.cage.resize(0, 3);
  d.exported_cage.resize(0, 3);
  d.exported_to.clear();
  d.applied.resize(0, 3);
  d.model.resize(0, 3);
  d.selected.clear();
  d.undo.clear();
  d.redo.clear();
  d.tool = CageTool::None;
  d.gesture = CageGesture::None;
  d.pending_discard = nullptr;
  d.ask_discard = false;
  d.binding_pose.resize(0, 3);
  d.rest_edited = false;
  d.partners.clear();
  if (d.mode == CageMode::Edit) d.mode = CageMode::Deform;
  d.edit = RestEditing{};  // its clearance is of the old model
  d.symmetry.reset();
  if (d.mirror_axis == 3) d.mirror_axis = 0;
  d.stats = DeformStats{};
  d.model_dirty = d.colors_dirty = true;
  s.cage_dirty = true;
}

void request_bind(EditorState& s, std::shared_ptr<const Mesh> cage, const std::string& source) {
  if (!s.model || !cage || cage->F.rows() == 0) return;
  DeformState& d = s.deform;
  // The current binding stays until the new one is ready: a failed or cancelled bind leaves it.
  // It has no edits (callers ask first); while the bind runs it is neither shown nor editable.
  d.binding = cage;
  d.binding_source = source;
  d.binding_keeps_edits = false;
  s.notice.clear();  // about the cage bound before
  d.bind_failed = false;
  d.tool = CageTool::None;
  d.gesture = CageGesture::None;
  d.model_dirty = d.colors_dirty = true;
  s.cage_dirty = true;
  std::shared_ptr<const Mesh> model = s.model;
  const Coordinates kind = d.coordinates;
  d.bind_job.request([model, cage, kind](const LatestJob<std::shared_ptr<const CageDeformer>>::Progress& p) {
    BindOptions o;
    o.coordinates = kind;
    o.progress = [&p](double f) { return p(f, "binding"); };
    return std::shared_ptr<const CageDeformer>(std::make_shared<CageDeformer>(*cage, model->V, o));
  });
}

void rebind_with_pose(EditorState& s, std::shared_ptr<const Mesh> rest, const Points& pose,
                      const CageAnimation& animation) {
  DeformState& d = s.deform;
  const std::string source = d.source;
  request_bind(s, std::move(rest), source);
  d.binding_keeps_edits = true;
  d.binding_pose = pose;
  d.binding_animation = animation;
}

bool rebinding_with_pose(const EditorState& s) {
  const DeformState& d = s.deform;
  return d.binding && d.binding_keeps_edits && d.binding_pose.rows() > 0 && d.deformer;
}

MirrorPlane editor_mirror_plane(const EditorState& s) {
  const DeformState& d = s.deform;
  if (d.mirror_axis == 3 && d.symmetry) return d.symmetry->plane;
  const int axis = std::clamp(d.mirror_axis, 0, 2);
  MirrorPlane p;
  p.normal = Vec3::Unit(axis);
  if (s.model && s.model->V.rows() > 0) p = axis_mirror_plane(s.model->V, axis);
  return p;
}

void set_mirror(EditorState& s, bool on) {
  DeformState& d = s.deform;
  d.mirror = on;
  s.cage_dirty = true;  // vertices without a partner are drawn apart
  if (!on || d.symmetry || !s.model || s.model->F.rows() == 0) return;
  // Once per model (0.05 s on cow; the AABB tree of a million triangles takes about a second).
  d.symmetry = std::make_shared<const SymmetryPlane>(find_symmetry_plane(*s.model));
  if (d.symmetry->symmetric) d.mirror_axis = 3;  // a symmetric model: its own plane by default
}

void rebind_coordinates(EditorState& s) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || d.deformer->coordinates() == d.coordinates) return;
  cancel_cage_transform(s);
  // The posed cage and the model stay on screen while the other coordinates bind (the rest cage
  // shown for a second made the edits look lost).
  rebind_with_pose(s, d.rest, d.cage, s.anim.animation);
}

void cancel_bind(EditorState& s) { s.deform.bind_job.cancel(); }

void collect_bind(EditorState& s) {
  DeformState& d = s.deform;
  auto o = d.bind_job.poll();
  if (!o) return;
  if (d.bind_job.busy()) return;  // a newer binding is on its way
  if (o->value && d.binding) {
    // The same cage in the other coordinates, or an edited rest cage with its pose and keys.
    const bool keep = d.binding_keeps_edits && (d.binding == d.rest || d.binding_pose.rows() > 0);
    if (keep && d.binding != d.rest) d.rest_edited = true;  // an edited cage: regenerating would lose it
    if (!keep) d.rest_edited = false;
    if (keep && d.binding_pose.rows() > 0) {
      d.cage = d.binding_pose;
      s.anim.animation = d.binding_animation;
      d.selected.resize(size_t(d.cage.rows()), 0);
      d.binding_pose.resize(0, 3);
    }
    if (!keep && d.mode == CageMode::Edit) d.mode = CageMode::Deform;  // another cage: its edits were given up
    d.deformer = *o->value;
    d.rest = d.binding;
    d.source = d.binding_source;
    d.binding.reset();
    d.binding_keeps_edits = false;
    if (!keep) {
      reset_animation(s);  // another cage: its animation starts over
      d.cage = d.rest->V;
      d.folds = CageFolds{};
      d.selected.assign(size_t(d.cage.rows()), 0);
      d.undo.clear();
      d.redo.clear();
    }
    d.applied = d.cage.cast<float>();
    d.model.resize(d.deformer->model_points(), 3);
    d.deformer->deform_into(d.applied, d.model);
    d.folds = find_cage_folds(*d.rest, d.cage);
    d.stats.bind_ms = o->run_ms;
    d.stats.bind_points = d.deformer->model_points();
    d.stats.bind_cage_vertices = d.deformer->cage_vertices();
    d.warning = d.deformer->encloses() ? ""
                : d.deformer->coordinates() == Coordinates::Green
                    ? "cage does not enclose the model: bound anyway, but Green coordinates hold only inside "
                      "the cage: the model's vertices outside it will not follow (mean value coordinates extend "
                      "outside)"
                    : "cage does not enclose the model: bound anyway (mean value coordinates "
                      "extend outside), the model may follow it less smoothly";
    if (!keep) d.params_committed = s.params;
    if (s.error.rfind("binding ", 0) == 0) s.error.clear();  // an earlier bind's failure
    d.model_dirty = d.colors_dirty = true;
    s.cage_dirty = true;
  } else {
    if (!o->cancelled) {
      s.error = "binding " + d.binding_source + " failed: " + o->error;
      d.bind_failed = true;
    }
    d.binding.reset();  // the previous binding, if any, is back
    d.binding_keeps_edits = false;
    d.binding_pose.resize(0, 3);
    if (d.deformer) d.coordinates = d.deformer->coordinates();  // the panel shows the kind bound
    if (o->cancelled)
      s.notice = deform_bound(s) ? "binding cancelled: the model stays bound to the cage before"
                                 : "binding cancelled: the model is not bound (Bind in the Deform panel binds it)";
    d.model_dirty = d.colors_dirty = true;
    s.cage_dirty = true;
  }
}

bool deform_bound(const EditorState& s) { return s.deform.deformer && s.deform.rest && !s.deform.binding; }

bool deform_edited(const EditorState& s) {
  const DeformState& d = s.deform;
  // Undone or reset to rest: nothing to lose. Also while the bound cage is bound again in the
  // other coordinates (its edits come back then).
  if (d.mode == CageMode::Edit) return !d.undo.empty() || d.edit.pose != d.rest->V;  // leaving binds the edits
  if (d.rest_edited || (d.binding && d.binding_keeps_edits && d.binding != d.rest)) return true;  // an edited cage
  if (rebinding_with_pose(s)) return d.binding_pose.rows() != d.binding->V.rows() || d.binding_pose != d.binding->V;
  return (deform_bound(s) || (d.binding_keeps_edits && d.binding)) && d.rest && d.cage != d.rest->V;
}

int selected_count(const EditorState& s) {
  return int(std::count(s.deform.selected.begin(), s.deform.selected.end(), char(1)));
}

int first_selected(const EditorState& s) {
  const auto& sel = s.deform.selected;
  const auto it = std::find(sel.begin(), sel.end(), char(1));
  return it == sel.end() ? -1 : int(it - sel.begin());
}

void confirm_discard_edits(EditorState& s, std::function<void()> action) {
  if (!project_dirty(s)) {
    action();
    return;
  }
  s.deform.pending_discard = std::move(action);
  s.deform.ask_discard = true;
}

void request_quit(EditorState& s) {
  confirm_discard_edits(s, [&s]() { s.quit = true; });
}

void set_cage_positions(EditorState& s, const Points& cage, bool full) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || cage.rows() != d.cage.rows()) return;
  if (d.mode == CageMode::Edit) {  // the rest cage as edited: the model stays at rest
    d.cage = cage;
    d.edit.validity_stale = true;
    s.cage_dirty = true;
    return;
  }
  const auto t0 = Clock::now();
  d.cage = cage;
  std::vector<int> moved;
  for (int i = 0; i < cage.rows(); ++i)
    if ((cage.row(i).cast<float>() - d.applied.row(i)).cwiseAbs().maxCoeff() > 0.0f) moved.push_back(i);
  // One column alone costs under twice a column of the full product (0.7 ms against 53 ms / 129
  // on a 416k-vertex armadillo): columns win up to about half the cage; a third keeps a margin.
  const size_t column_limit = std::max<size_t>(4, size_t(cage.rows()) / 3);
  d.stats.last_update_columns = !full && moved.size() <= column_limit;
  if (d.stats.last_update_columns) {
    for (int i : moved) d.deformer->move_vertex(d.applied, d.model, i, cage.row(i).transpose().cast<float>());
  } else if (!moved.empty() || full) {
    d.applied = cage.cast<float>();
    d.deformer->deform_into(d.applied, d.model);
  }
  d.stats.frame_update_ms += ms_since(t0);
  // The fold check runs on every change (a few hundred faces: about a millisecond).
  if (d.rest && (full || !moved.empty())) d.folds = find_cage_folds(*d.rest, d.cage);
  if (!d.stats.last_update_columns && !full) d.stats.columns = false;
  d.model_dirty = true;
  s.cage_dirty = true;
}

void push_undo(EditorState& s, const Points& before) {
  DeformState& d = s.deform;
  s.notice.clear();  // an export, load or cancellation notice (or an error) is about the cage before this edit
  s.error.clear();
  CageEdit e = current_edit_step(s);  // the key is updated after the edit
  e.cage = before;
  s.anim.edit_pending = true;
  d.undo.push_back(std::move(e));
  if (d.undo.size() > kUndoLimit) d.undo.erase(d.undo.begin());
  d.redo.clear();
}

CageEdit current_edit_step(const EditorState& s) {
  const DeformState& d = s.deform;
  CageEdit e{d.cage, s.anim.animation, s.anim.time, {}, {}, {}};
  if (d.mode == CageMode::Edit) e.faces = d.edit.faces, e.map = d.edit.map;
  else e.rest = d.rest;
  return e;
}

namespace {

// The cage, the animation and its time of an undo step; another rest cage is bound again, the
// step's pose and animation kept.
void restore_edit(EditorState& s, const CageEdit& e) {
  DeformState& d = s.deform;
  s.anim.playing = false;
  if (d.mode == CageMode::Edit) {
    d.edit.faces = e.faces;
    d.edit.map = e.map;
    if (e.cage.rows() != d.cage.rows()) d.selected.assign(size_t(e.cage.rows()), 0);  // other vertices
    d.cage = e.cage;
    d.folds = CageFolds{};  // of the faces before; the check names the step's own
    set_cage_positions(s, e.cage, true);
    return;
  }
  if (e.rest && e.rest != d.rest) {
    rebind_with_pose(s, e.rest, e.cage, e.animation);
    s.anim.time = e.time;
    return;
  }
  s.anim.animation = e.animation;
  s.anim.time = e.time;
  set_cage_positions(s, e.cage, true);
  s.anim.edit_pending = true;
}

}  // namespace

void undo_edit(EditorState& s) {
  DeformState& d = s.deform;
  if (deform_dragging(s)) {  // in a grab, rotate, scale or drag, undo only cancels it (as Blender)
    end_tool(s, false);
    return;
  }
  if (d.undo.empty()) return;
  s.notice.clear();  // about the cage before
  d.redo.push_back(current_edit_step(s));
  const CageEdit e = std::move(d.undo.back());
  d.undo.pop_back();
  restore_edit(s, e);
}

void redo_edit(EditorState& s) {
  DeformState& d = s.deform;
  if (deform_dragging(s)) {  // as undo: only the transform is cancelled
    end_tool(s, false);
    return;
  }
  if (d.redo.empty()) return;
  s.notice.clear();  // about the cage before
  d.undo.push_back(current_edit_step(s));
  const CageEdit e = std::move(d.redo.back());
  d.redo.pop_back();
  restore_edit(s, e);
}

void reset_to_rest(EditorState& s) {
  DeformState& d = s.deform;
  end_tool(s, false);
  if (!deform_bound(s) || d.mode == CageMode::Edit || d.cage == d.rest->V) return;
  push_undo(s, d.cage);
  set_cage_positions(s, d.rest->V, true);
}

std::string load_cage_file(EditorState& s, const std::string& path) {
  if (!s.model) return s.error = "open a model before loading a cage";
  std::shared_ptr<Mesh> cage;
  try {
    cage = std::make_shared<Mesh>(load_mesh(path));
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  if (cage->F.rows() == 0) return s.error = file_name(path) + ": no faces; a cage is a closed triangle mesh";
  const std::string name = file_name(path);
  try {  // before asking to discard edits: a cage that cannot be bound must not cost them
    check_bindable_cage(*cage);
  } catch (const std::exception& e) {
    return s.error = name + ": " + e.what();
  }
  confirm_discard_edits(s, [&s, cage, name]() { request_bind(s, cage, name); });
  return "";
}

std::string load_deformed_cage(EditorState& s, const std::string& path) {
  DeformState& d = s.deform;
  if (!deform_bound(s)) return s.error = "no bound cage yet: a deformed cage applies to the bound one";
  Mesh m;
  try {
    m = load_mesh(path);
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  const Mesh& r = *d.rest;
  const std::string name = file_name(path);
  if (m.V.rows() != r.V.rows() || m.F.rows() != r.F.rows()) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s has %d vertices and %d faces, the bound cage %d and %d: a deformed cage keeps "
                  "the bound cage's vertices and faces",
                  name.c_str(), int(m.V.rows()), int(m.F.rows()), int(r.V.rows()), int(r.F.rows()));
    return s.error = buf;
  }
  for (int f = 0; f < r.F.rows(); ++f) {
    bool same = false;
    for (int k = 0; k < 3 && !same; ++k)
      same = m.F(f, 0) == r.F(f, k) && m.F(f, 1) == r.F(f, (k + 1) % 3) && m.F(f, 2) == r.F(f, (k + 2) % 3);
    if (!same)
      return s.error = name + ": face " + std::to_string(f) +
                       " differs from the bound cage's (same counts, other connectivity)";
  }
  // As the position field: a vertex 1000 model sizes from the centre makes no deformation.
  const double reach = 1000.0 * s.model_extent;
  for (int i = 0; i < m.V.rows(); ++i)
    if (!m.V.row(i).allFinite() || (m.V.row(i).transpose() - s.model_box.center).cwiseAbs().maxCoeff() > reach) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s: vertex %d lies more than %.3g from the model's centre (1000 times its size)",
                    name.c_str(), i, reach);
      return s.error = buf;
    }
  end_tool(s, false);
  push_undo(s, d.cage);
  set_cage_positions(s, m.V, true);
  s.notice = "loaded deformed cage " + name;
  return "";
}

std::string export_deformed_model(EditorState& s, const std::string& path) {
  if (!deform_bound(s) || !s.model) return s.error = "no deformed model: the model is not bound to a cage yet";
  Mesh m;
  m.V = s.deform.model.cast<double>();
  m.F = s.model->F;
  try {
    save_mesh(m, path);
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  s.deform.exported_cage = s.deform.cage, s.deform.exported_to = path;
  return "";
}

std::string export_deformed_cage(EditorState& s, const std::string& path) {
  if (!deform_bound(s)) return s.error = "no deformed cage: the model is not bound to a cage yet";
  Mesh m;
  m.V = s.deform.cage;
  m.F = shown_cage_faces(s);
  try {
    save_mesh(m, path);
  } catch (const std::exception& e) {
    return s.error = e.what();
  }
  s.deform.exported_cage = s.deform.cage, s.deform.exported_to = path;
  return "";
}

bool deform_key(EditorState& s, int key, int mods) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))) return false;
  auto start_tool = [&](CageTool t) {
    if (d.gesture != CageGesture::None || !has_selection(d)) return;
    if (d.tool == CageTool::None) begin_motion(s), d.mouse_start = d.mouse;
    else set_cage_positions(s, d.start);  // switching tools starts over
    d.tool = t;
    d.axis = -1;
    d.typed.clear();
    set_cage_positions(s, tool_positions(s, d.mouse));
  };
  // Typing a value during a tool: digits, '.', '-' (Blender's "G X 10 Enter"); Backspace edits.
  if (d.tool != CageTool::None) {
    char c = 0;
    if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) c = char('0' + key - GLFW_KEY_0);
    else if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) c = char('0' + key - GLFW_KEY_KP_0);
    else if (key == GLFW_KEY_PERIOD || key == GLFW_KEY_KP_DECIMAL) c = '.';
    else if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) c = '-';
    if (c != 0 || key == GLFW_KEY_BACKSPACE) {
      if (c == '-') d.typed = d.typed.rfind('-', 0) == 0 ? d.typed.substr(1) : "-" + d.typed;  // the sign toggles
      else if (c != 0) d.typed += c;
      else if (!d.typed.empty()) d.typed.pop_back();
      set_cage_positions(s, tool_positions(s, d.mouse));
      return true;
    }
  }
  switch (key) {
    case GLFW_KEY_G: start_tool(CageTool::Grab); return true;
    case GLFW_KEY_R: start_tool(CageTool::Rotate); return true;
    case GLFW_KEY_S: start_tool(CageTool::Scale); return true;
    case GLFW_KEY_X:
    case GLFW_KEY_Y:
    case GLFW_KEY_Z:
      if (d.tool != CageTool::None) {
        const int a = key - GLFW_KEY_X;
        d.axis = d.axis == a ? -1 : a;
        set_cage_positions(s, tool_positions(s, d.mouse));
      }
      return true;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      end_tool(s, true);
      return true;
    case GLFW_KEY_ESCAPE:
      if (d.gesture == CageGesture::Dragging) {  // a mouse drag: back to where it started
        set_cage_positions(s, d.start, true);
        d.gesture = CageGesture::None;
        return true;
      }
      if (d.gesture == CageGesture::BoxSelect) {
        d.gesture = CageGesture::None;
        return true;
      }
      if (d.tool == CageTool::None) return false;  // falls through to cancelling background work
      end_tool(s, false);
      return true;
    case GLFW_KEY_A:
      if (d.tool == CageTool::None) {  // all; when all are selected already, none
        const char v = std::count(d.selected.begin(), d.selected.end(), char(1)) == long(d.selected.size()) ? 0 : 1;
        std::fill(d.selected.begin(), d.selected.end(), v);
        d.colors_dirty = true;
        s.cage_dirty = true;
      }
      return true;
    case GLFW_KEY_H: d.ghost = !d.ghost; return true;
    case GLFW_KEY_I: d.influence = !d.influence, d.colors_dirty = true; return true;
    default: return false;
  }
}

void deform_mouse_button(EditorState& s, int button, bool press, int mods, glm::vec2 pos) {
  DeformState& d = s.deform;
  if (!deform_bound(s)) return;
  d.mouse = pos;
  if (button == GLFW_MOUSE_BUTTON_RIGHT && press) {
    end_tool(s, false);
    return;
  }
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (press) {
    if (d.tool != CageTool::None) {
      end_tool(s, true);
      return;
    }
    if (mods & GLFW_MOD_ALT) return;  // Alt+left is the camera's
    if (!s.layers.cage) return;         // hidden vertices are not picked (the hint says so)
    d.gesture = CageGesture::Pressed;
    d.press = pos;
    d.press_vertex = pick_cage_vertex(s, pos);
    d.press_shift = (mods & GLFW_MOD_SHIFT) != 0;
    return;
  }
  switch (d.gesture) {
    case CageGesture::Pressed:  // a click
      if (d.press_vertex >= 0 && d.press_shift) d.selected[size_t(d.press_vertex)] ^= 1;
      else if (d.press_vertex >= 0) select_only(d, d.press_vertex);
      else if (!d.press_shift) select_only(d, -1);
      break;
    case CageGesture::Dragging:
      if (d.cage != d.start) push_undo(s, d.start);
      set_cage_positions(s, d.cage, true);
      break;
    case CageGesture::BoxSelect: {
      const glm::vec2 lo = glm::min(d.press, pos), hi = glm::max(d.press, pos);
      if (!d.press_shift) select_only(d, -1);
      for (int i = 0; i < d.cage.rows(); ++i) {
        glm::vec2 q;
        if (project_to_window(d.viewport, d.cage.row(i).transpose(), q) && q.x >= lo.x && q.x <= hi.x &&
            q.y >= lo.y && q.y <= hi.y)
          d.selected[size_t(i)] = 1;
      }
      break;
    }
    default: break;
  }
  d.gesture = CageGesture::None;
  d.colors_dirty = true;
  s.cage_dirty = true;
}

void deform_mouse_move(EditorState& s, glm::vec2 pos) {
  DeformState& d = s.deform;
  if (!deform_bound(s)) return;
  const bool moved = pos != d.mouse;
  d.mouse = pos;
  if (d.tool != CageTool::None) {
    if (moved) set_cage_positions(s, tool_positions(s, pos));
    return;
  }
  if (d.gesture == CageGesture::Pressed && glm::length(pos - d.press) > 4.0f) {
    if (d.press_vertex >= 0) {
      if (!d.selected[size_t(d.press_vertex)]) {
        if (!d.press_shift) select_only(d, -1);
        d.selected[size_t(d.press_vertex)] = 1;
        d.colors_dirty = true;
      }
      begin_motion(s);
      d.gesture = CageGesture::Dragging;
    } else {
      d.gesture = CageGesture::BoxSelect;
    }
  }
  if (d.gesture == CageGesture::Dragging && moved) {
    // The grabbed vertex stays under the cursor: translate in the view plane through it.
    const glm::vec3 anchor = g3(d.start.row(d.press_vertex).transpose());
    ToolMotion tm;
    tm.t = v3(on_view_plane(d.viewport, pos, anchor) - on_view_plane(d.viewport, d.press, anchor));
    set_cage_positions(s, moved_positions(s, tm));
  }
}

void deform_overlay(const EditorState& s) {
  const DeformState& d = s.deform;
  const ViewportInfo& v = d.viewport;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();  // under dialogs and menus, over the 3D view
  const ImVec2 corner(v.x0 + 10, v.y0 + 8);
  if (!deform_bound(s)) {
    dl->AddText(corner, IM_COL32(255, 200, 120, 255),
                d.bind_job.busy() ? "Deform mode: binding the model to the cage..."
                                  : "Deform mode: no bound cage (generate or load one)");
    return;
  }
  if (d.gesture == CageGesture::BoxSelect) {
    const ImVec2 a(d.press.x, d.press.y), b(d.mouse.x, d.mouse.y);
    dl->AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                      IM_COL32(255, 220, 60, 40));
    dl->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                IM_COL32(255, 220, 60, 200));
  }
  const char* names[] = {"", "Grab", "Rotate", "Scale"};
  char hint[256];
  if (d.tool != CageTool::None) {
    const char* axes[] = {" along X", " along Y", " along Z"};
    const char* about[] = {" about X", " about Y", " about Z"};  // a rotation turns about an axis
    const ToolMotion tm = tool_motion(s, d.mouse);
    char amount[96];
    if (d.tool == CageTool::Grab)  // + 0.0: no "-0"
      std::snprintf(amount, sizeof amount, "by (%.4g, %.4g, %.4g)", tm.t.x() + 0.0, tm.t.y() + 0.0, tm.t.z() + 0.0);
    else if (d.tool == CageTool::Rotate) std::snprintf(amount, sizeof amount, "by %.1f degrees", tm.angle * 180.0 / M_PI);
    else std::snprintf(amount, sizeof amount, "by %.3f", tm.factor);
    if (!d.typed.empty()) {
      const char* unit = d.tool == CageTool::Grab ? "" : d.tool == CageTool::Rotate ? " degrees" : "x";
      char typed[64];
      std::snprintf(typed, sizeof typed, "[%s%s] ", d.typed.c_str(), unit);
      std::string a = std::string(typed) + amount;
      std::snprintf(amount, sizeof amount, "%s", a.c_str());
    }
    std::snprintf(hint, sizeof hint, "%s%s %s   X/Y/Z axis, type a value, Enter or click confirms, Esc or right click cancels",
                  names[int(d.tool)], d.axis >= 0 ? (d.tool == CageTool::Rotate ? about : axes)[d.axis] : "", amount);
    if (d.proportional && d.radius > 0.0) {  // the falloff's reach, around the selection
      const Vec3 c = selection_centroid(d, d.start);
      const glm::mat4 inv = glm::inverse(v.view);
      const Vec3 right(inv[0][0], inv[0][1], inv[0][2]);
      glm::vec2 a, b;
      if (project_to_window(v, c, a) && project_to_window(v, c + d.radius * right, b))
        dl->AddCircle(ImVec2(a.x, a.y), glm::length(b - a), IM_COL32(255, 220, 120, 160), 64, 1.5f);
    }
    if (d.axis >= 0) {
      const Vec3 c = selection_centroid(d, d.start);
      const double r = 0.75 * s.model_extent;
      glm::vec2 a, b;
      project_to_window(v, c - r * axis_vector(d.axis), a);
      project_to_window(v, c + r * axis_vector(d.axis), b);
      const ImU32 col[] = {IM_COL32(240, 80, 80, 220), IM_COL32(110, 220, 90, 220), IM_COL32(90, 140, 250, 220)};
      dl->PushClipRect(ImVec2(v.x0, v.y0), ImVec2(v.x0 + v.w, v.y0 + v.h));
      dl->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), col[d.axis], 1.5f);
      dl->PopClipRect();
    }
  } else if (!s.layers.cage) {
    std::snprintf(hint, sizeof hint, "%s: the cage is hidden; show it (Alt+C) to pick its vertices",
                  d.mode == CageMode::Edit ? "Edit mode (E)" : "Deform mode (Tab)");
  } else if (d.mode == CageMode::Edit) {
    std::snprintf(hint, sizeof hint,
                  "Edit mode (E), the cage at rest: %d of %d vertices selected   G/R/S, W split, M collapse, "
                  "X delete, T flip%s%s",
                  selected_count(s), int(d.cage.rows()), d.mirror ? ", mirror on" : "",
                  d.proportional ? ", proportional on" : "");
  } else {
    std::snprintf(hint, sizeof hint, "Deform mode (Tab): %d of %d cage vertices selected   G/R/S transform, A all%s%s",
                  selected_count(s), int(d.cage.rows()), d.mirror ? ", mirror on" : "",
                  d.proportional ? ", proportional on" : "");
  }
  dl->AddText(corner, IM_COL32(255, 230, 150, 255), hint);
  if (d.mode == CageMode::Edit) {  // the live check, where the eye is
    const CageValidity& v = d.edit.validity;
    const std::string verdict = v.valid() ? "every check passes"
                                          : "FAILS: " + v.summary() + " (" +
                                                std::to_string(v.offending_faces().size()) + " faces in orange)";
    dl->AddText(ImVec2(corner.x, corner.y + 18), v.valid() ? IM_COL32(140, 230, 140, 255) : IM_COL32(255, 140, 60, 255),
                verdict.c_str());
  }
  if (d.influence) {  // the weights view's colour scale, bottom left of the viewport
    const float x0 = v.x0 + 10, y0 = v.y0 + v.h - 30, w = 160, h = 10;
    for (int i = 0; i < 32; ++i) {
      const glm::vec4 c = render::influence_color((float(i) + 0.5f) / 32.0f);
      dl->AddRectFilled(ImVec2(x0 + w * float(i) / 32, y0), ImVec2(x0 + w * float(i + 1) / 32, y0 + h),
                        ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)));
    }
    dl->AddText(ImVec2(x0, y0 + h + 2), IM_COL32(230, 230, 230, 255), "0");
    dl->AddText(ImVec2(x0 + w + 6, y0 - 3), IM_COL32(230, 230, 230, 255),
                first_selected(s) >= 0 ? "selection's weight (its largest = 1)" : "weights: select cage vertices");
  }
}

void status_overlay(const EditorState& s) {
  const std::string& text = !s.error.empty() ? s.error : s.notice;
  if (text.empty()) return;
  const ViewportInfo& v = s.deform.viewport;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImVec2 at(v.x0 + 10, v.y0 + v.h - 24);
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2), IM_COL32(20, 22, 26, 200));
  dl->AddText(at, !s.error.empty() ? IM_COL32(255, 120, 110, 255) : IM_COL32(225, 225, 225, 255), text.c_str());
}

void record_drag_frame(EditorState& s, double frame_ms, double upload_ms) {
  DeformStats& st = s.deform.stats;
  const double n = st.drag_frames;
  st.drag_frame_avg = (st.drag_frame_avg * n + frame_ms) / (n + 1);
  st.drag_frame_max = std::max(st.drag_frame_max, frame_ms);
  st.update_avg = (st.update_avg * n + st.frame_update_ms) / (n + 1);
  st.update_max = std::max(st.update_max, st.frame_update_ms);
  st.upload_avg = (st.upload_avg * n + upload_ms) / (n + 1);
  st.upload_max = std::max(st.upload_max, upload_ms);
  st.frame_update_ms = 0;
  ++st.drag_frames;
}

bool proportional_wheel(EditorState& s, float wheel) {
  DeformState& d = s.deform;
  if (!d.proportional || d.tool == CageTool::None) return false;
  d.radius *= std::pow(1.15, double(wheel));
  set_cage_positions(s, tool_positions(s, d.mouse));
  return true;
}

bool deform_dragging(const EditorState& s) {
  return s.deform.tool != CageTool::None || s.deform.gesture == CageGesture::Dragging;
}

}  // namespace cagekit::editor
