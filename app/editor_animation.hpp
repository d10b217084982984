// The cage animation in deform mode (issue 17): keys of cage poses on a timeline, scrubbing and
// playback (the model follows the interpolated cage live), an edit at a key's time updating
// that key, and the animation's files (JSON, glTF binary, OBJ frames). Functions over
// EditorState; the numbers come from core/animate.
#pragma once
#include "app/editor_state.hpp"

namespace cagekit::editor {

// The timeline's length in seconds: at least 2 s, and 1 s past the last key.
double timeline_length(const AnimationState& a);
// Every frame (UI thread): playback advances the time and poses the cage; an edit made while the
// time sits on a key goes into that key (once the gesture or tool is over).
void update_animation(EditorState& s);
// Keys that the animation's .json does not hold (none saved yet, or changed since the save or load).
bool animation_unsaved(const EditorState& s);
// A new binding of another cage: the animation starts over for it (same cage: kept).
void reset_animation(EditorState& s);
// Moves the time (stops playback) and poses the cage there when there are keys.
void set_animation_time(EditorState& s, double time);
// Key changes are undo steps, like cage edits (the undo history holds the animation too).
void insert_key(EditorState& s);      // the current cage pose at the current time (replaces a key there)
void delete_key_at_time(EditorState& s);
void toggle_playback(EditorState& s);
// Keys in deform mode: K insert key, Shift+K delete the key at the time, Space play / pause,
// Left / Right one frame, Up / Down the next / previous key. Returns whether it took the key.
bool animation_key(EditorState& s, int key, int mods);
// The animation's files, named from s.anim.file; the outcome goes to s.anim.status.
void save_animation_file(EditorState& s);
void load_animation_file(EditorState& s);
void export_animation_glb(EditorState& s);
void export_animation_frames(EditorState& s);

}  // namespace cagekit::editor
