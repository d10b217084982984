#include "core/project/project_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh/mesh_io.hpp"

namespace cagekit {
namespace {

using nlohmann::json;

json points_json(const Points& p) {
  json a = json::array();
  for (Eigen::Index i = 0; i < p.rows(); ++i) a.push_back({p(i, 0), p(i, 1), p(i, 2)});
  return a;
}

Points points_from(const json& a, const std::string& what, const std::function<Error(const std::string&)>& bad) {
  if (!a.is_array()) throw bad(what + " is not a list of points");
  Points p(Eigen::Index(a.size()), 3);
  for (size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_array() || a[i].size() != 3) throw bad(what + " " + std::to_string(i) + " is not three numbers");
    for (int k = 0; k < 3; ++k) p(Eigen::Index(i), k) = a[i][size_t(k)].get<double>();
  }
  if (!p.allFinite()) throw bad(what + " has a NaN or infinite coordinate");
  return p;
}

}  // namespace

bool ProjectSettings::operator==(const ProjectSettings& o) const {
  return auto_size == o.auto_size && voxel_size == o.voxel_size && mu0 == o.mu0 && mu1 == o.mu1 &&
         delta_is_voxel == o.delta_is_voxel && delta == o.delta && nef_union == o.nef_union &&
         max_vertices == o.max_vertices && drop_far_pieces == o.drop_far_pieces && symmetry == o.symmetry;
}

std::string file_fingerprint(const std::string& path, int64_t* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "': no such file or unreadable");
  uint64_t h = 1469598103934665603ull;
  int64_t n = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) h = (h ^ uint8_t(buf[i])) * 1099511628211ull;
    n += in.gcount();
  }
  if (bytes) *bytes = n;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string project_to_json(const Project& p) {
  json j;
  j["format"] = "cagekit-project";
  j["version"] = 1;
  j["model"] = {{"path", p.model_path}, {"bytes", p.model_bytes}, {"fnv1a64", p.model_hash}};
  const ProjectSettings& s = p.settings;
  j["settings"] = {{"auto_size", s.auto_size}, {"voxel_size", s.voxel_size}, {"mu0", s.mu0}, {"mu1", s.mu1},
                   {"delta_is_voxel", s.delta_is_voxel}, {"delta", s.delta},
                   {"union", s.nef_union ? "nef" : "corefine"}, {"max_vertices", s.max_vertices},
                   {"drop_far_pieces", s.drop_far_pieces},
                   {"symmetry", s.symmetry}};
  j["up"] = p.z_up ? "z" : "y";
  if (p.cage) {
    json faces = json::array();
    for (Eigen::Index f = 0; f < p.cage->F.rows(); ++f) faces.push_back({p.cage->F(f, 0), p.cage->F(f, 1), p.cage->F(f, 2)});
    j["cage"] = {{"source", p.cage_source}, {"vertices", points_json(p.cage->V)}, {"faces", faces}};
  } else {
    j["cage"] = nullptr;
  }
  j["coordinates"] = p.green ? "green" : "mvc";
  j["pose"] = points_json(p.pose);
  j["animation"] = p.animation.cage_vertices() >= 4 ? json::parse(animation_to_json(p.animation)) : json(nullptr);
  j["time"] = p.time;
  j["view"] = {{"target", {p.view.target.x(), p.view.target.y(), p.view.target.z()}},
               {"distance", p.view.distance}, {"yaw", p.view.yaw}, {"pitch", p.view.pitch}};
  // 17 digits: doubles come back as they were.
  std::ostringstream out;
  out << j.dump(1) << "\n";
  return out.str();
}

