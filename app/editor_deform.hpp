// Live deformation in the editor (issue 4): bind the model to the cage in the background, edit
// the cage (select, drag, G/R/S with axis locks, typed-in positions), undo/redo, and the files
// of a deformation (deformed model and cage out, deformed cage in). Functions over EditorState;
// the numbers come from core's CageDeformer, the drawing from the scene.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "app/editor_state.hpp"
#include "core/edit/mirror_pairs.hpp"

namespace cagekit::editor {

// Starts binding s.model to `cage` in the background. The current binding (which has no edits:
// callers ask first) comes back if this one fails or is cancelled. `source` is "generated" or
// the cage's file name.
void request_bind(EditorState& s, std::shared_ptr<const Mesh> cage, const std::string& source);
// Binds the bound cage again with s.deform.coordinates (the Deform panel's choice), keeping the
// edits, the undo history and the selection: the model then follows the same cage positions.
void rebind_coordinates(EditorState& s);
// Binds `rest` (an edited rest cage) in the background; once bound the cage takes `pose` and the
// animation `animation` (both of `rest`'s vertices), and the undo history and selection stay.
// Until then the model stays as it is shown. A failed bind keeps the cage bound before.
void rebind_with_pose(EditorState& s, std::shared_ptr<const Mesh> rest, const Points& pose,
                      const CageAnimation& animation);
bool rebinding_with_pose(const EditorState& s);  // such a bind is under way
void cancel_bind(EditorState& s);
// UI thread, every frame: swaps in a finished binding.
void collect_bind(EditorState& s);
// Forgets the binding and the edits (new model).
void clear_deform(EditorState& s);

// A binding is ready (and no other is being computed): the model follows the cage, edits go.
bool deform_bound(const EditorState& s);
bool deform_edited(const EditorState& s); // the cage is off its rest positions: a regeneration would lose that
int selected_count(const EditorState& s);
int first_selected(const EditorState& s); // -1 if none

// Runs `action` now when nothing would be lost; otherwise asks first (modal, see draw_panels).
// Lost would be: cage edits (the cage off rest) and animation keys not saved to their .json.
void confirm_discard_edits(EditorState& s, std::function<void()> action);
// Quits, after asking when there is unsaved work (Ctrl+Q, the menu, the window's close button).
void request_quit(EditorState& s);

// Sets the current cage positions and updates the model: one weight column per moved vertex
// when few moved, the full product otherwise (or when `full`).
void set_cage_positions(EditorState& s, const Points& cage, bool full = false);
// Records `before` as an undoable edit (clears redo).
void push_undo(EditorState& s, const Points& before);
// The undo step of the state as it is now (positions, animation, time; the rest cage or the
// edited faces and map).
CageEdit current_edit_step(const EditorState& s);
void undo_edit(EditorState& s);
void redo_edit(EditorState& s);
void reset_to_rest(EditorState& s);  // undoable

// Cancels a G/R/S transform or a mouse drag in progress (the cage goes back to where it began).
void cancel_cage_transform(EditorState& s);

// Files; each returns "" or the error message (also stored in s.error).
std::string load_cage_file(EditorState& s, const std::string& path);        // bind a cage file
std::string load_deformed_cage(EditorState& s, const std::string& path);    // apply (undoable)
std::string export_deformed_model(EditorState& s, const std::string& path);
std::string export_deformed_cage(EditorState& s, const std::string& path);

// Input in deform mode. `key` is a GLFW key code; returns true when it was used.
bool deform_key(EditorState& s, int key, int mods);
// Mouse: button events queued since the last frame, then the per-frame cursor position.
void deform_mouse_button(EditorState& s, int button, bool press, int mods, glm::vec2 pos);
void deform_mouse_move(EditorState& s, glm::vec2 pos);

// Screen helpers (window pixels).
bool project_to_window(const ViewportInfo& v, const Vec3& p, glm::vec2& out, float* depth = nullptr);
int pick_cage_vertex(const EditorState& s, glm::vec2 pos, float radius_px = 12.0f);
// A cage vertex well apart from the others on screen (for the test hook), -1 if none.
// `among`, if given, says which vertices may be chosen.
int well_separated_cage_vertex(const EditorState& s, glm::vec2* where = nullptr,
                               const std::function<bool(int)>& among = {});

// Draws the box-selection rectangle, the axis of a locked transform and the tool's hint over the
// viewport (ImGui foreground list; call between NewFrame and Render).
void deform_overlay(const EditorState& s);
// The last action's notice or the error along the viewport's bottom edge, in every mode (in the
// panel they scrolled out of view).
void status_overlay(const EditorState& s);

// Statistics of a drag frame (ms); called by the main loop while a drag or transform runs.
void record_drag_frame(EditorState& s, double frame_ms, double upload_ms);
bool deform_dragging(const EditorState& s);
// The wheel during G/R/S with proportional editing on grows or shrinks its radius (Blender's);
// returns whether it took the wheel.
bool proportional_wheel(EditorState& s, float wheel);

// Mirrored edits: the plane (editor_state's mirror_axis through the model box's centre) and the
// tolerance of the pairing, in model sizes.
constexpr double kMirrorTolerance = 0.02;
MirrorPlane editor_mirror_plane(const EditorState& s);
// Mirroring on or off; turned on the first time for a model, it finds the model's symmetry plane
// and, when the model is symmetric, uses it.
void set_mirror(EditorState& s, bool on);

// The step Ctrl snaps a grab to: a power of ten, about a tenth of the model's size.
double grab_grid_step(const EditorState& s);

}  // namespace cagekit::editor
