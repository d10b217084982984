// Edit mode and topology edits in the editor (issue 24). Edit mode (E) edits the bound cage at
// rest as a mesh: the deform tools move its vertices (the model stays at rest), W splits the
// selected edge or subdivides the selected face, M collapses the selected edge, X or Delete
// deletes the selected vertices, T flips the selected edge; every edit is checked live
// (core/edit/cage_validity) and the offending faces are drawn. Leaving binds the edited cage in
// the background; the pose and every animation key carry over (a vertex moved at rest moves by
// the same offset in every pose; a new vertex gets its place in every pose as at rest). The
// same topology edits in Deform mode apply to the posed cage and keep the pose.
// Functions over EditorState; the edits themselves are core's (core/edit).
#pragma once
#include "app/editor_state.hpp"
#include "core/edit/edit_script.hpp"

namespace cagekit::editor {

// In Edit mode: the cage as edited, and the pose and keys carried to it (as leaving binds them).
void edited_cage_document(const EditorState& s, Mesh& cage, Points& pose, CageAnimation& keys);

// From Deform or View mode, with a bound cage; leaving goes to Deform mode.
void enter_edit_mode(EditorState& s);
void leave_edit_mode(EditorState& s);
void toggle_edit_mode(EditorState& s);

// The topology edit `kind` on the selection (2 vertices of an edge, 3 of a face, or vertices to
// delete), mirrored when mirroring is on; in Edit mode on the rest cage, in Deform mode on the
// posed cage (then bound again, the pose kept). The outcome or the refusal goes to
// s.deform.edit.status; a refusal changes nothing.
void topology_edit(EditorState& s, EditOp::Kind kind);

// The selected vertices onto the model's surface at s.deform.snap_clearance (Shift+S): in Edit
// mode the model at rest, in Deform mode the deformed model. Undoable.
void snap_selection(EditorState& s);

// Grow (=): add every vertex sharing a face with a selected one; Shrink (-): keep only those
// all of whose neighbours are selected; Linked (L): the selected vertices' whole pieces.
enum class SelectionChange { Grow, Shrink, Linked };
void change_selection(EditorState& s, SelectionChange how);

// Every frame: the live checks of the cage in Edit mode, when stale (during a drag at most
// every 100 ms).
void update_edit_validity(EditorState& s);

// Keys of Edit and Deform mode's topology edits and options (W, M, X, Delete, T; Shift+S snap;
// =, -, L selection; O proportional, Shift+M mirror). Returns whether it took the key.
bool edit_key(EditorState& s, int key, int mods);

// The faces of the cage as shown: the edited faces in Edit mode, else the bound rest cage's.
const Triangles& shown_cage_faces(const EditorState& s);

}  // namespace cagekit::editor
