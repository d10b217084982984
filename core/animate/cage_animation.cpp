#include "core/animate/cage_animation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/mesh/mesh_io.hpp"

namespace cagekit {
namespace {

constexpr double kSameTime = 1e-9;  // seconds: keys this close are at the same time

void check_pose(const Points& pose, int vertices, const std::string& what) {
  if (pose.rows() != vertices || pose.cols() != 3)
    throw Error(what + " has " + std::to_string(pose.rows()) + " vertices, the cage " + std::to_string(vertices));
  if (!pose.allFinite()) throw Error(what + " has a NaN or infinite position");
}

}  // namespace

const char* interpolation_name(Interpolation i) {
  return i == Interpolation::Smooth ? "smooth" : i == Interpolation::Constant ? "constant" : "linear";
}

Interpolation interpolation_from_name(const std::string& name) {
  for (Interpolation i : {Interpolation::Linear, Interpolation::Smooth, Interpolation::Constant})
    if (name == interpolation_name(i)) return i;
  throw Error("interpolation '" + name + "' is none of linear, smooth and constant");
}

Interpolation CageAnimation::segment_interpolation(int index) const {
  return keys_.at(size_t(index)).interpolation.value_or(interpolation);
}

void CageAnimation::set_key_interpolation(int index, std::optional<Interpolation> i) {
  if (index < 0 || index >= int(keys_.size())) throw Error("no key " + std::to_string(index));
  keys_[size_t(index)].interpolation = i;
}

bool CageAnimation::all_linear() const {
  for (size_t k = 0; k + 1 < keys_.size(); ++k)
    if (segment_interpolation(int(k)) != Interpolation::Linear) return false;
  return true;
}

int CageAnimation::key_at(double time) const {
  for (size_t k = 0; k < keys_.size(); ++k)
    if (std::abs(keys_[k].time - time) <= kSameTime) return int(k);
  return -1;
}

int CageAnimation::set_key(double time, const Points& pose) {
  if (!std::isfinite(time)) throw Error("a key's time must be a finite number of seconds");
  check_pose(pose, vertices_, "the key's pose");
  if (const int k = key_at(time); k >= 0) {
    keys_[size_t(k)].pose = pose;
    return k;
  }
  const auto at = std::find_if(keys_.begin(), keys_.end(), [&](const CageKey& key) { return key.time > time; });
  const int index = int(at - keys_.begin());
  keys_.insert(at, CageKey{time, pose, std::nullopt});
  return index;
}

bool CageAnimation::operator==(const CageAnimation& other) const {
  if (vertices_ != other.vertices_ || faces_ != other.faces_ || interpolation != other.interpolation ||
      keys_.size() != other.keys_.size())
    return false;
  for (size_t k = 0; k < keys_.size(); ++k) {
    const CageKey &a = keys_[k], &b = other.keys_[k];
    if (a.time != b.time || a.interpolation != b.interpolation || a.pose.rows() != b.pose.rows() || a.pose != b.pose)
      return false;
  }
  return true;
}

void CageAnimation::remove_key(int index) {
  if (index < 0 || index >= int(keys_.size())) throw Error("no key " + std::to_string(index));
  keys_.erase(keys_.begin() + index);
}

int CageAnimation::retime_key(int index, double time) {
  if (index < 0 || index >= int(keys_.size())) throw Error("no key " + std::to_string(index));
  if (!std::isfinite(time)) throw Error("a key's time must be a finite number of seconds");
  if (const int other = key_at(time); other >= 0 && other != index)
    throw Error("another key is already at " + std::to_string(time) + " s");
  const CageKey key = keys_[size_t(index)];
  keys_.erase(keys_.begin() + index);
  const int moved = set_key(time, key.pose);
  keys_[size_t(moved)].interpolation = key.interpolation;
  return moved;
}

Points CageAnimation::pose_at(double time) const {
  if (keys_.empty()) throw Error("the animation has no keys");
  if (keys_.size() == 1 || time <= keys_.front().time) return keys_.front().pose;
  if (time >= keys_.back().time) return keys_.back().pose;
  const size_t k = size_t(std::upper_bound(keys_.begin(), keys_.end(), time,
                                           [](double t, const CageKey& key) { return t < key.time; }) -
                          keys_.begin()) - 1;
  const CageKey &a = keys_[k], &b = keys_[k + 1];
  const double h = b.time - a.time, s = (time - a.time) / h;
  const Interpolation segment = segment_interpolation(int(k));
  if (segment == Interpolation::Constant) return a.pose;
  if (segment == Interpolation::Linear) return (1.0 - s) * a.pose + s * b.pose;
  // Hermite between a and b with Catmull-Rom tangents (per second).
  const auto tangent = [&](size_t i) -> Points {
    const size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, keys_.size() - 1);
    return (keys_[hi].pose - keys_[lo].pose) / (keys_[hi].time - keys_[lo].time);
  };
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return h00 * a.pose + (h10 * h) * tangent(k) + h01 * b.pose + (h11 * h) * tangent(k + 1);
}

