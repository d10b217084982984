// What the editor does, as functions over its state: open a model, (re)generate the cage, live
// previews, collect background results, export. Called from panels, keys and the test hooks.
#pragma once
#include <string>

#include "app/editor_state.hpp"

namespace cagekit::editor {

// Starts reading the mesh in the background (state.load_job); once it is in, it replaces the open
// model and an automatic-size generation starts. A file refused at once (missing, a folder, an
// unknown extension, unreadable or empty) sets state.error and returns false; one that fails
// while read sets state.error and state.load_failed later. Either way the previous model, cage
// and edits stay. With cage edits a loaded model asks first.
bool open_model(EditorState& s, const std::string& path);

// Starts (or restarts, cancelling a running one) the full generation with state.params.
void request_generation(EditorState& s);
// Starts the cheap voxel/group/OBB stages for `voxel_size` (slider being dragged).
void request_preview(EditorState& s, double voxel_size);
void cancel_generation(EditorState& s);

// UI thread, every frame: swaps in finished results (sets the dirty flags), records errors.
void collect_jobs(EditorState& s);

// True while the cage shown is not the one for the current model and parameters.
bool generation_pending(const EditorState& s);

// The cage that Export cage writes: in Edit mode the cage as edited, with a bound cage the bound
// rest cage (the user's rest edits in it), else the generated one.
Mesh cage_to_export(const EditorState& s);
// Writes cage_to_export; returns "" or the error message (also stored in state.error).
std::string export_cage(EditorState& s, const std::string& path);
// What the exported cage's checks say, for the notice: ": every check passes" or
// ": CHECK FAILED: ..." (an invalid cage is exported, never silently called verified).
std::string export_verdict(const EditorState& s);

// "voxels,groups,obbs,cage" -> layer toggles (those named on, every other layer off).
// Names: model wireframe voxels surface inner outer groups broad narrow obbs initial cage
//        cage-faces cage-edges cage-vertices. Returns "" or the unknown name.
std::string apply_layer_list(LayerToggles& layers, const std::string& list);

// After the inner or dilated groups layer changed. The groups lie inside the model: turning
// one on hides the opaque model, with a notice (M shows it again); turning both off shows the
// model again if this hid it.
void groups_layer_changed(EditorState& s);

// Frames the model (or nothing) in the camera.
void frame_model(EditorState& s);

}  // namespace cagekit::editor
