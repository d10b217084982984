// The editor's project file (issue 25): one file holding what a session would lose. The model is
// referred to by path, with its size and a hash of its bytes so that a changed model is noticed.
//
// File (JSON, ".cagekit"):
//   {"format": "cagekit-project", "version": 1,
//    "model": {"path": P, "bytes": N, "fnv1a64": "hex"},
//    "settings": {"auto_size": b, "voxel_size": s, "mu0": a, "mu1": b, "delta_is_voxel": b,
//                 "delta": d, "union": "corefine" | "nef", "max_vertices": n, "drop_far_pieces": b, "symmetry": s},
//    "up": "y" | "z",
//    "cage": {"source": S, "vertices": [[x, y, z], ...], "faces": [[i, j, k], ...]} or null,
//    "coordinates": "mvc" | "green",
//    "pose": [[x, y, z], ...] (the cage's vertex count),
//    "animation": the animation file's object (cage_animation.hpp), "time": seconds,
//    "view": {"target": [x, y, z], "distance": d, "yaw": a, "pitch": b}}
// The model path is stored as given (absolute when the editor saves it).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/animate/cage_animation.hpp"
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct ProjectSettings {
  bool auto_size = true;
  double voxel_size = 0.0;
  double mu0 = 0.8, mu1 = 1.2;
  bool delta_is_voxel = true;
  double delta = 0.0;
  bool nef_union = false;
  int max_vertices = 0;
  bool drop_far_pieces = false;
  std::string symmetry = "off";  // GenerateOptions::symmetry: auto, off, x, y, z
  bool operator==(const ProjectSettings& o) const;
};

struct ProjectView {
  Vec3 target = Vec3::Zero();
  double distance = 1.0, yaw = 0.0, pitch = 0.0;
};

struct Project {
  std::string model_path;
  int64_t model_bytes = 0;
  std::string model_hash;  // fnv1a64 of the model file's bytes, 16 hex digits
  ProjectSettings settings;
  bool z_up = false;
  std::optional<Mesh> cage;  // the rest cage with its edits; none before a cage was made
  std::string cage_source = "generated";
  bool green = false;        // Green coordinates, else mean value
  Points pose;               // the posed cage (the cage's vertex count), or empty
  CageAnimation animation;
  double time = 0.0;         // the animation's time (the pose is the cage then)
  ProjectView view;
};

// 16 hex digits of the 64-bit FNV-1a hash of the file's bytes, and its size; Error when it
// cannot be read.
std::string file_fingerprint(const std::string& path, int64_t* bytes);

std::string project_to_json(const Project& p);
// Error (saying what is wrong, naming `shown`) for broken JSON, another format or version, a
// cage that is not a triangle mesh with valid indices, a pose or animation of another vertex
// count, non-finite numbers.
Project project_from_json(const std::string& text, const std::string& shown);
void save_project(const Project& p, const std::string& path);  // written atomically
Project load_project(const std::string& path);

// What the project's model file says now: "" when its size and hash are as saved, else what
// changed ("the model 'cow.off' changed since the project was saved (183012 bytes, were
// 182974): ...", or that it is missing).
std::string model_change(const Project& p);

// The same state, the view aside, and the time and pose too when both poses are what the keys give
// at the time (scrubbing is no change to save): what "unsaved changes" compares.
bool same_document(const Project& a, const Project& b);

}  // namespace cagekit