Project project_from_json(const std::string& text, const std::string& shown) {
  const std::function<Error(const std::string&)> bad = [&](const std::string& what) {
    return Error("cannot read the project '" + shown + "': " + what);
  };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw bad(std::string("it is not JSON (") + e.what() + ")");
  }
  Project p;
  try {
    if (!j.is_object() || j.value("format", std::string()) != "cagekit-project")
      throw bad("it is not a cagekit project (\"format\": \"cagekit-project\" is missing)");
    if (j.value("version", 0) != 1) throw bad("version " + j.value("version", json()).dump() + " is not 1");
    p.model_path = j.at("model").at("path").get<std::string>();
    p.model_bytes = j.at("model").at("bytes").get<int64_t>();
    p.model_hash = j.at("model").at("fnv1a64").get<std::string>();
    const json& s = j.at("settings");
    p.settings.auto_size = s.at("auto_size").get<bool>();
    p.settings.voxel_size = s.at("voxel_size").get<double>();
    p.settings.mu0 = s.at("mu0").get<double>();
    p.settings.mu1 = s.at("mu1").get<double>();
    p.settings.delta_is_voxel = s.at("delta_is_voxel").get<bool>();
    p.settings.delta = s.at("delta").get<double>();
    p.settings.nef_union = s.at("union").get<std::string>() == "nef";
    p.settings.max_vertices = s.at("max_vertices").get<int>();
    p.settings.drop_far_pieces = s.value("drop_far_pieces", false);
    p.settings.symmetry = s.value("symmetry", std::string("off"));
    if (p.settings.symmetry != "auto" && p.settings.symmetry != "off" && p.settings.symmetry != "x" &&
        p.settings.symmetry != "y" && p.settings.symmetry != "z")
      throw bad("its symmetry setting '" + p.settings.symmetry + "' is none of auto, off, x, y, z");
    if (!(p.settings.mu0 > 0.0 && p.settings.mu1 >= p.settings.mu0 && std::isfinite(p.settings.mu1)) ||
        !std::isfinite(p.settings.voxel_size) || p.settings.voxel_size < 0.0 || p.settings.max_vertices < 0)
      throw bad("its settings are out of range");
    p.z_up = j.value("up", std::string("y")) == "z";
    const json& c = j.at("cage");
    if (!c.is_null()) {
      Mesh cage;
      cage.V = points_from(c.at("vertices"), "cage vertex", bad);
      const json& faces = c.at("faces");
      if (!faces.is_array() || faces.size() < 4) throw bad("its cage has fewer than four faces");
      cage.F.resize(Eigen::Index(faces.size()), 3);
      for (size_t f = 0; f < faces.size(); ++f) {
        if (!faces[f].is_array() || faces[f].size() != 3) throw bad("cage face " + std::to_string(f) + " is not a triangle");
        for (int k = 0; k < 3; ++k) {
          const int v = faces[f][size_t(k)].get<int>();
          if (v < 0 || v >= cage.V.rows()) throw bad("cage face " + std::to_string(f) + " names a vertex that does not exist");
          cage.F(Eigen::Index(f), k) = v;
        }
      }
      p.cage = std::move(cage);
      p.cage_source = c.value("source", std::string("generated"));
    }
    p.green = j.value("coordinates", std::string("mvc")) == "green";
    p.pose = points_from(j.at("pose"), "pose vertex", bad);
    const int nv = p.cage ? int(p.cage->V.rows()) : 0;
    if (p.pose.rows() != 0 && p.pose.rows() != nv)
      throw bad("its pose has " + std::to_string(p.pose.rows()) + " vertices, its cage " + std::to_string(nv));
    if (!j.at("animation").is_null()) {
      if (!p.cage) throw bad("it has an animation but no cage");
      p.animation = animation_from_json(j.at("animation").dump(), shown, nv, int(p.cage->F.rows()));
    } else if (p.cage) {
      p.animation = CageAnimation(nv, int(p.cage->F.rows()));
    }
    p.time = j.value("time", 0.0);
    if (!std::isfinite(p.time) || p.time < 0.0) throw bad("its time is not a finite number of seconds");
    const json& v = j.at("view");
    p.view.target = Vec3(v.at("target")[0].get<double>(), v.at("target")[1].get<double>(), v.at("target")[2].get<double>());
    p.view.distance = v.at("distance").get<double>();
    p.view.yaw = v.at("yaw").get<double>();
    p.view.pitch = v.at("pitch").get<double>();
    if (!p.view.target.allFinite() || !(p.view.distance > 0.0) || !std::isfinite(p.view.yaw + p.view.pitch))
      throw bad("its view is not finite");
  } catch (const json::exception& e) {
    throw bad(std::string("a field is missing or of the wrong type (") + e.what() + ")");
  }
  return p;
}

void save_project(const Project& p, const std::string& path) { write_file_atomically(path, project_to_json(p)); }

Project load_project(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the project '" + path + "': no such file or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return project_from_json(text.str(), path);
}

std::string model_change(const Project& p) {
  const std::string name = std::filesystem::path(p.model_path).filename().string();
  int64_t bytes = 0;
  std::string hash;
  try {
    hash = file_fingerprint(p.model_path, &bytes);
  } catch (const Error&) {
    return "the project's model '" + p.model_path + "' is missing or unreadable";
  }
  if (bytes == p.model_bytes && hash == p.model_hash) return "";
  char text[512];
  if (bytes == p.model_bytes)
    std::snprintf(text, sizeof text,
                  "the model '%s' changed since the project was saved (the same %lld bytes, other contents): the "
                  "cage was made for the file as it was", name.c_str(), static_cast<long long>(bytes));
  else
    std::snprintf(text, sizeof text,
                  "the model '%s' changed since the project was saved (%lld bytes, were %lld): the cage was made "
                  "for the file as it was", name.c_str(), static_cast<long long>(bytes),
                  static_cast<long long>(p.model_bytes));
  return text;
}

bool same_document(const Project& a, const Project& b) {
  auto same_points = [](const Points& x, const Points& y) { return x.rows() == y.rows() && x == y; };
  // A pose the keys give at the time is no work of its own: scrubbing changes nothing to save.
  auto from_keys = [&](const Project& p) {
    return !p.animation.empty() && p.animation.cage_vertices() == p.pose.rows() &&
           same_points(p.pose, p.animation.pose_at(p.time));
  };
  const bool pose_matters = !(from_keys(a) && from_keys(b));
  if (a.model_path != b.model_path || !(a.settings == b.settings) || a.z_up != b.z_up || a.green != b.green ||
      a.cage_source != b.cage_source || a.cage.has_value() != b.cage.has_value() || a.animation != b.animation ||
      (pose_matters && (!same_points(a.pose, b.pose) || a.time != b.time)))
    return false;
  return !a.cage || (same_points(a.cage->V, b.cage->V) && a.cage->F.rows() == b.cage->F.rows() && a.cage->F == b.cage->F);
}

}  // namespace cagekit
