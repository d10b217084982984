// The one editor state that the panels, the input handling and the scene read and write.
// UI thread only; background jobs hand results over through LatestJob::poll.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <functional>

#include "app/editor_files.hpp"
#include "app/editor_jobs.hpp"
#include "core/animate/cage_animation.hpp"
#include "core/deform/cage_deformer.hpp"
#include "core/deform/cage_folds.hpp"
#include "core/edit/cage_edit.hpp"
#include "core/edit/cage_validity.hpp"
#include "core/mesh/symmetry_plane.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/project/project_file.hpp"
#include "render/orbit_camera.hpp"

namespace cagekit::editor {

struct LayerToggles {
  bool model = true;
  bool wireframe = false;
  bool voxels = false;            // voxels by class, with the three class toggles below
  bool voxels_surface = true;
  bool voxels_inner = true;
  bool voxels_outer = false;
  bool inner_groups = false;      // inner voxels, one colour per group g_i
  bool broad_groups = false;      // dilated, merged groups g_i^m
  bool narrow_parts = false;      // model vertices coloured by narrow part P_j^n
  bool obbs = false;              // narrow-part boxes, wireframe
  bool initial_cage = false;      // union before refinement, wireframe
  bool symmetry_plane = false;    // the symmetry plane (the cage's, else the model's), a grid
  bool cage = true;               // final cage
  bool cage_faces = true;
  bool cage_edges = true;
  bool cage_vertices = true;
};

struct SliceControl {
  int axis = -1;      // -1 off, 0..2 grid axis i, j, k
  int lo = 0, hi = 0; // inclusive, interior cells (1..dims-2 in grid indices)
};

struct CageParams {
  bool auto_size = true;     // Algorithm 1; false: fixed voxel_size
  double voxel_size = 0.0;   // model units (slider value)
  float mu0 = 0.8f, mu1 = 1.2f;
  bool delta_is_voxel = true;  // delta = voxel size
  float delta = 0.0f;          // used when !delta_is_voxel (< 0: no close-vertex merge)
  int union_method = 0;        // 0 corefine, 1 nef
  int max_vertices = 0;        // the cage's vertex budget, 0: none (GenerateOptions::max_cage_vertices)
  bool drop_far_pieces = false;  // GenerateOptions::drop_far_pieces
  int symmetry = 1;              // GenerateOptions::symmetry: an index of kSymmetryNames
};
inline constexpr const char* kSymmetryNames[] = {"auto", "off", "x", "y", "z"};  // the project file's words

// The voxel/group/OBB layers of a live preview (slider being dragged).
struct Preview {
  double voxel_size = 0.0;
  VoxelLayers layers;
};

struct Stats {
  double open_to_cage_ms = -1;    // file opened -> first cage uploaded
  double last_generation_ms = 0;  // wall time of the last generation job
  double preview_latency_ms = -1; // slider change -> preview layers uploaded (last)
  double frame_ms_busy_avg = 0, frame_ms_busy_max = 0;  // while a generation ran
  int frames_busy = 0;
  int generations = 0, previews = 0;  // finished since the model opened
  // Set when a preview or the first cage was uploaded; measured after that frame's swap.
  bool preview_arrived = false;
  bool cage_arrived = false;  // a generation result was swapped in this frame
  Clock::time_point preview_requested;
  double preview_compute_ms = 0;  // compute_voxel_layers alone
  double draw_ms = 0;             // the last frame, from its events to its swap (waits excluded)
};

// The viewport rectangle in window coordinates (pixels, origin top-left) and the camera matrices
// of the last frame: what picking and dragging project with.
struct ViewportInfo {
  float x0 = 0, y0 = 0, w = 1, h = 1;
  glm::mat4 view{1.0f}, proj{1.0f};
};

// Blender-style modal transforms of the selected cage vertices.
enum class CageTool { None, Grab, Rotate, Scale };
// What the left mouse button is doing in deform mode.
enum class CageGesture { None, Pressed, Dragging, BoxSelect };

struct DeformStats {
  double bind_ms = -1;            // last successful bind (weights computed)
  int bind_points = 0, bind_cage_vertices = 0;
  // While a vertex drag or a G/R/S transform runs: frame time and model update time.
  int drag_frames = 0;
  double drag_frame_avg = 0, drag_frame_max = 0;
  double update_avg = 0, update_max = 0;  // model positions (weights x cage), ms per frame
  double upload_avg = 0, upload_max = 0;  // normals and GPU upload of the deformed model, ms
  bool columns = true;                    // every update of the drag used single weight columns
  double frame_update_ms = 0;             // this frame's model updates so far
  bool last_update_columns = false;       // the last update used single columns
  void begin_drag() {
    drag_frames = 0;
    drag_frame_avg = drag_frame_max = update_avg = update_max = upload_avg = upload_max = 0;
    columns = true;
  }
};

// What the cage interaction is doing (issue 24): View, the cage is shown; Deform (Tab), the
// model follows the cage as it is edited; Edit (E), the cage at rest is edited as a mesh (moves,
// topology edits) while the model stays at rest, checked live; leaving Edit binds the edited
// cage in the background with the pose and animation keys carried over. The same tools
// (select, drag, G/R/S, proportional, mirrored) work in Deform and Edit.
enum class CageMode { View, Deform, Edit };

// One step of the cage's undo history: the cage, and the animation and its time as they were
// (an edit at a key's time goes into the key; undoing it puts the key back too). In Deform mode
// `rest` is the bound rest cage then (undoing a topology edit or a rest edit binds it again);
// in Edit mode `cage` is the edited rest positions, `faces` and `map` the edited faces and the
// vertex map from the bound rest cage.
struct CageEdit {
  Points cage;
  CageAnimation animation;
  double time = 0.0;
  std::shared_ptr<const Mesh> rest;  // Deform mode
  Triangles faces;                   // Edit mode
  VertexMap map;                     // Edit mode
};

// Edit mode's working state: the bound rest cage as edited (positions in DeformState::cage).
struct RestEditing {
  Triangles faces;               // the edited cage's faces
  VertexMap map;                 // bound rest cage -> edited cage (composed over the edits)
  Points pose;                   // the posed cage at entry (leaving carries it through `map`)
  std::vector<CageEdit> deform_undo, deform_redo;  // Deform mode's history, back on leaving
  CageValidity validity;         // of the edited cage, kept current (validity_stale)
  bool validity_stale = true;
  Clock::time_point checked;     // the last check (during a drag, at most every 100 ms)
  std::shared_ptr<const ModelClearance> clearance;  // of s.model, built on the first entry
  std::string status;            // the last edit's outcome or refusal
};

struct DeformState {
  CageMode mode = CageMode::View;                // Tab: Deform, E: Edit
  std::shared_ptr<const Mesh> rest;              // the bound cage at rest (faces, rest positions)
  std::string source;                            // "generated" or the loaded cage file
  std::shared_ptr<const CageDeformer> deformer;  // null until bound
  LatestJob<std::shared_ptr<const CageDeformer>> bind_job;
  std::shared_ptr<const Mesh> binding;           // the cage being bound
  std::string binding_source;
  Coordinates coordinates = Coordinates::MeanValue;  // the kind the next binding uses (Deform panel)
  bool binding_keeps_edits = false;              // the binding under way keeps the edits: `rest` in the other
                                                 // kind, or (binding_pose given) an edited rest cage
  bool rest_edited = false;                      // the bound cage was edited (at rest or its topology)
  Points binding_pose;                           // with binding_keeps_edits: the pose once bound, or empty
  CageAnimation binding_animation;               //   and the animation for the new cage
  bool bind_failed = false;
  std::string warning;                           // the cage does not enclose the model, ...

