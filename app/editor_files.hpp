// Files for the editor: the default model, recent files, directory listings for the browser.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cagekit::editor {

// The editor's config folder: $XDG_CONFIG_HOME/cagekit, else ~/.config/cagekit ("" without either).
std::filesystem::path config_dir();

// The default model: <exe dir>/../../assets/creature.off, else the source tree's
// assets/creature.off, else a model of the unpacked CGAL data in the build tree; "" if none exists.
std::string default_model_path();

// ~/.config/cagekit/recent.txt ($XDG_CONFIG_HOME respected), one path a line, newest first.
std::vector<std::string> load_recent_files();
void save_recent_files(const std::vector<std::string>& recent);
// Moves `path` (made absolute) to the front, keeps at most 10 entries.
void remember_recent(std::vector<std::string>& recent, const std::string& path);

// The editor's remembered choices (Edit > Preferences, View > Z up, the side panel's width), in
// ~/.config/cagekit/preferences.txt as "key value" lines: "navigation blender|classic",
// "up y|z", "panel_width PIXELS". A missing file, key or bad value gives the default.
constexpr float kMinPanelWidth = 240.0f;
struct Preferences {
  bool classic_navigation = false;  // left drag orbits (Alt+left in deform mode); else Blender's
  bool z_up = false;                // models are Z-up
  float panel_width = 370.0f;       // the side panel, in window pixels
};
Preferences load_preferences();
// The up axis chosen for a model (View > Z up, the Preferences), remembered per model in
// ~/.config/cagekit/up_axes.txt: a horse opens lying on its side no more once set, and the next
// Y-up model does not lie down for it. None: the model was never set (the preference applies).
std::optional<bool> remembered_z_up(const std::string& model_path);
void remember_z_up(const std::string& model_path, bool z_up);
void save_preferences(const Preferences& p);  // silently kept in memory only on a read-only home

struct DirEntry {
  std::string name;
  bool is_dir = false;
};
// Folders, OBJ/OFF/PLY/STL files and projects (.cagekit) of `dir`, folders first, sorted by name; empty on error.
std::vector<DirEntry> list_mesh_dir(const std::string& dir);

std::string absolute_path(const std::string& path);
std::string parent_dir(const std::string& path);
std::string file_name(const std::string& path);
// `message` with its first '`path`' (a loader's quoted path) replaced by `instead`: the panel is narrow.
std::string without_path(std::string message, const std::string& path, const std::string& instead);
// `path` with its extension replaced by `ext` (with dot).
std::string replace_extension(const std::string& path, const std::string& ext);
std::string lower_extension(const std::string& path);  // ".obj", "" when none

}  // namespace cagekit::editor
