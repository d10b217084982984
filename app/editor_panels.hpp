// The ImGui panels and dialogs over the editor state: menu bar, side panel (layers, cage
// parameters, statistics), file browser, export and screenshot dialogs, shortcuts.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "app/editor_files.hpp"
#include "app/editor_state.hpp"

namespace cagekit::editor {

struct PanelsUi {
  // Dialog requests (set by keys or menus, opened by draw_panels).
  bool want_open = false, want_export = false, want_screenshot = false, want_shortcuts = false;
  bool want_save_project = false, want_save_project_as = false;  // Ctrl+S (as when there is none), Ctrl+Shift+S
  bool want_restore = false;                                      // at start: offer the crash autosave
  std::string restore_time;                                       // when it was written
  char project_path[1024] = {0};                                  // the Save project as dialog's path
  bool want_export_deformed = false, want_export_deformed_cage = false;  // export dialog, other targets
  bool want_load_cage = false, want_load_deformed = false;               // file browser, other purposes
  bool want_preferences = false;
  int navigation_choice = 0;             // the Preferences radio: 0 Blender, 1 classic
  // Where the test hook clicks: controls' centres by name (hook_item), once drawn (a menu item
  // once its menu was open).
  std::map<std::string, glm::vec2> hook_items;
  std::string finalist_lines[2];  // the Cage section's finalists as shown (the test hook)
  int browse_purpose = 0; // what the file browser is for: 0 open a model, 1 load a cage, 2 load a deformed cage
  int export_target = 0;  // 0 the generated cage, 1 the deformed model, 2 the deformed cage
  // File browser
  char open_path[1024] = "";
  std::string browse_dir;          // the folder listed; follows the folder part of open_path
  std::vector<DirEntry> listing;   // browse_dir's folders and mesh files, read when it changes
  std::string listing_dir;         // the folder `listing` was read from
  // Export
  char export_path[1024] = "";
  int export_format = 0;  // obj off ply stl
  std::string export_dir;  // the last export's folder: where the next one is suggested
  std::string dialog_error;         // a file dialog's own failure, shown in it
  std::string overwrite_confirmed;  // export: the existing file (path, newline, target) warned about
  bool refocus_path = false;        // a file dialog's path field takes the keyboard again
  // > 0: a path field was given the keyboard and is not active yet (ImGui activates it a frame
  // later): key and character input waits, at most this many more frames, so that a Ctrl+A or
  // text typed as the dialog opens goes to the field.
  int path_focus_frames = 0;
  // Screenshot
  char shot_path[1024] = "cagekit-screenshot.png";
  bool shot_with_panels = false;
  // Requests to the main loop
  std::string screenshot_request;
  bool screenshot_request_panels = false;
  // Layout, in window coordinates (for the viewport and the test hook)
  float panel_width = 370.0f;  // the user's (the splitter's), remembered in Preferences
  float splitter_x = 0.0f;      // the splitter's centre
  bool panel_hidden = false;  // N: the viewport takes the window
  float shown_panel_width() const { return panel_hidden ? 0.0f : panel_width; }
  float top = 0.0f;  // menu bar height
  float slider_x0 = 0, slider_x1 = 0, slider_y = 0;  // voxel-size slider
  float mu0_x = 0, mu0_y = 0;   // the mu0 field's centre
  unsigned type_into = 0;       // ImGuiID of a number field clicked last frame: it opens for typing
  double voxel_size_on_activation = 0.0;  // the slider's value when it was grabbed or typed into
  bool slider_seen = false;
  std::string dialog;  // the open dialog this frame: open, export, screenshot, shortcuts, discard; "" none
  int discard_opened_frame = -1;  // ImGui frame in which the discard dialog opened
};

void draw_panels(EditorState& s, PanelsUi& ui);

// Text of Help > Shortcuts, one "key: action" a line.
extern const char* kShortcutsText;

}  // namespace cagekit::editor
