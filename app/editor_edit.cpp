#include "app/editor_edit.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>

#include "app/editor_deform.hpp"
#include "core/edit/snap_to_model.hpp"

namespace cagekit::editor {
namespace {

std::vector<int> selection(const DeformState& d) {
  std::vector<int> v;
  for (size_t i = 0; i < d.selected.size(); ++i)
    if (d.selected[i]) v.push_back(int(i));
  return v;
}

// The animation with every key carried through `map` and moved by `offset` (#new x 3, or empty).
CageAnimation mapped_animation(const CageAnimation& a, const VertexMap& map, const Mesh& cage, const Points& offset) {
  CageAnimation out(int(cage.V.rows()), int(cage.F.rows()));
  out.interpolation = a.interpolation;
  for (const CageKey& k : a.keys()) {
    Points pose = apply_vertex_map(k.pose, map);
    if (offset.rows() == pose.rows()) pose += offset;
    out.set_key(k.time, pose);
  }
  return out;
}

// The selected vertices after an edit, renumbered; new vertices selected.
void carry_selection(DeformState& d, const VertexMap& map) {
  std::vector<char> sel(size_t(map.new_count()), 0);
  for (size_t i = 0; i < map.new_of_old.size() && i < d.selected.size(); ++i)
    if (d.selected[i] && map.new_of_old[i] >= 0) sel[size_t(map.new_of_old[i])] = 1;
  for (size_t k = 0; k < map.appended.size(); ++k) sel[sel.size() - map.appended.size() + k] = 1;
  if (!map.appended.empty())  // a split or subdivision: the new vertex alone, ready to move
    for (size_t i = 0; i + map.appended.size() < sel.size(); ++i) sel[i] = 0;
  d.selected = std::move(sel);
  d.colors_dirty = true;
}

// The op for the selection, or an explanation of what to select.
bool op_for_selection(const DeformState& d, EditOp::Kind kind, std::vector<EditOp>& ops, std::string& why) {
  const std::vector<int> sel = selection(d);
  EditOp op;
  op.kind = kind;
  switch (kind) {
    case EditOp::Kind::SplitEdge:
      if (sel.size() == 3) {
        op.kind = EditOp::Kind::SubdivideFace;
        op.v = {sel[0], sel[1], sel[2]};
      } else if (sel.size() == 2) {
        op.v = {sel[0], sel[1], -1};
      } else {
        why = "select the two vertices of an edge to split it, or the three of a face to subdivide it";
        return false;
      }
      break;
    case EditOp::Kind::CollapseEdge:
    case EditOp::Kind::FlipEdge:
      if (sel.size() != 2) {
        why = std::string("select the two vertices of an edge to ") + (kind == EditOp::Kind::FlipEdge ? "flip" : "collapse") + " it";
        return false;
      }
      op.v = {sel[0], sel[1], -1};  // a collapse keeps the lower-numbered vertex
      break;
    case EditOp::Kind::DeleteVertex:
      if (sel.empty()) {
        why = "select the vertices to delete";
        return false;
      }
      // Highest first: deleting one renumbers only those after it.
      for (auto it = sel.rbegin(); it != sel.rend(); ++it) {
        op.v = {*it, -1, -1};
        ops.push_back(op);
      }
      return true;
    default: why = "not a topology edit"; return false;
  }
  ops.push_back(op);
  return true;
}

}  // namespace

const Triangles& shown_cage_faces(const EditorState& s) {
  return s.deform.mode == CageMode::Edit ? s.deform.edit.faces : s.deform.rest->F;
}

void enter_edit_mode(EditorState& s) {
  DeformState& d = s.deform;
  if (d.mode == CageMode::Edit) return;
  if (!deform_bound(s)) {
    d.edit.status = "no bound cage to edit yet (generate or load one)";
    return;
  }
  cancel_cage_transform(s);
  s.anim.playing = false;
  RestEditing& e = d.edit;
  if (!e.clearance && s.model) e.clearance = std::make_shared<const ModelClearance>(*s.model);
  e.faces = d.rest->F;
  e.map = VertexMap::identity(int(d.rest->V.rows()));
  e.pose = d.cage;
  e.deform_undo = std::move(d.undo);
  e.deform_redo = std::move(d.redo);
  d.undo.clear();
  d.redo.clear();
  e.validity_stale = true;
  e.status.clear();
  d.mode = CageMode::Edit;
  d.cage = d.rest->V;
  s.cage_dirty = true;
  d.model_dirty = true;
}

void edited_cage_document(const EditorState& s, Mesh& cage, Points& pose, CageAnimation& keys) {
  const DeformState& d = s.deform;
  const RestEditing& e = d.edit;
  cage = Mesh{d.cage, e.faces};
  const Points offset = d.cage - apply_vertex_map(d.rest->V, e.map);  // rest moves, as offsets of every pose
  pose = apply_vertex_map(e.pose, e.map) + offset;
  keys = mapped_animation(s.anim.animation, e.map, cage, offset);
}

void leave_edit_mode(EditorState& s) {
  DeformState& d = s.deform;
  if (d.mode != CageMode::Edit) return;
  cancel_cage_transform(s);
  RestEditing& e = d.edit;
  Mesh edited;
  Points pose;
  CageAnimation keys;
  edited_cage_document(s, edited, pose, keys);
  const bool changed = !d.undo.empty() && !(edited.F.rows() == d.rest->F.rows() && edited.F == d.rest->F &&
                                            edited.V == d.rest->V);
  // The history before Edit mode comes back, with the whole visit as one step of it.
  const CageEdit before{e.pose, s.anim.animation, s.anim.time, d.rest, {}, {}};
  d.undo = std::move(e.deform_undo);
  d.redo = std::move(e.deform_redo);
  d.mode = CageMode::Deform;
  if (!changed) {
    d.cage = e.pose;
    d.selected.assign(size_t(d.cage.rows()), 0);
    d.folds = find_cage_folds(*d.rest, d.cage);
    e.status = "left edit mode: no change";
  } else {
    d.undo.push_back(before);
    d.redo.clear();
    d.cage = e.pose;  // the posed cage as before, until the edited cage is bound
    d.selected.assign(size_t(d.cage.rows()), 0);
    d.folds = find_cage_folds(*d.rest, d.cage);
    rebind_with_pose(s, std::make_shared<const Mesh>(edited), pose, keys);
    e.status = "binding the edited cage (" + std::to_string(edited.V.rows()) + " vertices)" +
               (e.validity.valid() ? "" : "; it fails: " + e.validity.summary());
  }
  s.cage_dirty = true;
  d.model_dirty = d.colors_dirty = true;
}

void toggle_edit_mode(EditorState& s) {
  if (s.deform.mode == CageMode::Edit) leave_edit_mode(s);
  else enter_edit_mode(s);
}

void topology_edit(EditorState& s, EditOp::Kind kind) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || d.mode == CageMode::View) return;
  cancel_cage_transform(s);
  const bool at_rest = d.mode == CageMode::Edit;
  Mesh cage{d.cage, at_rest ? d.edit.faces : d.rest->F};
  std::vector<EditOp> ops;
  std::string why;
  if (!op_for_selection(d, kind, ops, why)) {
    d.edit.status = s.notice = why;
    return;
  }
  std::optional<MirrorPlane> plane;
  if (d.mirror) plane = editor_mirror_plane(s);
  VertexMap map = VertexMap::identity(int(cage.V.rows()));
  int mirrored = 0;
  try {
    for (const EditOp& op : ops) {
      EditOp renumbered = op;  // earlier deletions of this batch renumber later ones
      for (int k = 0; k < 3; ++k)
        if (op.v[size_t(k)] >= 0) renumbered.v[size_t(k)] = map.new_of_old[size_t(op.v[size_t(k)])];
      if (renumbered.v[0] < 0) continue;  // gone with a mirrored deletion
      bool was_mirrored = false;
      EditResult r = apply_edit_op(cage, renumbered, plane, kMirrorTolerance * s.model_extent, &was_mirrored);
      mirrored += was_mirrored;
      map = compose(map, r.map);
      cage = std::move(r.cage);
    }
  } catch (const EditRefused& e) {
    d.edit.status = std::string(edit_op_name(ops.front().kind)) + " refused: " + e.what();
    s.notice = d.edit.status;  // along the viewport's bottom, where it is seen
    return;
  }
  const std::string done = std::string(edit_op_name(ops.front().kind == EditOp::Kind::SplitEdge && selection(d).size() == 3
                                                        ? EditOp::Kind::SubdivideFace
                                                        : ops.front().kind)) +
                           ": " + std::to_string(cage.V.rows()) + " vertices, " + std::to_string(cage.F.rows()) +
                           " faces" + (mirrored ? " (mirrored)" : "");
  push_undo(s, d.cage);
  carry_selection(d, map);
  if (at_rest) {
    d.edit.faces = cage.F;
    d.edit.map = compose(d.edit.map, map);
    d.folds = CageFolds{};  // of the faces before; the check below names the new ones
    d.cage = cage.V;
    d.edit.validity_stale = true;
    d.edit.status = s.notice = done;
  } else {
    // The posed cage was edited: the rest cage gets the same vertices (blended as in the pose)
    // and faces, every key too; then it is bound again with the pose.
    const Mesh rest{apply_vertex_map(d.rest->V, map), cage.F};
    const CageAnimation keys = mapped_animation(s.anim.animation, map, rest, Points());
    rebind_with_pose(s, std::make_shared<const Mesh>(rest), cage.V, keys);
    d.edit.status = s.notice = done + "; binding it";
  }
  s.cage_dirty = true;
}