  Points cage;                 // current cage positions (#cage x 3)
  CageFolds folds;             // where `cage` folds (self-intersections, turned faces), kept current
  Points exported_cage;        // the cage positions of the last export of the deformed model or
  std::string exported_to;     // cage, and its path (the discard prompt says they are kept)
  Eigen::MatrixXf applied;     // cage positions the model currently reflects (#cage x 3)
  Eigen::MatrixXf model;       // deformed model positions (#model x 3)
  std::vector<char> selected;  // per cage vertex
  std::vector<CageEdit> undo, redo;  // before each edit / after each undone one

  // Transform in progress (tool) or left-button gesture
  CageTool tool = CageTool::None;
  int axis = -1;                       // -1 free, 0..2 world X, Y, Z
  std::string typed;                   // a value typed during G/R/S (units, degrees, factor); "" none
  Points start;                        // cage positions when the transform or drag began
  glm::vec2 mouse_start{0.0f};         // window pixels
  glm::vec2 press{0.0f};               // where the left button went down
  glm::vec2 mouse{0.0f};               // the cursor, last frame
  CageGesture gesture = CageGesture::None;
  int press_vertex = -1;
  bool press_shift = false;
  float type_in[3] = {0, 0, 0};        // the typed-in position field
  Points type_in_before;               // cage when the field was activated

