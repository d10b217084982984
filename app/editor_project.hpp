// Projects in the editor (issue 25): save and open the whole session (core/project), unsaved
// changes in the title, and the autosave offered after a crash.
//
// A project's state is the model (by path, size and hash), the generation settings, the up
// axis, the bound rest cage with its edits, the coordinates, the pose, the animation keys and
// the view. Opening one reads the model in the background, generates with its settings (the
// layers) and binds the project's cage with its pose and keys instead of the generated one.
// The autosave (config folder, autosave.cagekit) is written every minute (CAGEKIT_AUTOSAVE_SECONDS
// overrides, for tests) while there is unsaved work, and on quitting with unsaved work; a start
// after a session that ended without quitting offers to restore it.
#pragma once
#include <string>
#include <vector>

#include "app/editor_state.hpp"
#include "core/project/project_file.hpp"

namespace cagekit::editor {

// What differs between two states of a project, for the discard dialog ("the cage", "the pose",
// "2 animation keys", "the settings", ...).
std::vector<std::string> project_changes(const Project& saved, const Project& now);

// The state as a project (the model's path absolute).
Project current_project(const EditorState& s);
// Unsaved changes: against the project saved or opened, else (no project) cage edits or
// animation keys not saved.
bool project_dirty(const EditorState& s);

// Writes the project to `path` (atomically) and makes it the editor's project. "" or the error.
std::string save_project_file(EditorState& s, const std::string& path);
// Reads the project and opens its model (after asking when work would be lost). "" or the error
// (the open model and its work stay then).
std::string open_project_file(EditorState& s, const std::string& path);
bool is_project_path(const std::string& path);  // ".cagekit"
// A model or a project (by extension), as the Open dialog, the recent files and the command line
// take them. Returns whether it was accepted (else s.error says why).
bool open_path(EditorState& s, const std::string& path);

// Opening a project, from editor_actions: its settings and up axis before generating, its view
// once the model is framed, and its cage bound (with pose and keys) instead of the generated one.
void apply_project_settings(EditorState& s, const Project& p);
void apply_project_view(EditorState& s, const Project& p);
void bind_project_cage(EditorState& s, const Project& p);
// A project is being opened and its model is the one shown (a model opened before may still
// deliver its generation meanwhile).
bool opening_project_model_shown(const EditorState& s);

// UI thread, every frame: applies an opened project once its model and generation are in, and
// writes the autosave when it is due. Returns whether there are unsaved changes (project_dirty,
// computed once a frame: the title shows it).
bool update_project(EditorState& s);
// At quit: the autosave of unsaved work (marked as a clean exit), or none without any.
void autosave_at_quit(EditorState& s);
// At start: whether the last session ended without quitting and left unsaved work, with the
// time it was saved ("" when not); restore_autosave opens it (the work marked unsaved).
std::string crashed_session_time();
void restore_autosave(EditorState& s);
void discard_autosave();

}  // namespace cagekit::editor
