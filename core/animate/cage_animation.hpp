// Keyframed cage poses (issue 17): keys of cage vertex positions at times in seconds, played by
// linear or smooth (Catmull-Rom) interpolation, and the animation file.
//
// File (JSON, ".json"):
//   {"format": "cagekit-animation", "version": 1,
//    "cage": {"vertices": N, "faces": M},
//    "interpolation": "linear" | "smooth" | "constant",
//    "keys": [{"time": T, "positions": [[x, y, z], ... N of them]
//              [, "interpolation": "linear" | "smooth" | "constant"]}, ...]}
// A key's own interpolation is that of the segment after it; without one it takes the file's.
// Times strictly increase; positions are finite. The cage counts say which cage the poses move.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// Between two keys: blended linearly, smoothly (Catmull-Rom), or held at the first (constant).
enum class Interpolation { Linear, Smooth, Constant };
const char* interpolation_name(Interpolation i);  // "linear", "smooth" or "constant"
// Error for another name.
Interpolation interpolation_from_name(const std::string& name);

struct CageKey {
  double time = 0.0;  // seconds
  Points pose;        // the cage's vertex positions at that time
  std::optional<Interpolation> interpolation;  // of the segment after it; none: the animation's
};

class CageAnimation {
 public:
  CageAnimation() = default;
  CageAnimation(int cage_vertices, int cage_faces) : vertices_(cage_vertices), faces_(cage_faces) {}

  int cage_vertices() const { return vertices_; }
  int cage_faces() const { return faces_; }
  Interpolation interpolation = Interpolation::Linear;  // of every segment whose key has none of its own
  // The interpolation of the segment from key `index` to the next.
  Interpolation segment_interpolation(int index) const;
  // Key `index`'s own interpolation (none: the animation's). Error for no such key.
  void set_key_interpolation(int index, std::optional<Interpolation> interpolation);
  bool all_linear() const;  // every segment linear: a linear blend of the keys plays it
  const std::vector<CageKey>& keys() const { return keys_; }
  bool empty() const { return keys_.empty(); }
  double start() const { return keys_.empty() ? 0.0 : keys_.front().time; }
  double end() const { return keys_.empty() ? 0.0 : keys_.back().time; }

  // Adds a key at `time`, or replaces the pose of the key already there (within 1e-9 s; its
  // interpolation stays). Returns
  // its index. Error for a pose with another vertex count, a non-finite time or position.
  int set_key(double time, const Points& pose);
  void remove_key(int index);
  // Moves key `index` to `time`; Error (nothing changed) when another key is there.
  int retime_key(int index, double time);
  // The key at `time` (within 1e-9 s), or -1.
  int key_at(double time) const;

  // Cage positions at `time`: the first key's before it, the last's after it. Linear: the two
  // keys around it blended. Smooth: Catmull-Rom through the keys (tangents from the neighbours'
  // finite differences over time; the ends' from their one neighbour), the keys themselves hit
  // exactly. Error when there are no keys.
  Points pose_at(double time) const;

  // Same cage counts, interpolation and keys (times and poses bit for bit): what tells whether
  // the animation changed since it was saved.
  bool operator==(const CageAnimation& other) const;
  bool operator!=(const CageAnimation& other) const { return !(*this == other); }

 private:
  int vertices_ = 0, faces_ = 0;
  std::vector<CageKey> keys_;  // strictly increasing times
};

std::string animation_to_json(const CageAnimation& animation);
// Parses an animation file's text; `shown` names it in messages. Error (saying what is wrong)
// for broken JSON, another format or version, counts other than the cage's (when given, >= 0),
// times that do not strictly increase, a key with another vertex count or non-finite numbers.
CageAnimation animation_from_json(const std::string& text, const std::string& shown, int cage_vertices = -1,
                                  int cage_faces = -1);
void save_animation(const CageAnimation& animation, const std::string& path);  // written atomically
CageAnimation load_animation(const std::string& path, int cage_vertices = -1, int cage_faces = -1);

}  // namespace cagekit