  // Tools' options (both modes): mirrored edits and proportional (soft) editing
  bool mirror = false;                 // repeat edits on the mirror partners
  int mirror_axis = 0;                 // 0..2: the plane normal to world X, Y or Z through the model box's centre;
                                       // 3: the model's own symmetry plane (symmetry_plane.hpp)
  std::shared_ptr<const SymmetryPlane> symmetry;  // of s.model, found when mirroring is first turned on
  std::vector<int> partners;           // per cage vertex, when a tool or drag began (mirror_partners), or -1
  bool proportional = false;           // O: unselected vertices near the selection follow, by falloff
  int falloff = 0;                     // Falloff (soft_selection.hpp): 0 smooth, 1 linear, 2 sharp
  double radius = 0.0;                 // model units; 0: a fifth of the model's size on first use
  double snap_clearance = 0.0;         // Shift+S: model units; 0: a hundredth of the model's size on first use
  RestEditing edit;                    // Edit mode

  // View
  bool ghost = false;       // the rest model, translucent
  bool influence = false;   // colour the model by the weight of the selected vertex
  ViewportInfo viewport;

  // Asked before generation changes throw the edits away (ImGui modal)
  std::function<void()> pending_discard;  // what to do when the user agrees
  bool ask_discard = false;
  CageParams params_committed;            // parameters of the cage being edited

  // Scene flags (the scene clears them)
  bool model_dirty = false;    // positions changed
  bool colors_dirty = false;   // influence colours
  DeformStats stats;
};

// The cage animation of deform mode (editor_animation.hpp): keys, the current time, playback.
struct AnimationState {
  CageAnimation animation;       // of the bound cage (reset when another cage is bound)
  CageAnimation saved;           // as last saved to or loaded from its .json (or started empty)
  double time = 0.0;             // seconds
  bool playing = false, loop = true;
  float fps = 24.0f;
  std::string file;              // base path of its files: .json, .glb, _frames/
  std::string status;            // the last save, load or export, or its error
  bool edit_pending = false;     // the user edited the cage (push_undo, undo, redo): on a key, it goes in
  Clock::time_point last_tick;   // playback: the previous frame
};

struct EditorState {
  // Model
  std::string model_path;
  std::shared_ptr<const Mesh> model;
  OrientedBox model_box;
  double model_extent = 1.0;  // longest box edge
  Clock::time_point opened_at;
  bool awaiting_first_cage = false;
  // Opening: the file is read in the background; the open model stays until the new one is in
  // (a file that cannot be read leaves it, with the error shown).
  struct LoadedModel {
    std::string path;
    std::shared_ptr<Mesh> mesh;
    OrientedBox box;
    std::string warning;  // what the reader found odd (data past the header's counts), or ""
    int64_t bytes = 0;    // the file's size and fnv1a64 hash (a project notices a changed model)
    std::string hash;
  };
  LatestJob<std::shared_ptr<const LoadedModel>> load_job;
  std::string loading_path;  // of the latest open request
  std::string model_warning;  // the reader's warning about the open model, shown under its name
  bool load_failed = false;  // the latest open ended in an error
  double open_voxel_size = 0.0;  // > 0: the next model opened generates at this size (--voxel-size)
  int64_t model_bytes = 0;       // of the open model's file, and its hash (LoadedModel)
  std::string model_hash;

  // Project (editor_project.hpp)
  std::string project_path;                         // the project saved or opened, "" none
  std::shared_ptr<const Project> saved_project;     // as saved or opened: what "unsaved" compares
  std::shared_ptr<const Project> opening_project;   // being opened: applied once its model and cage are in
  std::string opening_project_path;
  bool opening_restored = false;                    // the project opened is the crash autosave
  Clock::time_point last_autosave = Clock::now();
  bool autosaved_dirty = false;  // the unsaved changes are in the autosave (the first at once)

  // Generation
  CageParams params;
  std::shared_ptr<const CageResult> result;   // last successful generation
  CageParams result_params;      // the parameters `result` was made with (its voxel size chosen)
  CageParams requested_params;   // the parameters of the latest generation request
  std::shared_ptr<const Preview> preview;     // newer than result while dragging
  LatestJob<std::shared_ptr<const CageResult>> generation;
  LatestJob<std::shared_ptr<const Preview>> preview_job;
  std::string error;           // last error, shown in the window; "" none
  bool model_hidden_for_groups = false;  // groups_layer_changed hid the model layer
  std::string notice;          // last completed action ("exported PATH", "cancelled ..."), shown when no error
  bool generation_failed = false;  // the last generation ended in an error

  // View
  LayerToggles layers;
  SliceControl slice;
  render::OrbitCamera camera;
  float voxel_shrink = 0.9f;
  float cage_alpha = 0.28f;

  // Scene rebuild flags (the scene clears them)
  bool model_dirty = false, voxels_dirty = false, cage_dirty = false;

  DeformState deform;
  AnimationState anim;

  Stats stats;
  std::vector<std::string> recent;  // most recent first
  Preferences prefs;  // remembered (save_preferences after a change); camera.z_up follows prefs.z_up
  bool quit = false;
};

}  // namespace cagekit::editor