std::string animation_to_json(const CageAnimation& a) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "{\"format\": \"cagekit-animation\", \"version\": 1,\n \"cage\": {\"vertices\": " << a.cage_vertices()
      << ", \"faces\": " << a.cage_faces() << "},\n \"interpolation\": \"" << interpolation_name(a.interpolation)
      << "\",\n \"keys\": [";
  for (size_t k = 0; k < a.keys().size(); ++k) {
    const CageKey& key = a.keys()[k];
    out << (k ? ",\n  " : "\n  ") << "{\"time\": " << key.time << ", \"positions\": [";
    for (Eigen::Index i = 0; i < key.pose.rows(); ++i)
      out << (i ? ", " : "") << "[" << key.pose(i, 0) << ", " << key.pose(i, 1) << ", " << key.pose(i, 2) << "]";
    out << "]";
    if (key.interpolation) out << ", \"interpolation\": \"" << interpolation_name(*key.interpolation) << "\"";
    out << "}";
  }
  out << "\n ]}\n";
  return out.str();
}

CageAnimation animation_from_json(const std::string& text, const std::string& shown, int want_vertices,
                                  int want_faces) {
  const auto bad = [&](const std::string& what) {
    return Error("cannot read the animation '" + shown + "': " + what);
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("it is not JSON (") + e.what() + ")");
  }
  try {
    if (!j.is_object() || j.value("format", std::string()) != "cagekit-animation")
      throw bad("it is not a cagekit animation (\"format\": \"cagekit-animation\" is missing)");
    if (j.value("version", 0) != 1) throw bad("version " + j.value("version", nlohmann::json()).dump() + " is not 1");
    const int nv = j.at("cage").at("vertices").get<int>(), nf = j.at("cage").at("faces").get<int>();
    if (nv < 4 || nf < 4) throw bad("its cage counts are not those of a closed cage");
    if ((want_vertices >= 0 && nv != want_vertices) || (want_faces >= 0 && nf != want_faces))
      throw bad("it animates a cage of " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces, this cage has " + std::to_string(want_vertices) + " and " + std::to_string(want_faces));
    CageAnimation a(nv, nf);
    const auto named = [&](const std::string& name) {
      try {
        return interpolation_from_name(name);
      } catch (const Error& e) {
        throw bad(e.what());
      }
    };
    a.interpolation = named(j.value("interpolation", std::string("linear")));
    double last = -INFINITY;
    const nlohmann::json& keys = j.at("keys");
    if (!keys.is_array()) throw bad("\"keys\" is not a list");
    for (size_t k = 0; k < keys.size(); ++k) {
      const double t = keys[k].at("time").get<double>();
      if (!std::isfinite(t) || !(t > last + kSameTime))
        throw bad("key " + std::to_string(k) + "'s time does not come after the one before");
      last = t;
      const nlohmann::json& pos = keys[k].at("positions");
      if (!pos.is_array() || pos.size() != size_t(nv))
        throw bad("key " + std::to_string(k) + " has " + std::to_string(pos.is_array() ? pos.size() : 0) +
                  " positions, the cage " + std::to_string(nv) + " vertices");
      Points pose(nv, 3);
      for (int i = 0; i < nv; ++i) {
        if (!pos[size_t(i)].is_array() || pos[size_t(i)].size() != 3)
          throw bad("key " + std::to_string(k) + ", vertex " + std::to_string(i) + " is not three numbers");
        for (int c = 0; c < 3; ++c) pose(i, c) = pos[size_t(i)][size_t(c)].get<double>();
      }
      if (!pose.allFinite()) throw bad("key " + std::to_string(k) + " has a NaN or infinite position");
      const int at = a.set_key(t, pose);
      if (keys[k].contains("interpolation")) a.set_key_interpolation(at, named(keys[k].at("interpolation").get<std::string>()));
    }
    return a;
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("a field is missing or of the wrong type (") + e.what() + ")");
  }
}

void save_animation(const CageAnimation& animation, const std::string& path) {
  write_file_atomically(path, animation_to_json(animation));
}

CageAnimation load_animation(const std::string& path, int cage_vertices, int cage_faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the animation '" + path + "': no such file or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return animation_from_json(text.str(), path, cage_vertices, cage_faces);
}

}  // namespace cagekit