void update_edit_validity(EditorState& s) {
  DeformState& d = s.deform;
  RestEditing& e = d.edit;
  if (d.mode != CageMode::Edit || !e.validity_stale || !s.model || !e.clearance) return;
  const auto now = Clock::now();
  if (deform_dragging(s) && now - e.checked < std::chrono::milliseconds(100)) return;
  const Points reference = apply_vertex_map(d.rest->V, e.map);
  e.validity = check_cage_validity(Mesh{d.cage, e.faces}, *s.model, *e.clearance, &reference);
  e.validity_stale = false;
  e.checked = now;
  // The offending faces are drawn as folds are in Deform mode.
  d.folds = CageFolds{};
  d.folds.folded = e.validity.offending_faces();
  d.folds.intersecting_faces = e.validity.faces_meeting_cage;
  d.folds.inverted_faces = e.validity.faces_turned;
  d.folds.self_intersecting = !e.validity.faces_meeting_cage.empty();
  s.cage_dirty = true;
}

void snap_selection(EditorState& s) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || d.mode == CageMode::View || !s.model) return;
  const std::vector<int> sel = selection(d);
  if (sel.empty()) {
    d.edit.status = "select the vertices to snap to the model";
    return;
  }
  if (!(d.snap_clearance > 0.0)) d.snap_clearance = 0.01 * s.model_extent;
  // In Edit mode the model at rest; in Deform mode the model as deformed.
  const Mesh surface = d.mode == CageMode::Edit ? *s.model : Mesh{d.model.cast<double>(), s.model->F};
  Points picked(Eigen::Index(sel.size()), 3);
  for (size_t k = 0; k < sel.size(); ++k) picked.row(Eigen::Index(k)) = d.cage.row(sel[k]);
  Points snapped;
  try {
    snapped = snap_to_model(surface, picked, d.snap_clearance);
  } catch (const std::exception& e) {
    d.edit.status = std::string("snap refused: ") + e.what();
    return;
  }
  cancel_cage_transform(s);
  push_undo(s, d.cage);
  Points p = d.cage;
  for (size_t k = 0; k < sel.size(); ++k) p.row(sel[k]) = snapped.row(Eigen::Index(k));
  set_cage_positions(s, p, true);
  d.edit.status = "snapped " + std::to_string(sel.size()) + " vertices to the model";
}

