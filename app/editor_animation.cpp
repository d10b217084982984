#include "app/editor_animation.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/editor_deform.hpp"
#include "app/editor_files.hpp"
#include "core/animate/animation_export.hpp"

namespace cagekit::editor {
namespace {

// The cage at the current time, when there are keys.
void pose_cage(EditorState& s) {
  s.anim.edit_pending = false;  // the cage follows the keys: no edit of the user's
  const CageAnimation& a = s.anim.animation;
  if (a.empty() || !deform_bound(s) || s.deform.mode == CageMode::Edit || a.cage_vertices() != s.deform.cage.rows()) return;
  const Points pose = a.pose_at(s.anim.time);
  if (pose != s.deform.cage) set_cage_positions(s, pose, true);
}

// The animation is of the bound cage (its counts), else it starts over.
void match_cage(EditorState& s) {
  const Mesh& cage = *s.deform.rest;
  if (s.anim.animation.cage_vertices() != cage.V.rows() || s.anim.animation.cage_faces() != cage.F.rows())
    reset_animation(s);
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", t);
  return buf;
}

}  // namespace

double timeline_length(const AnimationState& a) {
  return std::max(2.0, a.animation.empty() ? 0.0 : a.animation.end() + 1.0);
}

bool animation_unsaved(const EditorState& s) { return !s.anim.animation.empty() && s.anim.animation != s.anim.saved; }

void reset_animation(EditorState& s) {
  AnimationState& a = s.anim;
  const Mesh* cage = s.deform.rest.get();
  a.animation = cage ? CageAnimation(int(cage->V.rows()), int(cage->F.rows())) : CageAnimation();
  a.saved = a.animation;
  a.time = 0.0;
  a.playing = false;
  a.status.clear();
  if (!s.model_path.empty()) a.file = replace_extension(s.model_path, "") + "_animation";
}

void set_animation_time(EditorState& s, double time) {
  s.anim.playing = false;
  s.anim.time = std::clamp(time, 0.0, timeline_length(s.anim));
  pose_cage(s);
}

void insert_key(EditorState& s) {
  if (!deform_bound(s)) return;
  match_cage(s);
  // Frame steps add up rounding (24 steps of 1/24 s gave 0.9999999999999996): keys at whole ns.
  s.anim.time = std::round(s.anim.time * 1e9) / 1e9;
  push_undo(s, s.deform.cage);  // keys are undone like cage edits
  s.anim.animation.set_key(s.anim.time, s.deform.cage);
  s.anim.status = "key at " + seconds(s.anim.time) + " (" + std::to_string(s.anim.animation.keys().size()) + " keys)";
}

void delete_key_at_time(EditorState& s) {
  const int k = s.anim.animation.key_at(s.anim.time);
  if (k < 0) {
    s.anim.status = "no key at " + seconds(s.anim.time) + " to delete";
    return;
  }
  push_undo(s, s.deform.cage);
  s.anim.animation.remove_key(k);
  s.anim.status = "key at " + seconds(s.anim.time) + " deleted";
  pose_cage(s);
}

void toggle_playback(EditorState& s) {
  AnimationState& a = s.anim;
  if (a.playing) {
    a.playing = false;
    return;
  }
  if (a.animation.keys().size() < 2) {
    a.status = "insert two keys to play (K at two times)";
    return;
  }
  cancel_cage_transform(s);
  if (a.time >= a.animation.end()) a.time = a.animation.start();
  a.playing = true;
  a.last_tick = Clock::now();
}

void update_animation(EditorState& s) {
  AnimationState& a = s.anim;
  if (!deform_bound(s) || s.deform.mode == CageMode::Edit) {  // Edit mode: the cage at rest, keys untouched
    a.playing = false;
    return;
  }
  const DeformState& d = s.deform;
  const bool editing = d.gesture != CageGesture::None || d.tool != CageTool::None;
  if (a.playing && editing) a.playing = false;  // the user took the cage
  if (a.playing) {
    const Clock::time_point now = Clock::now();
    a.time += std::chrono::duration<double>(now - a.last_tick).count();
    a.last_tick = now;
    const double start = a.animation.start(), end = a.animation.end();
    if (a.time > end) {
      if (a.loop) a.time = start + std::fmod(a.time - start, std::max(end - start, 1e-6));
      else a.time = end, a.playing = false;
    }
    pose_cage(s);
    return;
  }
  // An edit (a drag, G/R/S, a typed position, undo, redo) while the time sits on a key. Only the
  // user's: a cage set by the program (a project opened, a binding) went into the key at 0 s
  // and overwrote it with the pose of another time.
  if (editing || !a.edit_pending) return;
  a.edit_pending = false;
  const int k = a.animation.key_at(a.time);
  if (k >= 0 && a.animation.cage_vertices() == d.cage.rows() && a.animation.keys()[size_t(k)].pose != d.cage)
    a.animation.set_key(a.time, d.cage);
}

bool animation_key(EditorState& s, int key, int mods) {
  if (!deform_bound(s) || s.deform.tool != CageTool::None || (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))) return false;
  AnimationState& a = s.anim;
  const double frame = 1.0 / std::max(1.0f, a.fps);
  switch (key) {
    case GLFW_KEY_K:
      if (mods & GLFW_MOD_SHIFT) delete_key_at_time(s);
      else insert_key(s);
      return true;
    case GLFW_KEY_SPACE: toggle_playback(s); return true;
    // One frame, onto the frame grid (adding 1/fps 24 times gave 0.9999999999999996).
    case GLFW_KEY_LEFT: set_animation_time(s, (std::round(a.time / frame) - 1.0) * frame); return true;
    case GLFW_KEY_RIGHT: set_animation_time(s, (std::round(a.time / frame) + 1.0) * frame); return true;
    case GLFW_KEY_UP:
    case GLFW_KEY_DOWN: {  // the next / previous key's time
      const auto& keys = a.animation.keys();
      double to = a.time;
      if (key == GLFW_KEY_UP) {
        for (const CageKey& k : keys)
          if (k.time > a.time + 1e-9) {
            to = k.time;
            break;
          }
      } else {
        for (auto it = keys.rbegin(); it != keys.rend(); ++it)
          if (it->time < a.time - 1e-9) {
            to = it->time;
            break;
          }
      }
      set_animation_time(s, to);
      return true;
    }
    default: return false;
  }
}

