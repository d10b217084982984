// Files for the editor: the default model, recent files, directory listings for the browser.
#pragma once
#include <string>
#include <vector>

namespace cagekit::editor {

// The default model: <exe dir>/../../assets/creature.off, else the source tree's
// assets/creature.off, else a model of the unpacked CGAL data in the build tree; "" if none exists.
std::string default_model_path();

// ~/.config/cagekit/recent.txt ($XDG_CONFIG_HOME respected), one path a line, newest first.
std::vector<std::string> load_recent_files();
void save_recent_files(const std::vector<std::string>& recent);
// Moves `path` (made absolute) to the front, keeps at most 10 entries.
void remember_recent(std::vector<std::string>& recent, const std::string& path);

// ~/.config/cagekit/up-axis.txt: "z" when models are Z-up (the editor's View > Z up), else Y-up.
bool load_z_up();
void save_z_up(bool z_up);

struct DirEntry {
  std::string name;
  bool is_dir = false;
};
// Folders and OBJ/OFF/PLY/STL files of `dir`, folders first, sorted by name; empty on error.
std::vector<DirEntry> list_mesh_dir(const std::string& dir);

std::string absolute_path(const std::string& path);
std::string parent_dir(const std::string& path);
std::string file_name(const std::string& path);
// `path` with its extension replaced by `ext` (with dot).
std::string replace_extension(const std::string& path, const std::string& ext);
std::string lower_extension(const std::string& path);  // ".obj", "" when none

}  // namespace cagekit::editor
