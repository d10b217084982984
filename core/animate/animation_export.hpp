// Exports of a cage animation played on a bound model: glTF 2.0 binary (morph targets and one
// animation of their weights, written with tinygltf) and an OBJ per frame.
#pragma once
#include <string>
#include <vector>

#include "core/animate/cage_animation.hpp"
#include "core/deform/cage_deformer.hpp"

namespace cagekit {

struct AnimationExport {
  int frames = 0;           // OBJ: files written; glb: times in the animation's sampler
  int morph_targets = 0;    // glb
  bool exact = false;       // glb: one target per key, linear playback of MVC is the deformation
  double max_error = 0.0;   // glb: largest distance between playback and deformation halfway
                            // between samples, over the model's bounding-box diagonal
  int64_t bytes = 0;        // written, in all
};

// The frame times at `fps` from the first key's time to the last's, both included: when the
// span is not a whole number of frames, the last frame is at the last key, closer to the one
// before it.
std::vector<double> frame_times(const CageAnimation& animation, double fps);
// How many times frame_times gives, without making them (0 without keys or fps).
int64_t frame_count(const CageAnimation& animation, double fps);

// At most this many frames (69 minutes at 24 fps) in an export.
constexpr int64_t kMaxExportFrames = 100000;
// Checks, before any work, that an export of `animation` on a model of `model_vertices` vertices
// and `model_faces` faces fits: at most kMaxExportFrames frames; a .glb (`glb`, exact when `exact`:
// one target per key) of at most 2 GiB; OBJ frames (into `folder`) within the free space of its
// disk. Error saying how many frames and bytes it would take and what to change otherwise.
void check_export_size(const CageAnimation& animation, double fps, int64_t model_vertices, int64_t model_faces,
                       bool glb, bool exact, const std::string& folder = ".");

// `model` bound to the animation's cage by `deformer`. Mean value coordinates with every segment
// linear: one morph target per key (the deformation is linear in the cage, so glTF's
// linear blend of the weights is exact); otherwise (smooth or constant segments, or Green
// coordinates) one target per
// frame at `fps`, baked, and max_error says how far playback strays between frames. The file
// is written atomically. Error for an animation without keys or a model without faces.
AnimationExport export_glb(const Mesh& model, const CageDeformer& deformer, const CageAnimation& animation,
                           double fps, const std::string& path);

// FOLDER/frame_0000.obj, frame_0001.obj, ... (and, with `cage_frames`, cage_0000.obj, ...) at
// `fps`; the folder is made if missing.
AnimationExport export_obj_frames(const Mesh& model, const CageDeformer& deformer, const CageAnimation& animation,
                                  double fps, const std::string& folder, bool cage_frames = false);

}  // namespace cagekit
