// The one editor state that the panels, the input handling and the scene read and write.
// UI thread only; background jobs hand results over through LatestJob::poll.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/editor_jobs.hpp"
#include "core/generate_cage.hpp"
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
};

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
  Clock::time_point preview_requested;
  double preview_compute_ms = 0;  // compute_voxel_layers alone
};

struct EditorState {
  // Model
  std::string model_path;
  std::shared_ptr<const Mesh> model;
  OrientedBox model_box;
  double model_extent = 1.0;  // longest box edge
  Clock::time_point opened_at;
  bool awaiting_first_cage = false;

  // Generation
  CageParams params;
  std::shared_ptr<const CageResult> result;   // last successful generation
  std::shared_ptr<const Preview> preview;     // newer than result while dragging
  LatestJob<std::shared_ptr<const CageResult>> generation;
  LatestJob<std::shared_ptr<const Preview>> preview_job;
  std::string error;           // last error, shown in the window; "" none
  bool generation_failed = false;  // the last generation ended in an error

  // View
  LayerToggles layers;
  SliceControl slice;
  render::OrbitCamera camera;
  float voxel_shrink = 0.9f;
  float cage_alpha = 0.28f;

  // Scene rebuild flags (the scene clears them)
  bool model_dirty = false, voxels_dirty = false, cage_dirty = false;

  Stats stats;
  std::vector<std::string> recent;  // most recent first
  bool quit = false;
};

}  // namespace cagekit::editor