void save_animation_file(EditorState& s) {
  try {
    const std::string path = s.anim.file + ".json";
    save_animation(s.anim.animation, path);
    s.anim.saved = s.anim.animation;
    s.anim.status = "saved " + path;
  } catch (const std::exception& e) {
    s.anim.status = e.what();
  }
}

void load_animation_file(EditorState& s) {
  if (!deform_bound(s)) return;
  try {
    const std::string path = s.anim.file + ".json";
    CageAnimation loaded = load_animation(path, int(s.deform.rest->V.rows()), int(s.deform.rest->F.rows()));
    push_undo(s, s.deform.cage);
    s.anim.animation = std::move(loaded);  // only once it read whole: a bad file keeps the keys
    s.anim.saved = s.anim.animation;
    s.anim.status = "loaded " + path + ": " + std::to_string(s.anim.animation.keys().size()) + " keys";
    set_animation_time(s, s.anim.animation.start());
  } catch (const std::exception& e) {
    s.anim.status = e.what();
  }
}

void export_animation_glb(EditorState& s) {
  if (!deform_bound(s) || !s.model) return;
  try {
    const std::string path = s.anim.file + ".glb";
    const AnimationExport e = export_glb(*s.model, *s.deform.deformer, s.anim.animation, s.anim.fps, path);
    char buf[160];
    std::snprintf(buf, sizeof buf, ": %d morph targets, %s, %.1f MB", e.morph_targets,
                  e.exact ? "exact" : ("baked per frame, error " + std::to_string(e.max_error)).c_str(),
                  double(e.bytes) / 1e6);
    s.anim.status = "exported " + path + buf;
  } catch (const std::exception& e) {
    s.anim.status = e.what();
  }
}

void export_animation_frames(EditorState& s) {
  if (!deform_bound(s) || !s.model) return;
  try {
    const std::string folder = s.anim.file + "_frames";
    const AnimationExport e = export_obj_frames(*s.model, *s.deform.deformer, s.anim.animation, s.anim.fps, folder);
    s.anim.status = "exported " + std::to_string(e.frames) + " OBJ frames to " + folder + "/";
  } catch (const std::exception& e) {
    s.anim.status = e.what();
  }
}

}  // namespace cagekit::editor
