#include "app/editor_files.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/mesh/mesh_io.hpp"

namespace fs = std::filesystem;

namespace cagekit::editor {
namespace {

std::string exe_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  return fs::path(buf).parent_path().string();
}

}  // namespace

fs::path config_dir() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "cagekit";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "cagekit";
  return {};
}

std::string default_model_path() {
  std::vector<fs::path> candidates;
  const std::string exe = exe_dir();
  if (!exe.empty()) candidates.push_back(fs::path(exe) / ".." / ".." / "assets" / "creature.off");
#ifdef CAGEKIT_SOURCE_DIR
  candidates.push_back(fs::path(CAGEKIT_SOURCE_DIR) / "assets" / "creature.off");
#endif
#ifdef CAGEKIT_DATA_DIR
  candidates.push_back(fs::path(CAGEKIT_DATA_DIR) / "armadillo.off");
#endif
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return fs::weakly_canonical(c, ec).string();
  }
  return "";
}

std::vector<std::string> load_recent_files() {
  std::vector<std::string> out;
  const fs::path dir = config_dir();
  if (dir.empty()) return out;
  std::ifstream in(dir / "recent.txt");
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && out.size() < 10) out.push_back(line);
  return out;
}

void save_recent_files(const std::vector<std::string>& recent) {
  const fs::path dir = config_dir();
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string text;
  for (const auto& r : recent) text += r + "\n";
  try {
    write_file_atomically((dir / "recent.txt").string(), text);
  } catch (const std::exception&) {
    // Remembering recent files is a convenience; a read-only home must not stop the editor.
  }
}

namespace {
// up_axes.txt: "y PATH" or "z PATH" lines, one per model whose up axis was chosen.
std::vector<std::pair<char, std::string>> load_up_axes() {
  std::vector<std::pair<char, std::string>> out;
  const fs::path dir = config_dir();
  if (dir.empty()) return out;
  std::ifstream in(dir / "up_axes.txt");
  std::string line;
  while (std::getline(in, line))
    if (line.size() > 2 && (line[0] == 'y' || line[0] == 'z') && line[1] == ' ') out.emplace_back(line[0], line.substr(2));
  return out;
}
}  // namespace

std::optional<bool> remembered_z_up(const std::string& model_path) {
  const std::string path = absolute_path(model_path);
  for (const auto& [axis, p] : load_up_axes())
    if (p == path) return axis == 'z';
  return std::nullopt;
}

void remember_z_up(const std::string& model_path, bool z_up) {
  const fs::path dir = config_dir();
  if (dir.empty() || model_path.empty()) return;
  const std::string path = absolute_path(model_path);
  std::string text = std::string(z_up ? "z " : "y ") + path + "\n";
  int kept = 0;
  for (const auto& [axis, p] : load_up_axes())
    if (p != path && ++kept < 200) text += std::string(1, axis) + " " + p + "\n";  // the newest 200
  std::error_code ec;
  fs::create_directories(dir, ec);
  try {
    write_file_atomically((dir / "up_axes.txt").string(), text);
  } catch (const std::exception&) {  // a convenience: a read-only home must not stop the editor
  }
}

Preferences load_preferences() {
  Preferences p;
  const fs::path dir = config_dir();
  if (dir.empty()) return p;
  std::ifstream in(dir / "preferences.txt");
  std::string key, value;
  while (in >> key >> value) {
    if (key == "navigation") p.classic_navigation = value == "classic";
    else if (key == "up") p.z_up = value == "z";
    else if (key == "panel_width") p.panel_width = std::clamp(std::strtof(value.c_str(), nullptr), 0.0f, 4000.0f);
  }
  if (!(p.panel_width >= kMinPanelWidth)) p.panel_width = Preferences().panel_width;
  return p;
}

void save_preferences(const Preferences& p) {
  const fs::path dir = config_dir();
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string text = std::string("navigation ") + (p.classic_navigation ? "classic" : "blender") + "\nup " +
                           (p.z_up ? "z" : "y") + "\npanel_width " + std::to_string(int(p.panel_width)) + "\n";
  try {
    write_file_atomically((dir / "preferences.txt").string(), text);
  } catch (const std::exception&) {
    // A preference; a read-only home must not stop the editor.
  }
}

void remember_recent(std::vector<std::string>& recent, const std::string& path) {
  const std::string abs = absolute_path(path);
  recent.erase(std::remove(recent.begin(), recent.end(), abs), recent.end());
  recent.insert(recent.begin(), abs);
  if (recent.size() > 10) recent.resize(10);
}

std::vector<DirEntry> list_mesh_dir(const std::string& dir) {
  std::vector<DirEntry> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    if (it->is_directory(ec2)) out.push_back({name, true});
    else if (is_supported_mesh_extension(name) || fs::path(name).extension() == ".cagekit") out.push_back({name, false});
  }
  std::sort(out.begin(), out.end(), [](const DirEntry& a, const DirEntry& b) {
    if (a.is_dir != b.is_dir) return a.is_dir;
    return a.name < b.name;
  });
  return out;
}

std::string absolute_path(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return path;
  return p.lexically_normal().string();
}

std::string parent_dir(const std::string& path) {
  const fs::path p = fs::path(absolute_path(path)).parent_path();
  return p.string();
}

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

std::string without_path(std::string message, const std::string& path, const std::string& instead) {
  const std::string quoted = "'" + path + "'";
  if (const size_t at = message.find(quoted); at != std::string::npos) message.replace(at, quoted.size(), instead);
  return message;
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  return fs::path(path).replace_extension(ext).string();
}

std::string lower_extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

}  // namespace cagekit::editor