void change_selection(EditorState& s, SelectionChange how) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || d.mode == CageMode::View) return;
  const Triangles& faces = shown_cage_faces(s);
  const size_t n = size_t(d.cage.rows());
  if (d.selected.size() != n) return;
  std::vector<char> next = d.selected;
  auto grow_once = [&](const std::vector<char>& from) {  // every vertex sharing a face with one in `from`
    std::vector<char> to = from;
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
      if (from[size_t(faces(f, 0))] || from[size_t(faces(f, 1))] || from[size_t(faces(f, 2))])
        for (int k = 0; k < 3; ++k) to[size_t(faces(f, k))] = 1;
    return to;
  };
  if (how == SelectionChange::Grow) {
    next = grow_once(d.selected);
  } else if (how == SelectionChange::Linked) {
    for (std::vector<char> more = grow_once(next); more != next; more = grow_once(next)) next = more;
  } else {  // shrink: only the vertices whose every neighbour is selected stay
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      const bool whole = d.selected[size_t(faces(f, 0))] && d.selected[size_t(faces(f, 1))] && d.selected[size_t(faces(f, 2))];
      if (!whole)
        for (int k = 0; k < 3; ++k) next[size_t(faces(f, k))] = 0;
    }
  }
  d.selected = std::move(next);
  d.colors_dirty = true;
  s.cage_dirty = true;
}

bool edit_key(EditorState& s, int key, int mods) {
  DeformState& d = s.deform;
  if (d.mode == CageMode::View || d.tool != CageTool::None || d.gesture != CageGesture::None) return false;
  if (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT)) return false;
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_W: topology_edit(s, EditOp::Kind::SplitEdge); return true;
    case GLFW_KEY_M:
      if (shift) {
        set_mirror(s, !d.mirror);
        d.edit.status = !d.mirror            ? std::string("mirror off")
                        : d.mirror_axis == 3 ? "mirror on: the model's own plane"
                                             : std::string("mirror on (") + "XYZ"[d.mirror_axis] + ")";
      } else {
        topology_edit(s, EditOp::Kind::CollapseEdge);
      }
      return true;
    case GLFW_KEY_X:
    case GLFW_KEY_DELETE: topology_edit(s, EditOp::Kind::DeleteVertex); return true;
    case GLFW_KEY_T: topology_edit(s, EditOp::Kind::FlipEdge); return true;
    case GLFW_KEY_S:
      if (!shift) return false;  // S alone scales
      snap_selection(s);
      return true;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: change_selection(s, SelectionChange::Grow); return true;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: change_selection(s, SelectionChange::Shrink); return true;
    case GLFW_KEY_L: change_selection(s, SelectionChange::Linked); return true;
    case GLFW_KEY_O:
      d.proportional = !d.proportional;
      if (d.proportional && !(d.radius > 0.0)) d.radius = 0.2 * s.model_extent;
      return true;
    default: return false;
  }
}

}  // namespace cagekit::editor
