#include "app/editor_panels.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <strings.h>
#include <unistd.h>

#include "app/editor_actions.hpp"
#include "app/editor_deform.hpp"
#include "app/editor_edit.hpp"
#include "app/editor_project.hpp"
#include "app/editor_files.hpp"
#include "app/editor_animation.hpp"
#include "app/editor_scene.hpp"
#include "core/mesh/mesh_io.hpp"
#include "render/layer_data.hpp"

namespace cagekit::editor {

const char* kShortcutsText =
    "Ctrl+O: open a mesh (OBJ, OFF, PLY, STL) or a project (.cagekit)    Ctrl+S / Ctrl+Shift+S: save the project / as\n"
    "Ctrl+E: export the cage\n"
    "F12: save a screenshot of the viewport\n"
    "Ctrl+Q: quit\n"
    "Esc: cancel reading a model, the running generation or bind\n"
    "F: frame the model    N: hide / show the side panel    View > Z up: for Z-up models (remembered)\n"
    "1 / 3 / 7: front / side / top view (Ctrl: back / other side / bottom)\n"
    "Camera, the same in every mode (Edit > Preferences > Navigation, remembered):\n"
    "  Blender (default): middle drag orbit    Shift+middle: pan    Ctrl+middle or wheel: zoom\n"
    "  Classic: left drag orbit (deform mode: Alt+left)    Shift+left or middle: pan    Wheel: zoom\n"
    "  Both: Alt+left drag orbit    Alt+Shift+left drag: pan (a mouse without a middle button)\n"
    "Drag the side panel's right edge to resize it (remembered)\n"
    "Layers, in both modes: Alt+M model    Alt+W wireframe    Alt+V voxels    Alt+G inner groups\n"
    "  Alt+B dilated groups    Alt+N narrow parts    Alt+O OBBs    Alt+I initial cage    Alt+C cage\n"
    "Alt+X: slice axis (off, i, j, k)    [ / ]: lower / raise the slice's upper bound\n"
    "Alt+A: auto voxel size\n"
    "\n"
    "Deformation (the model is bound to the cage after each generation or File > Load cage):\n"
    "Tab: deform mode on / off\n"
    "Ctrl+L: load a cage and bind it    Ctrl+Shift+L: load a deformed cage and apply it\n"
    "Ctrl+Shift+E: export the deformed model    Ctrl+Alt+E: export the deformed cage\n"
    "Ctrl+Z: undo a cage edit    Ctrl+Shift+Z or Ctrl+Y: redo    Ctrl+R: reset to the rest cage\n"
    "In deform mode:\n"
    "  Click: select a cage vertex    Shift+click: add / remove    Drag on empty space: box select\n"
    "  Drag a vertex: move the selection in the view plane    A: select all (again: none)\n"
    "  G / R / S: grab / rotate / scale the selection    X / Y / Z: lock to that axis (again: free)\n"
    "  Then type a value: G X 10 moves 10 along X, R Z 90 turns 90 degrees, S 0.5 halves\n"
    "  (- flips the sign, Backspace edits; G without an axis moves along X)\n"
    "  Hold Ctrl to snap (grid step, 5 degrees, 0.1 scale), Shift for a tenth of the motion\n"
    "  Enter or left click: confirm    Esc or right click: cancel\n"
    "  H: rest model ghost    I: colour the model by the selected vertex's influence\n"
    "E: Edit mode, the cage at rest as a mesh (the model stays at rest; leaving binds the edited cage)\n"
    "In Edit and deform mode:\n"
    "  W: split the selected edge (2 vertices) or subdivide the face (3)    M: collapse the edge\n"
    "  X or Delete: delete the selected vertices    T: flip the edge    Shift+S: snap to the model\n"
    "  Shift+M: mirror edits    O: proportional editing (wheel in G/R/S: radius)    = / - / L: grow / shrink / linked\n"
    "Animation (deform mode; the Animation panel):\n"
    "  K: insert a key of the cage at the time (Blender's I is the weights view here)    Shift+K: delete it\n"
    "  Space: play / pause    Left / Right: one frame    Up / Down: next / previous key\n"
    "  An edit while the time sits on a key goes into that key (undoable)\n";

namespace {

const char* kFormats[] = {"OBJ", "OFF", "PLY", "STL"};
const char* kFormatExt[] = {".obj", ".off", ".ply", ".stl"};
const char* kExportSuffix[] = {"_cage", "_deformed", "_deformed_cage"};  // per export target

// Marks on the top and bottom edges of the last item's slider frame (`width` wide) where its grab
// is, at `t` in [0, 1] of its range (ImGui's own grab placement: 2 px padding, GrabMinSize wide).
void slider_edge_marks(double t, float width, bool active) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const float grab = style.GrabMinSize, usable = width - 4.0f - grab;
  const float x0 = a.x + 2.0f + float(std::clamp(t, 0.0, 1.0)) * usable, h = 4.0f;
  const ImU32 colour = ImGui::GetColorU32(active ? ImGuiCol_SliderGrabActive : ImGuiCol_SliderGrab);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(ImVec2(x0, a.y), ImVec2(x0 + grab, a.y + h), colour);
  draw->AddRectFilled(ImVec2(x0, b.y - h), ImVec2(x0 + grab, b.y), colour);
}

glm::vec2 centre_of_item() {  // the last item's, in window coordinates (for the test hook)
  return glm::vec2(0.5f * (ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x),
                0.5f * (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y));
}

// The last item's centre, under `name` in the test hook's state.
void hook_item(PanelsUi& ui, const char* name) { ui.hook_items[name] = centre_of_item(); }

ImVec4 im(const glm::vec4& c) { return ImVec4(c.r, c.g, c.b, c.a < 0.5f ? 1.0f : c.a); }

// Text wrapped at spaces only, at the panel's width: ImGui's wrapping also breaks after a '.',
// and "volume ratio 1.294" came out as "volume ratio 1." and "294".
void text_at_spaces(const ImVec4* color, const char* text) {
  const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x);
  ImGui::BeginGroup();  // one item: a tooltip after it covers every line
  struct EndGroup {
    ~EndGroup() { ImGui::EndGroup(); }
  } end_group;
  std::string line, word;
  auto emit = [&](const std::string& l) {
    if (color) ImGui::TextColored(*color, "%s", l.c_str());
    else ImGui::TextUnformatted(l.c_str());
  };
  for (const char* c = text;; ++c) {
    if (*c == ' ' || *c == '\n' || *c == '\0') {
      const std::string candidate = line.empty() ? word : line + " " + word;
      if (!line.empty() && ImGui::CalcTextSize(candidate.c_str()).x > width) {
        emit(line);
        line = word;
      } else {
        line = candidate;
      }
      word.clear();
      if (*c == '\n' || *c == '\0') {
        emit(line);
        line.clear();
        if (*c == '\0') break;
      }
    } else {
      word += *c;
    }
  }
}
void text_wrapped(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void text_wrapped(const char* fmt, ...) {
  char buf[2048];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  text_at_spaces(nullptr, buf);
}
void text_colored_wrapped(const ImVec4& color, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void text_colored_wrapped(const ImVec4& color, const char* fmt, ...) {
  char buf[2048];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  text_at_spaces(&color, buf);
}

// An error inside an auto-sized dialog, wrapped at the width of its path field (TextColored
// does not wrap, and long messages ran off the dialog's edge).
void dialog_error(const std::string& error) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.42f, 0.38f, 1));
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 480.0f);
  ImGui::TextUnformatted(error.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

// Gives the next item (a path field) the keyboard; input waits until it has it (see PanelsUi).
void focus_path_field(PanelsUi& ui) {
  ImGui::SetKeyboardFocusHere();
  ui.refocus_path = false;
  ui.path_focus_frames = 4;
}
// A path field given the keyboard starts with the cursor at the end (ImGui kept the cursor of
// its last edit: after entering a folder the next name went in before the added '/').
int cursor_to_end_on_focus(ImGuiInputTextCallbackData* data) {
  if (static_cast<const PanelsUi*>(data->UserData)->path_focus_frames > 0)
    data->CursorPos = data->SelectionStart = data->SelectionEnd = data->BufTextLen;
  return 0;
}
bool path_field(const char* id, char* buf, size_t size, PanelsUi& ui) {
  const bool enter = ImGui::InputText(id, buf, size, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackAlways,
                                      cursor_to_end_on_focus, &ui);
  if (ImGui::IsItemActive()) ui.path_focus_frames = 0;  // it has the keyboard: input may go on
  return enter;
}

// The next dialog opens centred in the window, and no larger than it (a small window had the
// file dialog's buttons off screen).
void centre_next_dialog(float w = 0.0f, float h = 0.0f) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (w > 0.0f) ImGui::SetNextWindowSize(ImVec2(std::min(w, vp->WorkSize.x - 16.0f), std::min(h, vp->WorkSize.y - 16.0f)), ImGuiCond_Appearing);
}

// A dialog's path that names a folder (or ends with '/'): the dialog says so, and does not go on.
bool refused_as_folder(const std::string& path, PanelsUi& ui) {
  std::error_code ec;
  if (!path.empty() && path.back() != '/' && !std::filesystem::is_directory(path, ec)) return false;
  ui.dialog_error = "'" + path + "' is a folder: add a file name";
  ui.refocus_path = true;
  return true;
}

// A tooltip for the last item, wrapped at about 60 characters (SetTooltip does not wrap).
void wrapped_tooltip(const std::string& text) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

void swatch(const char* id, const glm::vec4& c) {
  ImGui::PushID("swatch");  // a swatch labelled like its checkbox must not share its ID
  ImGui::ColorButton(id, im(c), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                     ImVec2(14, 14));
  ImGui::PopID();
  ImGui::SameLine();
}

void palette_swatches(const char* id, int count, int offset) {
  for (int i = 0; i < count && i < 6; ++i) {
    ImGui::PushID(i);
    ImGui::ColorButton(id, im(render::part_color(i + offset)),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker, ImVec2(8, 14));
    ImGui::PopID();
    ImGui::SameLine(0, 1);
  }
  ImGui::SameLine(0, 6);
}

void pass_fail(const char* label, bool ok) {
  ImGui::TextColored(ok ? ImVec4(0.35f, 0.85f, 0.4f, 1) : ImVec4(0.95f, 0.3f, 0.3f, 1), "%s %s",
                     ok ? "[pass]" : "[FAIL]", label);
}

void menu_bar(EditorState& s, PanelsUi& ui) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) ui.want_open = true;
    if (ImGui::BeginMenu("Open recent", !s.recent.empty())) {
      for (size_t i = 0; i < s.recent.size(); ++i) {
        ImGui::PushID(int(i));
        if (ImGui::MenuItem(s.recent[i].c_str())) {
          const std::string p = s.recent[i];  // open_model reorders the list
          ImGui::PopID();
          open_path(s, p);
          break;
        }
        ImGui::PopID();
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save project", "Ctrl+S", false, s.model != nullptr)) ui.want_save_project = true;
    if (ImGui::MenuItem("Save project as...", "Ctrl+Shift+S", false, s.model != nullptr)) ui.want_save_project_as = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Export cage...", "Ctrl+E", false, s.result != nullptr)) ui.want_export = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Load cage...", "Ctrl+L", false, s.model != nullptr)) ui.want_load_cage = true;
    if (ImGui::MenuItem("Load deformed cage...", "Ctrl+Shift+L", false, deform_bound(s))) ui.want_load_deformed = true;
    if (ImGui::MenuItem("Export deformed model...", "Ctrl+Shift+E", false, deform_bound(s))) ui.want_export_deformed = true;
    if (ImGui::MenuItem("Export deformed cage...", "Ctrl+Alt+E", false, deform_bound(s))) ui.want_export_deformed_cage = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Save screenshot...", "F12")) ui.want_screenshot = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit(s);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame model", "F")) frame_model(s);
    if (ImGui::MenuItem("Front", "1")) s.camera.set_view(render::ViewPreset::Front);
    if (ImGui::MenuItem("Side", "3")) s.camera.set_view(render::ViewPreset::Side);
    if (ImGui::MenuItem("Top", "7")) s.camera.set_view(render::ViewPreset::Top);
    ImGui::Separator();
    // This model's up axis, remembered for it (Edit > Preferences sets the default of the others).
    if (ImGui::MenuItem("Z up (this model, remembered)", nullptr, s.camera.z_up)) {
      s.camera.z_up = !s.camera.z_up;  // the view keeps its angles about the new up axis
      remember_z_up(s.model_path, s.camera.z_up);
    }
    if (ImGui::MenuItem("Side panel", "N", !ui.panel_hidden)) ui.panel_hidden = !ui.panel_hidden;
    ImGui::EndMenu();
  }
  const bool edit_open = ImGui::BeginMenu("Edit");
  hook_item(ui, "edit_menu");
  if (edit_open) {
    const DeformState& d = s.deform;
    if (ImGui::MenuItem("Deform mode", "Tab", d.mode == CageMode::Deform)) {
      cancel_cage_transform(s);
      if (s.deform.mode == CageMode::Edit) leave_edit_mode(s);
      else s.deform.mode = d.mode == CageMode::Deform ? CageMode::View : CageMode::Deform;
    }
    if (ImGui::MenuItem("Edit cage at rest", "E", d.mode == CageMode::Edit, deform_bound(s))) toggle_edit_mode(s);
    if (ImGui::MenuItem("Mirror edits", "Shift+M", d.mirror)) set_mirror(s, !d.mirror);
    if (ImGui::MenuItem("Proportional editing", "O", d.proportional)) {
      s.deform.proportional = !d.proportional;
      if (!(s.deform.radius > 0.0)) s.deform.radius = 0.2 * s.model_extent;
    }
    if (ImGui::MenuItem("Undo cage edit", "Ctrl+Z", false, !d.undo.empty())) undo_edit(s);
    if (ImGui::MenuItem("Redo cage edit", "Ctrl+Shift+Z", false, !d.redo.empty())) redo_edit(s);
    if (ImGui::MenuItem("Reset to rest cage", "Ctrl+R", false, deform_bound(s))) reset_to_rest(s);
    ImGui::Separator();
    if (ImGui::MenuItem("Preferences...")) {
      ui.want_preferences = true;
      ui.navigation_choice = s.prefs.classic_navigation ? 1 : 0;
    }
    hook_item(ui, "preferences_item");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) ui.want_shortcuts = true;
    ImGui::EndMenu();
  }
  ui.top = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
}

void layers_section(EditorState& s, PanelsUi& ui) {
  LayerToggles& l = s.layers;
  bool model_colors = false, voxels = false;
  swatch("model", legend::kModel);
  ImGui::Checkbox("Model (Alt+M)", &l.model);
  ImGui::SameLine(200);
  ImGui::Checkbox("Wireframe (Alt+W)", &l.wireframe);
  swatch("voxels", legend::kSurface);
  voxels |= ImGui::Checkbox("Voxels (Alt+V)", &l.voxels);
  ImGui::Indent(22);
  swatch("surface", legend::kSurface);
  ImGui::Checkbox("surface", &l.voxels_surface);
  ImGui::SameLine();
  swatch("inner", legend::kInner);
  ImGui::Checkbox("inner", &l.voxels_inner);
  ImGui::SameLine();
  swatch("outer", legend::kOuter);
  voxels |= ImGui::Checkbox("outer", &l.voxels_outer);
  ImGui::Unindent(22);
  palette_swatches("groups", 6, 0);
  if (ImGui::Checkbox("Inner groups (Alt+G)", &l.inner_groups)) groups_layer_changed(s);
  palette_swatches("broad", 6, 7);
  if (ImGui::Checkbox("Dilated groups (Alt+B)", &l.broad_groups)) groups_layer_changed(s);
  palette_swatches("narrow", 6, 0);
  model_colors |= ImGui::Checkbox("Narrow parts (Alt+N)", &l.narrow_parts);
  palette_swatches("obbs", 6, 0);
  ImGui::Checkbox("OBBs (Alt+O)", &l.obbs);
  swatch("initial", legend::kInitialCage);
  ImGui::Checkbox("Initial cage (Alt+I)", &l.initial_cage);
  if ((s.result && s.result->symmetry.measured) || s.deform.symmetry) {  // a plane is known
    swatch("plane", legend::kSymmetryPlane);
    ImGui::Checkbox("Symmetry plane", &l.symmetry_plane);
    hook_item(ui, "symmetry_plane_layer");
  }
  swatch("cage", legend::kCageFace);
  ImGui::Checkbox("Cage (Alt+C)", &l.cage);
  ImGui::Indent(22);
  ImGui::Checkbox("faces", &l.cage_faces);
  ImGui::SameLine();
  ImGui::Checkbox("edges", &l.cage_edges);
  ImGui::SameLine();
  ImGui::Checkbox("vertices", &l.cage_vertices);
  ImGui::SetNextItemWidth(150);
  ImGui::SliderFloat("face opacity", &s.cage_alpha, 0.05f, 1.0f, "%.2f");
  ImGui::Unindent(22);
  if (model_colors) s.model_dirty = true;
  if (voxels) s.voxels_dirty = true;  // outer voxels are built only while shown

  // Slice control: peel the grid layer by layer along one grid axis.
  const VoxelGrid* grid = EditorScene::shown_grid(s);
  const char* axes[] = {"off", "i", "j", "k"};
  int axis = s.slice.axis + 1;
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("slice grid axis", &axis, axes, 4)) {
    s.slice.axis = axis - 1;
    if (grid && s.slice.axis >= 0) s.slice.lo = 0, s.slice.hi = grid->frame.dims[s.slice.axis] - 1;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("i, j, k: the voxel grid's axes, the model's principal axes (longest first),\n"
                      "not world x, y, z. Key X cycles them; [ and ] move the upper bound.");
  if (grid && s.slice.axis >= 0) {
    const int n = grid->frame.dims[s.slice.axis] - 1;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(170);
    ImGui::DragIntRange2("##range", &s.slice.lo, &s.slice.hi, 0.2f, 0, n, "from %d", "to %d");
  }
  ImGui::SetNextItemWidth(150);
  ImGui::SliderFloat("voxel gap", &s.voxel_shrink, 0.5f, 1.0f, "%.2f");
}

// A number field that a click (press and release without dragging) opens for typing, as number
// fields elsewhere do; dragging still drags. (Dear ImGui 1.86 types into a drag field only after
// a double-click or Ctrl+click, and keys typed after a single click went to the viewport:
// issue 18, bug 3.) Returns what DragFloat returns.
bool number_field(PanelsUi& ui, const char* label, float* v, float speed, float lo, float hi, const char* format,
                  ImGuiSliderFlags flags = 0) {
  const ImGuiID id = ImGui::GetID(label);
  if (ui.type_into == id) {
    ImGui::SetKeyboardFocusHere();  // focused by code, a drag field turns into its text field
    ui.type_into = 0;
  }
  const bool changed = ImGui::DragFloat(label, v, speed, lo, hi, format, flags);
  const ImGuiIO& io = ImGui::GetIO();
  const float still = io.MouseDragThreshold;
  if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < still * still)
    ui.type_into = id;
  return changed;
}

// f over Algorithm 1's steps (x: step, y: f), the [mu0, mu1] band shaded, the chosen step ringed
// and named with the rule that chose it. An infinite f (no inner voxel) sits on the top edge; a
// shell step (its f not used: too coarse) is a hollow red dot.
void f_plot(const AutoSizeResult& as, double chosen_size) {
  const float w = std::max(200.0f, ImGui::GetContentRegionAvail().x), h = 90.0f;
  const ImVec2 a = ImGui::GetCursorScreenPos(), b(a.x + w, a.y + h);
  ImGui::InvisibleButton("f_plot", ImVec2(w, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  double top = 1.5 * as.mu1;
  for (const auto& it : as.iterations)
    if (std::isfinite(it.f)) top = std::max(top, std::min(it.f * 1.1, 4.0 * as.mu1));
  auto y_of = [&](double f) { return b.y - float(std::min(std::isfinite(f) ? f : top, top) / top) * (h - 4.0f) - 2.0f; };
  const int n = int(as.iterations.size());
  auto x_of = [&](int i) { return a.x + 8.0f + (n > 1 ? float(i) / float(n - 1) : 0.5f) * (w - 16.0f); };
  dl->AddRectFilled(a, b, IM_COL32(30, 30, 34, 255));
  dl->AddRectFilled(ImVec2(a.x, std::min(y_of(as.mu1), y_of(as.mu0) - 2.0f)), ImVec2(b.x, y_of(as.mu0)),
                    IM_COL32(70, 160, 90, 90));  // at least 2 pixels high (mu0 = mu1)
  dl->AddRect(a, b, IM_COL32(90, 90, 100, 255));
  int chosen = -1;
  for (int i = 0; i < n; ++i) {
    const AutoSizeIteration& it = as.iterations[size_t(i)];
    const ImVec2 p(x_of(i), y_of(it.f));
    if (i > 0) dl->AddLine(ImVec2(x_of(i - 1), y_of(as.iterations[size_t(i) - 1].f)), p, IM_COL32(200, 200, 210, 255));
    const bool in = it.f >= as.mu0 && it.f <= as.mu1;
    if (it.shell) dl->AddCircle(p, 3.5f, IM_COL32(230, 110, 100, 255), 0, 1.5f);
    else dl->AddCircleFilled(p, 3.0f, in ? IM_COL32(120, 230, 140, 255) : IM_COL32(220, 220, 230, 255));
    if (it.voxel_size == chosen_size) chosen = i;
  }
  if (chosen >= 0) dl->AddCircle(ImVec2(x_of(chosen), y_of(as.iterations[size_t(chosen)].f)), 6.0f, IM_COL32(255, 200, 60, 255), 0, 2.0f);
  if (ImGui::IsItemHovered()) {
    std::string tip = "f at each step of the search, in order; the green band is [mu0, mu1], the ring the size kept; "
                      "a hollow red dot is a shell (one narrow box holds over 30% of the model's box: too coarse, its f "
                      "not used).";
    for (int i = 0; i < n; ++i) {
      char line[96];
      std::snprintf(line, sizeof line, "\n%2d  s_v %.4g  f %.3g%s%s", i + 1, as.iterations[size_t(i)].voxel_size,
                    as.iterations[size_t(i)].f, as.iterations[size_t(i)].shell ? "  shell" : "", i == chosen ? "  <- kept" : "");
      tip += line;
    }
    wrapped_tooltip(tip);
  }
  if (chosen >= 0) {
    char line[160];
    std::snprintf(line, sizeof line, "kept: step %d, s_v %.4g, f %.3g (%s)", chosen + 1, chosen_size,
                  as.iterations[size_t(chosen)].f,
                  as.converged ? "paper's rule: the first f in range, not a shell" : (as.rule + " rule").c_str());
    text_at_spaces(&ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], line);
  } else if (as.converged && n > 0) {  // untightened: the reference size won as a finalist
    char line[256];
    std::snprintf(line, sizeof line,
                  "paper's rule: step %d, s_v %.4g, f %.3g; kept s_v %.4g, the reference size (%.0f voxels in the "
                  "model box), whose method cage scored the better E_c (finalists below)",
                  n, as.voxel_size, as.iterations.back().f, chosen_size, kReferenceVoxels);
    text_at_spaces(&ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], line);
  }
}

void cage_section(EditorState& s, PanelsUi& ui) {
  CageParams& p = s.params;
  if (!s.model) {
    ImGui::TextDisabled("no model open");
    return;
  }
  const double lo = s.model_extent / 200.0, hi = s.model_extent / 3.0;
  double v = p.voxel_size;
  const float slider_width = 220.0f;
  ImGui::SetNextItemWidth(slider_width);
  // The grab is drawn as two marks on the frame's top and bottom edges: ImGui's grab, in the
  // middle of the frame, hid the value's digits when it passed under them.
  ImGui::PushStyleColor(ImGuiCol_SliderGrab, ImVec4(0, 0, 0, 0));
  ImGui::PushStyleColor(ImGuiCol_SliderGrabActive, ImVec4(0, 0, 0, 0));
  const bool changed = ImGui::SliderScalar("voxel size", ImGuiDataType_Double, &v, &lo, &hi, "%.4g",
                                           ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat);
  ImGui::PopStyleColor(2);
  slider_edge_marks(std::log(std::clamp(v, lo, hi) / lo) / std::log(hi / lo), slider_width, ImGui::IsItemActive());
  if (ImGui::IsItemActivated()) ui.voxel_size_on_activation = p.voxel_size;
  const bool sliding = ImGui::IsItemActive();  // released, a moved slider means a fixed size
  {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    ui.slider_x0 = a.x;
    ui.slider_x1 = a.x + slider_width;  // the frame; the item rect includes the label
    ui.slider_y = 0.5f * (a.y + b.y);
    ui.slider_seen = true;
  }
  if (changed && v > 0) {
    p.voxel_size = v;
    request_preview(s, v);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    // Esc in a typed value restores the shown text, "%.4g" of the old value: the same value.
    if (std::abs(p.voxel_size - ui.voxel_size_on_activation) > 5e-4 * ui.voxel_size_on_activation) {
      p.auto_size = false;
      request_generation(s);
    } else {  // edited back: the old value, and the cage's own voxels again
      p.voxel_size = ui.voxel_size_on_activation;
      s.preview.reset();
      s.voxels_dirty = true;
    }
  }
  // The shown grid's resolution when it has the slider's voxel size; otherwise (no grid yet, a
  // drag ahead of its preview, a generation under way) the slider's.
  int res = 0;
  const VoxelGrid* g = EditorScene::shown_grid(s);
  if (g && std::abs(g->frame.voxel_size - p.voxel_size) <= 1e-9 * p.voxel_size) res = g->frame.interior_dims().maxCoeff();
  else if (p.voxel_size > 0) res = int(std::ceil(s.model_extent / p.voxel_size + 0.01));  // as make_voxel_frame
  ImGui::SetNextItemWidth(220);
  if (ImGui::InputInt("resolution", &res, 1, 5, ImGuiInputTextFlags_EnterReturnsTrue) && res >= 1) {
    try {
      p.voxel_size = voxel_size_for_resolution(s.model_box, res);
      p.auto_size = false;
      request_generation(s);
    } catch (const std::exception& e) {
      s.error = e.what();
    }
  }
  if (ImGui::Button(p.auto_size ? "Auto size (on)" : "Auto size (Alt+A)")) {
    p.auto_size = true;
    request_generation(s);
  }
  ImGui::SameLine();
  ImGui::TextDisabled(sliding ? "fixed size, on release" : p.auto_size ? "Algorithm 1 picks the size" : "fixed size");
  // What mu does: the search stops at the first size whose f is in [mu0, mu1]; only when none is,
  // the fallback decides.
  std::string mu_help = "Algorithm 1 stops at the first voxel size whose f (mean over the narrow parts' boxes of "
                        "their shortest edge / voxel size) lies in [mu0, mu1]. f < mu0 moves the search coarser, "
                        "f > mu1 finer: when the paper's rule decides at both, a higher range gives a coarser size, a "
                        "lower one a finer (the fallback may pick any step). A shell (one narrow box holding over 30% "
                        "of the model's box) counts as too coarse, whatever its f.";
  if (s.result && s.result->auto_sized && !s.result->auto_size.converged && !s.result->auto_size.iterations.empty()) {
    double lo = 1e300, hi = -1e300;
    for (const auto& it : s.result->auto_size.iterations)  // (a shell's f is not used)
      if (std::isfinite(it.f) && !it.shell) lo = std::min(lo, it.f), hi = std::max(hi, it.f);
    char text[256];
    if (lo <= hi)
      std::snprintf(text, sizeof text, " Here f was %.3g to %.3g at every size tried, never in range: the %s rule "
                    "picked the size. A range reaching into %.3g-%.3g can let it stop there.",
                    lo, hi, s.result->auto_size.rule.c_str(), lo, hi);
    else
      std::snprintf(text, sizeof text, " Here no size tried had a usable f (no inner voxels, or shells): mu has no effect.");
    mu_help += text;
  }
  ImGui::SetNextItemWidth(100);
  number_field(ui, "mu0", &p.mu0, 0.01f, 0.05f, p.mu1, "%.2f", ImGuiSliderFlags_AlwaysClamp);  // typed too
  ui.mu0_x = 0.5f * (ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x);
  ui.mu0_y = 0.5f * (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y);
  wrapped_tooltip(mu_help);
  if (ImGui::IsItemDeactivatedAfterEdit() && p.auto_size) request_generation(s);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100);
  number_field(ui, "mu1", &p.mu1, 0.01f, p.mu0, 10.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  hook_item(ui, "mu1_field");
  wrapped_tooltip(mu_help);
  if (ImGui::IsItemDeactivatedAfterEdit() && p.auto_size) request_generation(s);
  if (ImGui::Checkbox("delta = voxel size", &p.delta_is_voxel)) request_generation(s);
  if (!p.delta_is_voxel) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    number_field(ui, "delta", &p.delta, float(s.model_extent) * 0.002f, 0.0f, float(s.model_extent) * 0.5f, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) request_generation(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: no close-vertex merge");
  }
  const char* methods[] = {"corefine (fast)", "Nef (robust, slow)"};
  ImGui::SetNextItemWidth(150);
  if (ImGui::Combo("union", &p.union_method, methods, 2)) request_generation(s);
  ImGui::SameLine();  // on the union's line: the panel's height is kept for what follows
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("symmetry", &p.symmetry, kSymmetryNames, 5)) request_generation(s);
  hook_item(ui, "symmetry");
  wrapped_tooltip("A cage exactly mirror-symmetric: auto, across the model's plane when the model is symmetric; x, y, z, "
                  "across the plane normal to that world axis through the model's centre; mirrored editing then pairs "
                  "its vertices exactly. Off by default: a symmetric cage is up to 3% looser at a vertex count.");
  // Pieces far from the rest (a stray triangle, a scan's outlier) stretch the cage over the span.
  if (s.result && !s.result->far_pieces.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "%s: %s", far_pieces_text(s.result->far_pieces).c_str(),
                       s.result->far_pieces_dropped ? "not caged" : "the cage spans it too");
    ImGui::PopTextWrapPos();
  }
  if ((s.result && !s.result->far_pieces.empty()) || p.drop_far_pieces) {
    if (ImGui::Checkbox("cage without the far pieces", &p.drop_far_pieces)) request_generation(s);
    hook_item(ui, "drop_far_pieces");
  }
  if (s.result && s.result->symmetry.measured) {
    const SymmetryResult& sym = s.result->symmetry;
    ImGui::PushTextWrapPos(0.0f);
    if (sym.symmetric_cage)
      ImGui::TextDisabled("symmetric cage: %zu pairs, %zu on the plane (asymmetry %.4f of the diagonal)", sym.pairs.size(),
                          sym.on_plane.size(), sym.plane.mean);
    else
      ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "not symmetric: %s", sym.reason.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::SetNextItemWidth(100);
  const bool budget_changed = ImGui::InputInt("max vertices", &p.max_vertices, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue);
  wrapped_tooltip("A vertex budget for the cage (0: none; Enter or +/- applies, +/- step by 1, by 10 with Ctrl): the tightest verified cage with at most "
                  "this many vertices (the model's wrap tightened to the budget, or the method's cage if that is tighter). "
                  "0: as many vertices as the method's cage, tightened the same way (at least its voxel cage's count "
                  "when the convex hull beat it, up to half the model's; auto-sized by the paper's rule, at least the "
                  "method's count at the reference size, " + std::to_string(int(kReferenceVoxels)) +
                  " voxels in the model box: Statistics says which).");
  if (budget_changed) {
    if (p.max_vertices != 0 && p.max_vertices < 4) p.max_vertices = p.max_vertices < 0 ? 0 : 4;  // a tetrahedron at least
    request_generation(s);
  }
  if (s.result && !s.result->vertex_budget_met && !s.generation.busy()) {  // not about the cage on its way
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "missed (?)");
    wrapped_tooltip("The cage has " + std::to_string(s.result->cage.V.rows()) + " vertices: no further collapse "
                    "keeps the model enclosed. A larger budget gets a cage within it.");
  }

  if (s.result && s.result->auto_sized && !s.result->auto_size.iterations.empty()) {
    const auto& as = s.result->auto_size;
    char state[96];
    if (as.converged) std::snprintf(state, sizeof state, "paper's rule");
    else std::snprintf(state, sizeof state, "fallback: %s", as.rule.c_str());
    const bool open = ImGui::TreeNode("auto_iters", "Algorithm 1: %d step%s, %s", int(as.iterations.size()),
                                      as.iterations.size() == 1 ? "" : "s", state);
    hook_item(ui, "auto_iters");
    wrapped_tooltip(mu_help);
    if (open) {  // (folded by default: the sections below keep their place)
      char line[160];  // the band's values here, not on the plot, where they would hide steps
      std::snprintf(line, sizeof line, "green band [%.2f, %.2f]; %s", as.mu0, as.mu1,
                    as.converged ? "a higher mu gives a coarser size when the paper's rule decides"
                                 : "f never in range: the fallback picked (tooltip above)");
      text_at_spaces(&ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], line);
      f_plot(as, s.result->voxel_size);
      if (ImGui::BeginTable("iters", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("s_v");
        ImGui::TableSetupColumn("f");
        ImGui::TableSetupColumn("narrow");
        ImGui::TableSetupColumn("inner");
        ImGui::TableHeadersRow();
        for (const AutoSizeIteration& it : as.iterations) {
          ImGui::TableNextRow();
          const bool chosen = it.voxel_size == s.result->voxel_size;
          ImGui::TableNextColumn();
          ImGui::Text(chosen ? "> %.4g" : "  %.4g", it.voxel_size);
          ImGui::TableNextColumn();
          ImGui::Text(it.shell ? "%.3g shell" : "%.3g", it.f);
          ImGui::TableNextColumn();
          ImGui::Text("%d", it.narrow_parts);
          ImGui::TableNextColumn();
          ImGui::Text("%lld", static_cast<long long>(it.inner_voxels));
        }
        ImGui::EndTable();
      }
      ImGui::TreePop();
    }
  } else {
    ImGui::TextDisabled(s.result ? "Algorithm 1: not run (fixed voxel size)" : "Algorithm 1: no cage yet");
  }
  // The finalists, the kept one first, on two lines that are there (empty) without them: the
  // sections below stay in place from model to model.
  std::vector<const SizeFinalist*> finalists;
  if (s.result && s.result->auto_sized)
    for (int kept = 1; kept >= 0; --kept)
      for (const SizeFinalist& f : s.result->auto_finalists)
        if ((f.voxel_size == s.result->voxel_size) == bool(kept)) finalists.push_back(&f);
  // The finalists' figures are of the method's refined cage at each size, before tightening: when
  // the tightened wrap won, the cage (and the status line's E_c) is another one, and they say so.
  const bool wrap_won = s.result && s.result->cage_source != "voxels";
  for (size_t i = 0; i < 2; ++i) {
    if (i < finalists.size()) {
      char line[256];
      std::snprintf(line, sizeof line, "%s %.4g: method's cage %d vertices, %s%s", i == 0 ? "size kept" : "tried",
                    finalists[i]->voxel_size, finalists[i]->cage_vertices,
                    measure_text("E_c", finalists[i]->quality).c_str(),
                    i == 0 && wrap_won ? ("; the cage: " + s.result->cage_source).c_str() : "");
      text_at_spaces(&ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], line);
      ui.finalist_lines[i] = line;
    } else {
      ui.finalist_lines[i].clear();
      ImGui::TextDisabled(i == 0 && s.result && s.result->auto_sized ? "one size carried through" : " ");
    }
  }
}

void stats_section(const EditorState& s) {
  if (s.model)
    text_wrapped("model: %d vertices, %d faces", int(s.model->V.rows()), int(s.model->F.rows()));
  text_wrapped("frame: %.1f ms to draw (idle: waits for input)", s.stats.draw_ms);
  if (s.stats.frames_busy > 0)
    text_wrapped("frame while generating: avg %.1f, max %.1f ms", s.stats.frame_ms_busy_avg, s.stats.frame_ms_busy_max);
  if (s.stats.open_to_cage_ms >= 0) text_wrapped("open -> cage on screen: %.0f ms", s.stats.open_to_cage_ms);
  if (s.stats.preview_latency_ms >= 0) text_wrapped("slider -> layers on screen: %.0f ms", s.stats.preview_latency_ms);
  const CageResult* r = s.result.get();
  if (!r) return;
  const Eigen::Vector3i d = r->grid.frame.interior_dims();
  ImGui::Separator();
  text_wrapped("voxel size %.4g%s, grid %dx%dx%d", r->voxel_size, r->auto_sized ? " (auto)" : "", d.x(), d.y(), d.z());
  text_wrapped("voxels: %lld surface, %lld inner, %lld outer", static_cast<long long>(r->grid.count(VoxelClass::Surface)),
              static_cast<long long>(r->grid.count(VoxelClass::Inner)), static_cast<long long>(r->grid.count(VoxelClass::Outer)));
  text_wrapped("groups: %d inner, %d dilated; %d narrow parts", r->parts.inner_groups, r->parts.broad_parts, r->parts.narrow_parts);
  text_wrapped("initial cage: %d vertices, %d faces", int(r->initial_cage.V.rows()), int(r->initial_cage.F.rows()));
  if (std::isfinite(r->evaluation.volume_ratio))
    text_wrapped("cage: %d vertices, %d faces, volume ratio %.3f, from the %s", int(r->cage.V.rows()),
                       int(r->cage.F.rows()), r->evaluation.volume_ratio, r->cage_source.c_str());
  else
    text_wrapped("cage: %d vertices, %d faces, from the %s", int(r->cage.V.rows()), int(r->cage.F.rows()),
                       r->cage_source.c_str());
  text_wrapped("union: %s", r->union_path.c_str());
  if (!r->union_fallback_reason.empty()) text_wrapped("fallback: %s", r->union_fallback_reason.c_str());
  // The method refines only when its cage is kept (with a budget the tightened wrap may win first).
  const RefineStats& rs = r->refine_stats;
  if (rs.coplanar_merges + rs.close_merges + rs.refused + rs.shrink_moves == 0 && r->method_volume == 0.0)
    text_wrapped("refine: not refined (the tightened wrap was kept first)");
  else
    text_wrapped("refine: %d coplanar, %d close merges, %d refused", rs.coplanar_merges, rs.close_merges, rs.refused);
  if (r->tighten_target > 0) {
    char from[128], method[64];
    if (r->reference_size > 0.0 && r->tighten_target == r->reference_vertices)
      std::snprintf(from, sizeof from, "%s %.4g", r->tighten_target_from.c_str(), r->reference_size);
    else std::snprintf(from, sizeof from, "%s", r->tighten_target_from.c_str());
    if (r->method_volume > 0.0) std::snprintf(method, sizeof method, " (method's cage %.4g)", r->method_volume);
    else std::snprintf(method, sizeof method, " (the method's cage was not refined)");
    text_wrapped("tighten to %d vertices (%s): %d collapses, %d moves, %d flips; volume %.4g%s", r->tighten_target, from,
                 r->tighten_stats.collapses, r->tighten_stats.moves, r->tighten_stats.flips, r->tightened_volume, method);
    std::string why = "The tightened wrap: CGAL's alpha wrap of the model (a closed surface a little outside it), "
                      "collapsed to the vertex count and moved inward as far as the exact checks allow. The smaller "
                      "of it and the method's own cage is kept.";
    if (r->max_cage_vertices <= 0)
      why += " Without a budget the count is the method's at the chosen size, at least its voxel cage's when the "
             "convex hull beat it (up to half the model's count; the wrap is then also tried at the hull's count, "
             "the better by E_c kept)";
    if (r->reference_size > 0.0) {  // issue 27: the paper's rule chose a size coarser than the reference
      char ref[160];
      std::snprintf(ref, sizeof ref, ", and at least the method's at the reference size (%d vertices at voxel %.4g, "
                    "%.0f voxels in the model box): the paper's rule may choose a coarse size", r->reference_vertices,
                    r->reference_size, kReferenceVoxels);
      why += ref;
    }
    if (r->max_cage_vertices <= 0) why += ".";
    wrapped_tooltip(why);
  }
  if (ImGui::BeginTable("ms", 2, ImGuiTableFlags_SizingFixedFit)) {
    auto row = [](const char* name, double ms) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::Text("%8.1f ms", ms);
    };
    if (r->auto_sized) row("auto size", r->ms.auto_size);
    row("voxelize", r->ms.voxelize);
    row("decompose", r->ms.decompose);
    row("partial cages", r->ms.partial_cages);
    row("union", r->ms.union_);
    row("refine", r->ms.refine);
    if (r->tighten_target > 0) row("wrap", r->ms.wrap), row("tighten", r->ms.tighten);
    row("evaluate", r->ms.evaluate);
    row("total", r->ms.total);
    ImGui::EndTable();
  }
  const Evaluation& e = r->evaluation;
  if (std::isfinite(e.quality)) ImGui::Text("E_c %.3f  (Vc/Vm %.3f, S %.3f)", e.quality, e.volume_ratio, e.similarity);
  else text_wrapped("E_c, Vc/Vm and S: n/a (the model has no faces, so no volume)");
  ImGui::Text("triangles: smallest angle %.1f deg, median aspect %.2f", e.min_angle_degrees, e.median_aspect_ratio);
  const CageChecks& c = e.checks;
  pass_fail("closed", c.closed);
  ImGui::SameLine(120);
  pass_fail("manifold", c.manifold);
  pass_fail("outward", c.oriented_outward);
  ImGui::SameLine(120);
  pass_fail("no self-intersection", !c.self_intersecting);
  char buf[96];
  std::snprintf(buf, sizeof buf, "vertices inside (%lld outside)", static_cast<long long>(c.vertices_outside));
  pass_fail(buf, c.vertices_outside == 0);
  pass_fail("surfaces apart", !c.surfaces_intersect);
  pass_fail("encloses the model", c.encloses);
}

// Keys of cage poses on a timeline: scrub, insert and delete keys, play; the files.
void animation_section(EditorState& s, PanelsUi& ui) {
  AnimationState& a = s.anim;
  CageAnimation& anim = a.animation;
  float t = float(a.time);
  ImGui::SetNextItemWidth(220);
  if (ImGui::SliderFloat("time (s)", &t, 0.0f, float(timeline_length(a)), "%.2f")) set_animation_time(s, t);
  {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ui.hook_items["anim_slider"] = glm::vec2(lo.x, 0.5f * (lo.y + hi.y));
    ui.hook_items["anim_slider_end"] = glm::vec2(lo.x + 220.0f, 0.5f * (lo.y + hi.y));
  }
  // The keys as ticks under the slider; a tick dragged along it retimes its key (on release, an
  // undo step; onto another key's time it is refused and stays).
  {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 after = ImGui::GetCursorScreenPos();
    const double length = timeline_length(a);
    const auto x_of = [&](double time) { return lo.x + 5.0f + float(time / length) * (220.0f - 10.0f); };
    for (size_t k = 0; k < anim.keys().size(); ++k) {
      const double time = anim.keys()[k].time;
      float x = x_of(time);
      ImGui::SetCursorScreenPos(ImVec2(x - 5, hi.y + 1));  // under the slider: it takes clicks on itself
      ImGui::PushID(int(k) + 1000);
      ImGui::InvisibleButton("tick", ImVec2(10, 9));
      if (k == 0) hook_item(ui, "anim_tick_0");
      if (ImGui::IsItemActive()) {
        const float mx = std::clamp(ImGui::GetIO().MousePos.x, lo.x + 5.0f, lo.x + 215.0f);
        x = mx;
        ImGui::SetTooltip("%.3f s", double(mx - lo.x - 5.0f) / 210.0 * length);
      }
      if (ImGui::IsItemDeactivated() && std::abs(x_of(time) - ImGui::GetIO().MousePos.x) > 1.0f) {
        const double to = std::round(std::clamp(double(ImGui::GetIO().MousePos.x - lo.x - 5.0f) / 210.0, 0.0, 1.0) *
                                     length * a.fps) / a.fps;  // onto the frame grid
        try {
          CageAnimation retimed = anim;
          const int moved = retimed.retime_key(int(k), to);
          push_undo(s, s.deform.cage);
          anim = std::move(retimed);
          a.status = "key " + std::to_string(moved + 1) + " moved to " + std::to_string(to) + " s";
          set_animation_time(s, a.time);
        } catch (const Error& e) {
          a.status = e.what();
        }
      }
      ImGui::PopID();
      draw->AddTriangleFilled(ImVec2(x - 4, hi.y + 9), ImVec2(x + 4, hi.y + 9), ImVec2(x, hi.y + 2),
                              ImGui::IsItemHovered() || ImGui::IsItemActive() ? IM_COL32(255, 240, 150, 255)
                                                                              : IM_COL32(250, 200, 60, 255));
    }
    ImGui::SetCursorScreenPos(after);
    ImGui::Dummy(ImVec2(1, 6));  // room for the ticks
  }
  if (ImGui::Button("Insert key (K)")) insert_key(s);
  hook_item(ui, "anim_insert");
  ImGui::SameLine();
  ImGui::BeginDisabled(anim.key_at(a.time) < 0);
  if (ImGui::Button("Delete key")) delete_key_at_time(s);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(a.playing ? "Pause (Space)" : "Play (Space)")) toggle_playback(s);
  hook_item(ui, "anim_play");
  ImGui::Checkbox("loop", &a.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  if (ImGui::InputFloat("fps", &a.fps, 0, 0, "%.0f", ImGuiInputTextFlags_EnterReturnsTrue)) a.fps = std::clamp(a.fps, 1.0f, 240.0f);
  ImGui::SameLine();
  int kind = int(anim.interpolation);
  const char* kinds[] = {"linear", "smooth", "constant"};
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("##interpolation", &kind, kinds, 3)) {
    push_undo(s, s.deform.cage);
    anim.interpolation = Interpolation(kind);
    set_animation_time(s, a.time);
  }
  wrapped_tooltip("How the cage moves between keys: linear, smooth (Catmull-Rom through the keys) or constant "
                  "(held until the next key). Each key can have its own, for the stretch after it.");
  // The keys: click a time to go there; type another to move the key.
  for (size_t k = 0; k < anim.keys().size(); ++k) {
    ImGui::PushID(int(k));
    float kt = float(anim.keys()[k].time);
    ImGui::SetNextItemWidth(90);
    if (ImGui::InputFloat("##keytime", &kt, 0, 0, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue)) {
      try {
        const bool here = anim.key_at(a.time) == int(k);
        CageAnimation retimed = anim;
        const int moved = retimed.retime_key(int(k), kt);  // a clash throws: nothing changes
        push_undo(s, s.deform.cage);  // an undo step, as every key change
        anim = std::move(retimed);
        if (here) a.time = anim.keys()[size_t(moved)].time;
        set_animation_time(s, a.time);
      } catch (const Error& e) {
        a.status = e.what();
      }
    }
    ImGui::SameLine();
    if (k + 1 < anim.keys().size()) {  // the stretch after the key: its own interpolation, or the animation's
      const std::optional<Interpolation> own = anim.keys()[k].interpolation;
      int choice = own ? int(*own) + 1 : 0;
      const char* options[] = {"(as all)", "linear", "smooth", "constant"};
      ImGui::SetNextItemWidth(90);
      if (ImGui::Combo("##keyinterp", &choice, options, 4)) {
        push_undo(s, s.deform.cage);
        anim.set_key_interpolation(int(k), choice == 0 ? std::nullopt : std::optional<Interpolation>(Interpolation(choice - 1)));
        set_animation_time(s, a.time);
      }
      ImGui::SameLine();
    }
    if (ImGui::SmallButton("go")) set_animation_time(s, anim.keys()[k].time);
    ImGui::SameLine();
    ImGui::TextDisabled("key %zu%s", k + 1, anim.key_at(a.time) == int(k) ? " (here: edits go into it)" : "");
    ImGui::PopID();
  }
  // Files: FILE.json (save, load), FILE.glb, FILE_frames/.
  char file[1024];
  std::snprintf(file, sizeof file, "%s", a.file.c_str());
  ImGui::SetNextItemWidth(ui.panel_width - 60);
  if (ImGui::InputText("file", file, sizeof file)) a.file = file;
  hook_item(ui, "anim_file");
  wrapped_tooltip("Without an extension: .json is the animation (Save, Load), .glb the glTF export, _frames/ the OBJ "
                  "frames.");
  if (ImGui::Button("Save")) save_animation_file(s);
  ImGui::SameLine();
  if (ImGui::Button("Load")) load_animation_file(s);
  ImGui::SameLine();
  ImGui::BeginDisabled(anim.empty());
  if (ImGui::Button("Export .glb")) export_animation_glb(s);
  hook_item(ui, "anim_glb");
  ImGui::SameLine();
  if (ImGui::Button("Export frames")) export_animation_frames(s);
  hook_item(ui, "anim_frames");
  ImGui::EndDisabled();
  if (!a.status.empty()) text_wrapped("%s", a.status.c_str());
}

void deform_section(EditorState& s, PanelsUi& ui) {
  DeformState& d = s.deform;
  if (d.bind_job.busy()) {
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "binding %.0f%%", 100.0 * d.bind_job.progress());
    ImGui::ProgressBar(float(d.bind_job.progress()), ImVec2(ui.panel_width - 90, 0), overlay);
    ImGui::SameLine();
    if (ImGui::Button("Cancel##bind")) cancel_bind(s);
  } else if (deform_bound(s)) {
    // A cancelled bind leaves the cage bound before, which a newer generation has replaced.
    const bool earlier = d.source == "generated" && s.result && d.rest.get() != &s.result->cage && !d.rest_edited;
    text_wrapped("bound to %s cage: %d vertices (%s)", d.rest_edited ? "the edited" : earlier ? "an older" : d.source.c_str(),
                 int(d.rest->V.rows()), d.deformer->coordinates() == Coordinates::Green ? "Green" : "MVC");
    if (earlier && s.result->cage.F.rows() > 0 && !deform_edited(s)) {
      ImGui::SameLine();
      // Binding another cage starts its animation over: unsaved keys ask first.
      if (ImGui::SmallButton("Bind new"))
        confirm_discard_edits(s, [&s] { request_bind(s, std::shared_ptr<const Mesh>(s.result, &s.result->cage), "generated"); });
    }
    text_wrapped("bind: %d model vertices, %.0f ms, %.1f MiB of weights", d.stats.bind_points, d.stats.bind_ms,
                       double(d.deformer->weight_bytes()) / 1048576.0);
    if (const int folded = d.folds.folded_faces(); folded > 0 && d.mode != CageMode::Edit) {  // Edit: its own check
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.2f, 1), "the cage folds: %d face%s (%d meet%s other faces, %d turned over)",
                         folded, folded == 1 ? "" : "s", int(d.folds.intersecting_faces.size()),
                         d.folds.intersecting_faces.size() == 1 ? "s" : "", int(d.folds.inverted_faces.size()));
      ImGui::PopTextWrapPos();
      wrapped_tooltip("The edited cage meets itself or has faces turned over: the model follows it less predictably "
                      "there. Undo, or move the vertices back out of the fold.");
    }
  } else if (s.model) {
    ImGui::TextDisabled("not bound");
    if (s.result && s.result->cage.F.rows() > 0) {
      ImGui::SameLine();
      if (ImGui::SmallButton("Bind")) request_bind(s, std::shared_ptr<const Mesh>(s.result, &s.result->cage), "generated");
    }
  }
  if (!d.warning.empty()) {
    // One line, the rest in its tooltip: a wrapped warning pushed the Deform controls down.
    const size_t colon = d.warning.find(':');
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "%s (?)", d.warning.substr(0, colon).c_str());
    if (colon != std::string::npos) wrapped_tooltip(d.warning);
  }
  if (!deform_bound(s)) {
    ImGui::BeginDisabled(!s.model);  // a cage is bound to a model
    if (ImGui::Button("Load cage...")) ui.want_load_cage = true;
    ImGui::EndDisabled();
    return;
  }
  // The coordinates: switching binds again in the background and keeps the edits.
  int kind = d.coordinates == Coordinates::Green ? 1 : 0;
  ImGui::TextUnformatted("coordinates");
  ImGui::SameLine();
  bool switched = ImGui::RadioButton("mean value", &kind, 0);
  hook_item(ui, "mvc_radio");
  wrapped_tooltip("Mean value coordinates follow the cage affinely: a stretched cage stretches the model's details. "
                  "Defined outside the cage too.");
  ImGui::SameLine();
  switched |= ImGui::RadioButton("Green", &kind, 1);
  hook_item(ui, "green_radio");
  wrapped_tooltip("Green coordinates (Lipman et al. 2008) add a term per cage face along its normal: details keep "
                  "their shape (quasi-conformal) when the cage stretches. They hold only inside the cage, and take "
                  "about three times the memory of mean value coordinates.");
  if (switched) {
    d.coordinates = kind == 1 ? Coordinates::Green : Coordinates::MeanValue;
    rebind_coordinates(s);
    return;  // bound again in a moment
  }
  int mode = int(d.mode);
  bool mode_changed = ImGui::RadioButton("view", &mode, int(CageMode::View));
  ImGui::SameLine();
  mode_changed |= ImGui::RadioButton("deform (Tab)", &mode, int(CageMode::Deform));
  ImGui::SameLine();
  mode_changed |= ImGui::RadioButton("edit at rest (E)", &mode, int(CageMode::Edit));
  hook_item(ui, "edit_radio");
  wrapped_tooltip("Edit the cage at rest as a mesh: move, split, collapse, delete and flip; the model stays at rest "
                  "and the cage is checked live. Leaving binds the edited cage; the pose and the animation keys "
                  "carry over.");
  if (mode_changed && mode != int(d.mode)) {
    cancel_cage_transform(s);
    if (d.mode == CageMode::Edit) leave_edit_mode(s);
    if (mode == int(CageMode::Edit)) enter_edit_mode(s);
    else d.mode = CageMode(mode);
  }
  if (ImGui::Checkbox("ghost (H)", &d.ghost)) {}
  ImGui::SameLine();
  if (ImGui::Checkbox("weights (I)", &d.influence)) d.colors_dirty = true;
  const int nsel = selected_count(s);
  if (nsel > 0) {
    // The selected vertex's position (the centroid of several); typing moves the selection.
    Vec3 c = Vec3::Zero();
    for (int i = 0; i < d.cage.rows(); ++i)
      if (d.selected[size_t(i)]) c += d.cage.row(i).transpose();
    c /= nsel;
    static bool typing = false;  // the field is being edited: keep what is typed
    if (!typing)
      for (int k = 0; k < 3; ++k) d.type_in[k] = float(c[k]);
    ImGui::SetNextItemWidth(250);
    // Scientific: without it ImGui drops the 'e' ("1e3" became 130).
    const bool changed = ImGui::InputFloat3(nsel == 1 ? "position" : "centroid", d.type_in, "%.4f",
                                            ImGuiInputTextFlags_CharsScientific);
    typing = ImGui::IsItemActive();
    if (ImGui::IsItemActivated()) d.type_in_before = d.cage;
    const Vec3 typed(d.type_in[0], d.type_in[1], d.type_in[2]);
    const double reach = 1000.0 * s.model_extent;  // beyond it the deformation is meaningless
    const bool sane = typed.allFinite() && (typed - s.model_box.center).cwiseAbs().maxCoeff() <= reach;
    if (changed && !sane) {
      // What the partly typed number moved ("5" of "5e9") goes back: the value refused is the
      // whole one.
      if (d.type_in_before.rows() == d.cage.rows() && d.type_in_before != d.cage) set_cage_positions(s, d.type_in_before);
      char text[128];
      std::snprintf(text, sizeof text, "a position more than %.3g from the model's centre (1000 times its size) is not applied", reach);
      s.error = text;
    }
    if (typing && !sane) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "too far: not applied");  // by the field
    if (changed && sane) {
      const Vec3 t = typed - c;
      Points p = d.cage;
      for (int i = 0; i < p.rows(); ++i)
        if (d.selected[size_t(i)]) p.row(i) += t.transpose();
      set_cage_positions(s, p);
    }
    if (ImGui::IsItemDeactivated() && d.type_in_before.rows() == d.cage.rows() && d.type_in_before != d.cage) {
      push_undo(s, d.type_in_before);
      set_cage_positions(s, d.cage, true);
    }
    if (nsel == 1) ImGui::Text("vertex %d selected (of %d)", first_selected(s), int(d.cage.rows()));
    else ImGui::Text("%d of %d vertices selected", nsel, int(d.cage.rows()));
  } else {
    ImGui::TextDisabled("click a cage vertex to select it (deform mode)");
  }
  ImGui::BeginDisabled(d.undo.empty());
  if (ImGui::Button("Undo")) undo_edit(s);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(d.redo.empty());
  if (ImGui::Button("Redo")) redo_edit(s);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(d.mode == CageMode::Edit);
  ImGui::BeginDisabled(d.mode != CageMode::Edit && d.rest && d.cage == d.rest->V);  // at rest already
  if (ImGui::Button("Reset to rest")) reset_to_rest(s);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  ImGui::SameLine();
  // Undo steps (a reset to rest is one too, and can be undone); "at rest" when nothing is moved.
  ImGui::TextDisabled("%d undo%s%s", int(d.undo.size()), d.undo.size() == 1 ? "" : "s", deform_edited(s) ? "" : ", at rest");
  if (ImGui::Button("Export model...")) ui.want_export_deformed = true;
  ImGui::SameLine();
  if (ImGui::Button("Export cage...")) ui.want_export_deformed_cage = true;
  if (ImGui::Button("Load deformed cage...")) ui.want_load_deformed = true;
  if (d.stats.drag_frames > 0) {
    ImGui::Text("last drag: frame %.1f ms (max %.1f)", d.stats.drag_frame_avg, d.stats.drag_frame_max);
    ImGui::Text("  update %.2f ms + upload %.2f ms", d.stats.update_avg, d.stats.upload_avg);
  }
}

// Edit mode's checks, the topology edits and the tools' options (both cage modes).
void edit_section(EditorState& s, PanelsUi& ui) {
  DeformState& d = s.deform;
  if (!deform_bound(s) || d.mode == CageMode::View) return;
  RestEditing& e = d.edit;
  if (d.mode == CageMode::Edit) {
    ImGui::PushTextWrapPos(0.0f);
    if (e.validity.valid())
      ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "cage at rest: %d vertices, every check passes", int(d.cage.rows()));
    else
      ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.2f, 1), "cage at rest FAILS: %s (%d faces shown)",
                         e.validity.summary().c_str(), int(e.validity.offending_faces().size()));
    ImGui::PopTextWrapPos();
    hook_item(ui, "validity_text");
  }
  if (ImGui::Button("Split / subdivide (W)")) topology_edit(s, EditOp::Kind::SplitEdge);
  wrapped_tooltip("Two selected vertices of an edge: a new vertex at its midpoint. Three of a face: one at its centroid.");
  ImGui::SameLine();
  if (ImGui::Button("Collapse (M)")) topology_edit(s, EditOp::Kind::CollapseEdge);
  wrapped_tooltip("Two selected vertices of an edge: the higher-numbered one merges into the other.");
  if (ImGui::Button("Delete (X)")) topology_edit(s, EditOp::Kind::DeleteVertex);
  wrapped_tooltip("The selected vertices go; each hole is filled from a neighbour.");
  ImGui::SameLine();
  if (ImGui::Button("Flip edge (T)")) topology_edit(s, EditOp::Kind::FlipEdge);
  bool mirror_on = d.mirror;
  bool mirror_changed = ImGui::Checkbox("mirror (Shift+M)", &mirror_on);
  if (mirror_changed) set_mirror(s, mirror_on);
  wrapped_tooltip("Edits are repeated on the mirror partners across the plane normal to the axis through the model "
                  "box's centre: the vertex nearest each one's mirror image, within 2% of the model's size (purple: "
                  "no partner).");
  for (int axis = 0; axis < 4; ++axis) {
    if (axis == 3 && !d.symmetry) break;  // known once mirroring was on
    ImGui::SameLine();
    const char* names[] = {"X##mirror", "Y##mirror", "Z##mirror", "model's##mirror"};
    mirror_changed |= ImGui::RadioButton(names[axis], &d.mirror_axis, axis);
  }
  if (mirror_changed) {
    s.cage_dirty = true;
    e.status = !d.mirror            ? std::string("mirror off")
               : d.mirror_axis == 3 ? "mirror on: the model's own plane"
                                    : std::string("mirror on (") + "XYZ"[d.mirror_axis] + ")";
  }
  if (d.symmetry)
    ImGui::TextDisabled("the model's plane: %s (mean %.4f of the diagonal)",
                        d.symmetry->symmetric ? "symmetric" : "not symmetric", d.symmetry->mean);
  if (d.mirror) {
    const std::vector<int> p = mirror_partners(d.cage, editor_mirror_plane(s), kMirrorTolerance * s.model_extent);
    const int unmatched = int(std::count(p.begin(), p.end(), -1));
    ImGui::TextDisabled("%d of %d vertices without a mirror partner", unmatched, int(p.size()));
  }
  if (ImGui::Button("Snap to model (Shift+S)")) snap_selection(s);
  wrapped_tooltip("The selected vertices onto the model's surface, at the clearance along its normal.");
  ImGui::SameLine();
  if (!(d.snap_clearance > 0.0)) d.snap_clearance = 0.01 * s.model_extent;
  float clearance = float(d.snap_clearance);
  ImGui::SetNextItemWidth(90);
  if (ImGui::DragFloat("clearance", &clearance, float(0.001 * s.model_extent), 0.0f, float(s.model_extent), "%.4g"))
    d.snap_clearance = std::max(0.0, double(clearance));
  if (ImGui::SmallButton("grow (=)")) change_selection(s, SelectionChange::Grow);
  ImGui::SameLine();
  if (ImGui::SmallButton("shrink (-)")) change_selection(s, SelectionChange::Shrink);
  ImGui::SameLine();
  if (ImGui::SmallButton("linked (L)")) change_selection(s, SelectionChange::Linked);
  if (ImGui::Checkbox("proportional (O)", &d.proportional) && d.proportional && !(d.radius > 0.0))
    d.radius = 0.2 * s.model_extent;
  if (d.proportional) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::Combo("##falloff", &d.falloff, "smooth\0linear\0sharp\0");
    float r = float(d.radius);
    ImGui::SetNextItemWidth(160);
    if (ImGui::DragFloat("radius (wheel in G/R/S)", &r, float(0.005 * s.model_extent), 0.0f, float(10 * s.model_extent), "%.4g"))
      d.radius = std::max(0.0, double(r));
  }
  if (!e.status.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", e.status.c_str());
    ImGui::PopTextWrapPos();
  }
}

void discard_dialog(EditorState& s, PanelsUi& ui) {
  DeformState& d = s.deform;
  if (d.ask_discard) {
    d.ask_discard = false;
    ImGui::OpenPopup("Discard unsaved work?");
    ui.discard_opened_frame = ImGui::GetFrameCount();
  }
  centre_next_dialog();
  if (!ImGui::BeginPopupModal("Discard unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "discard";
  // Keys count from the frame after the dialog opened: the Enter that submitted a path or a
  // voxel size (and so asked) must not also answer, throwing the edits away unseen.
  const bool keys = ImGui::GetFrameCount() > ui.discard_opened_frame;
  // With a project, what differs from it; else the cage edits and the keys not in their .json.
  const bool in_project = s.saved_project != nullptr;
  const bool edited = !in_project && deform_edited(s), unsaved_keys = !in_project && animation_unsaved(s);
  const int edits = int(d.undo.size());  // as the Deform panel counts
  ImGui::TextUnformatted("Going on throws this away:");
  if (in_project)
    for (const std::string& change : project_changes(*s.saved_project, current_project(s)))
      ImGui::BulletText("%s (since %s was saved)", change.c_str(), file_name(s.project_path).c_str());
  if (edited && d.rest_edited)
    ImGui::BulletText("the edited cage: %d vertices, edited at rest or in its topology (Export cage keeps it)",
                      int(d.rest ? d.rest->V.rows() : 0));
  if (edited) {
    if (edits > 0) ImGui::BulletText("the cage's pose: %d edit%s", edits, edits == 1 ? "" : "s");
    else ImGui::BulletText("the cage's pose (loaded so)");
    if (!d.exported_to.empty() && d.exported_cage.rows() == d.cage.rows() && d.exported_cage == d.cage)
      ImGui::TextDisabled("  this pose is exported: %s", d.exported_to.c_str());
    else
      ImGui::TextDisabled("  export the deformed model or cage to keep it");
  }
  if (unsaved_keys) {
    const int n = int(s.anim.animation.keys().size());
    ImGui::BulletText("the animation: %d key%s, not saved to %s.json", n, n == 1 ? "" : "s",
                      file_name(s.anim.file).c_str());
  }
  ImGui::TextDisabled("(A new model or a new cage replaces the cage and its animation; quitting ends them.)");
  if (s.project_path.empty()) ImGui::TextDisabled("File > Save project as (Ctrl+Shift+S) keeps all of it in one file.");
  auto go_on = [&]() {
    auto action = std::move(d.pending_discard);
    d.pending_discard = nullptr;
    d.undo.clear();
    d.redo.clear();
    if (deform_bound(s)) set_cage_positions(s, d.rest->V, true);
    ImGui::CloseCurrentPopup();
    if (action) action();
  };
  if (!s.project_path.empty()) {
    if (ImGui::Button("Save project, then go on")) {
      if (save_project_file(s, s.project_path).empty()) go_on();
      else d.pending_discard = nullptr, ImGui::CloseCurrentPopup();  // the error says why; nothing lost
    }
    hook_item(ui, "discard_save_project");
    ImGui::SameLine();
  } else if (unsaved_keys) {
    if (ImGui::Button("Save animation, then go on")) {
      save_animation_file(s);
      if (animation_unsaved(s)) {  // the save failed (its error is in the Animation panel): stay
        s.error = "the animation was not saved: " + s.anim.status;
        d.pending_discard = nullptr;
        ImGui::CloseCurrentPopup();
      } else {
        go_on();
      }
    }
    hook_item(ui, "discard_save");
    ImGui::SameLine();
  }
  if (ImGui::Button("Discard (Enter)") || (keys && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false)))
    go_on();
  ImGui::SameLine();
  if (ImGui::Button("Keep editing") || (keys && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))) {
    d.pending_discard = nullptr;
    s.params = d.params_committed;  // the parameters of the cage being edited
    s.preview.reset();
    s.voxels_dirty = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void side_panel(EditorState& s, PanelsUi& ui) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(ui.panel_width, vp->WorkSize.y), ImGuiCond_Always);
  ImGui::Begin("cagekit", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus);
  // Tab toggles deform mode: it must not also move the keyboard focus into a panel field.
  ImGui::PushAllowKeyboardFocus(false);
  ImGui::TextUnformatted(s.model ? file_name(s.model_path).c_str()
                         : s.load_job.busy() ? ("opening " + file_name(s.loading_path)).c_str()
                                             : "no model (File > Open)");
  if (s.model && !s.model_warning.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.75f, 0.3f, 1));
    text_wrapped("%s", s.model_warning.c_str());
    ImGui::PopStyleColor();
  }
  // Progress and errors first: they are what the user waits for. A fixed height (a long message
  // scrolls), so that a message coming or going does not move the controls under the mouse.
  ImGui::BeginChild("status", ImVec2(0, 4.0f * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y));
  if (s.load_job.busy()) {
    char overlay[160];
    std::snprintf(overlay, sizeof overlay, "%s %s %.0f%%", s.load_job.stage().c_str(), file_name(s.loading_path).c_str(),
                  100.0 * s.load_job.progress());
    ImGui::ProgressBar(float(s.load_job.progress()), ImVec2(ui.panel_width - 90, 0), overlay);
    ImGui::SameLine();
    if (ImGui::Button("Cancel##load")) s.load_job.cancel();
  }
  if (s.generation.busy()) {
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s %.0f%%", s.generation.stage().c_str(), 100.0 * s.generation.progress());
    ImGui::ProgressBar(float(s.generation.progress()), ImVec2(ui.panel_width - 90, 0), overlay);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) cancel_generation(s);
  } else if (s.result && s.error.empty()) {  // an error takes the area
    const ImVec4 colour = s.result->evaluation.checks.all_pass() ? ImVec4(0.35f, 0.85f, 0.4f, 1) : ImVec4(0.95f, 0.3f, 0.3f, 1);
    const char* what = deform_bound(s) && s.deform.source != "generated" ? "generated cage" : "cage ready";
    if (std::isfinite(s.result->evaluation.volume_ratio))
      text_colored_wrapped(colour, "%s: %d vertices, volume ratio %.3f, E_c %.3f", what, int(s.result->cage.V.rows()),
                           s.result->evaluation.volume_ratio, s.result->evaluation.quality);
    else  // no faces (a point cloud, drawn as its points): no volume to compare
      text_colored_wrapped(colour, "%s: %d vertices around the model's points (the model has no faces: no volume "
                           "ratio or E_c)", what, int(s.result->cage.V.rows()));
    if (!s.result->far_pieces.empty())  // where it is seen; the Cage section offers to drop them
      text_colored_wrapped(ImVec4(1.0f, 0.75f, 0.3f, 1), "%s (%s; see Cage)", far_pieces_text(s.result->far_pieces).c_str(),
                           s.result->far_pieces_dropped ? "not caged" : "caged too");
  }
  if (deform_bound(s) && s.deform.source != "generated")
    text_wrapped("editing the loaded cage %s: %d vertices", file_name(s.deform.source).c_str(), int(s.deform.cage.rows()));
  if (!s.error.empty()) {
    // The button first: after a long message it was below the area's fold.
    if (ImGui::SmallButton("dismiss")) s.error.clear();
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.42f, 0.38f, 1));
    text_wrapped("%s", s.error.c_str());
    ImGui::PopStyleColor();
    wrapped_tooltip(s.error);  // whole, where the status area cuts a long one
  } else if (!s.notice.empty()) {
    text_wrapped("%s", s.notice.c_str());
  }
  ImGui::EndChild();
  // Edit mode's section first (its checks and edits are what the user is at), else after Deform.
  const bool editing = deform_bound(s) && s.deform.mode == CageMode::Edit;
  if (editing && ImGui::CollapsingHeader("Edit cage", ImGuiTreeNodeFlags_DefaultOpen)) edit_section(s, ui);
  if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) layers_section(s, ui);
  if (ImGui::CollapsingHeader("Cage", ImGuiTreeNodeFlags_DefaultOpen)) cage_section(s, ui);
  if (ImGui::CollapsingHeader("Deform", ImGuiTreeNodeFlags_DefaultOpen)) deform_section(s, ui);
  if (!editing && deform_bound(s) && s.deform.mode == CageMode::Deform &&
      ImGui::CollapsingHeader("Edit cage", ImGuiTreeNodeFlags_DefaultOpen))
    edit_section(s, ui);
  if (deform_bound(s) && ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) animation_section(s, ui);
  if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) stats_section(s);
  ImGui::PopAllowKeyboardFocus();
  ImGui::End();
}

void open_dialog(EditorState& s, PanelsUi& ui) {
  // Requests: 0 open a model, 1 load (and bind) a cage, 2 load a deformed cage.
  int purpose = ui.want_open ? 0 : ui.want_load_cage ? 1 : ui.want_load_deformed ? 2 : -1;
  ui.want_open = ui.want_load_cage = ui.want_load_deformed = false;
  if (purpose == 2 && !deform_bound(s)) purpose = -1, s.error = "no bound cage yet to apply a deformed cage to";
  if (purpose == 1 && !s.model) purpose = -1, s.error = "open a model before loading a cage";
  if (purpose >= 0) {
    // A model: the open model's folder; a cage: the last export's folder (where a cage most
    // likely went), else the model's.
    const std::string model_dir = s.model_path.empty() ? std::string() : parent_dir(s.model_path);
    if (purpose > 0 && !ui.export_dir.empty()) ui.browse_dir = ui.export_dir;
    else if (!model_dir.empty()) ui.browse_dir = model_dir;
    else if (ui.browse_dir.empty()) ui.browse_dir = absolute_path(".");
    std::snprintf(ui.open_path, sizeof ui.open_path, "%s/", ui.browse_dir.c_str());
    ui.browse_purpose = purpose;
    ui.dialog_error.clear();
    ImGui::OpenPopup("###Open mesh");
  }
  centre_next_dialog(640, 460);
  const char* titles[] = {"Open mesh###Open mesh", "Load cage (closed triangle mesh) and bind it###Open mesh",
                          "Load deformed cage (same vertices and faces as the bound cage)###Open mesh"};
  if (!ImGui::BeginPopupModal(titles[std::clamp(ui.browse_purpose, 0, 2)], nullptr)) return;
  ui.dialog = ui.browse_purpose == 0 ? "open" : ui.browse_purpose == 1 ? "load_cage" : "load_deformed";
  bool open = false;
  if (ImGui::IsWindowAppearing() || ui.refocus_path) focus_path_field(ui);
  ImGui::SetNextItemWidth(-70);
  if (path_field("##path", ui.open_path, sizeof ui.open_path, ui)) open = true;
  // The list follows the typed path: its folder part (once it names a folder) and, after the
  // last '/', the start of a name (only the entries beginning with it are listed).
  const std::string typed = ui.open_path;
  const size_t slash = typed.rfind('/');
  const std::string name_start = slash == std::string::npos ? typed : typed.substr(slash + 1);
  if (slash != std::string::npos) {
    const std::string typed_dir = parent_dir(typed.substr(0, slash + 1));  // "/a/b/" -> "/a/b"
    std::error_code ec;
    if (typed_dir != ui.browse_dir && std::filesystem::is_directory(typed_dir, ec)) ui.browse_dir = typed_dir;
  }
  if (ImGui::IsWindowAppearing() || ui.listing_dir != ui.browse_dir) {
    ui.listing = list_mesh_dir(ui.browse_dir);
    ui.listing_dir = ui.browse_dir;
  }
  ImGui::SameLine();
  if (ImGui::Button("Open")) open = true;
  ImGui::TextDisabled("%s  (OBJ, OFF, PLY, STL)", ui.browse_dir.c_str());
  if (!ui.dialog_error.empty()) dialog_error(ui.dialog_error);  // above the list: below it, it was cut off
  ImGui::BeginChild("files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  if (ImGui::Selectable("../")) {
    ui.browse_dir = parent_dir(ui.browse_dir + "/.");
    std::snprintf(ui.open_path, sizeof ui.open_path, "%s/", ui.browse_dir.c_str());
  }
  int listed = 0;
  std::string only_match;  // the one entry listed, as a path ("/" after a folder)
  for (const DirEntry& e : ui.listing) {
    if (e.name.compare(0, name_start.size(), name_start) != 0) continue;
    only_match = ++listed == 1 ? ui.browse_dir + "/" + e.name + (e.is_dir ? "/" : "") : std::string();
    const std::string label = e.is_dir ? e.name + "/" : e.name;
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups)) {
      const std::string full = ui.browse_dir + "/" + e.name;
      if (e.is_dir) {
        ui.browse_dir = absolute_path(full);
        std::snprintf(ui.open_path, sizeof ui.open_path, "%s/", ui.browse_dir.c_str());
      } else {
        std::snprintf(ui.open_path, sizeof ui.open_path, "%s", full.c_str());
        if (ImGui::IsMouseDoubleClicked(0)) open = true;
      }
    }
  }
  if (listed == 0 && !ui.listing.empty()) ImGui::TextDisabled("no folder or mesh file here starts with '%s'", name_start.c_str());
  ImGui::EndChild();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  if (open) {
    // The dialog's own failures stay in the dialog (the panel keeps what it showed before).
    std::string path = ui.open_path;
    const std::string error_before = s.error;
    ui.dialog_error.clear();
    // The start of a name that only one entry has: that entry.
    std::error_code ec;
    if (!name_start.empty() && !only_match.empty() && !std::filesystem::exists(path, ec)) {
      path = only_match;
      std::snprintf(ui.open_path, sizeof ui.open_path, "%s", path.c_str());
    }
    if (!path.empty() && path.back() != '/' && std::filesystem::is_directory(path, ec)) path += '/';  // a folder: go in
    if (!path.empty() && path.back() == '/') {
      if (std::filesystem::is_directory(path, ec)) ui.browse_dir = parent_dir(path);
      else ui.dialog_error = "no folder '" + path + "'";
      std::snprintf(ui.open_path, sizeof ui.open_path, "%s", path.c_str());
      ui.refocus_path = true;
    } else if (ui.browse_purpose == 0 ? open_path(s, path)
               : ui.browse_purpose == 1 ? load_cage_file(s, path).empty()
                                        : load_deformed_cage(s, path).empty()) {
      ui.browse_dir = parent_dir(path);
      ImGui::CloseCurrentPopup();
    } else {
      ui.dialog_error = s.error;
      s.error = error_before;
      ui.refocus_path = true;
    }
  }
  ImGui::EndPopup();
}

void export_dialog(EditorState& s, PanelsUi& ui) {
  if (ui.want_export || ui.want_export_deformed || ui.want_export_deformed_cage) {
    const int target = ui.want_export_deformed ? 1 : ui.want_export_deformed_cage ? 2 : 0;
    ui.want_export = ui.want_export_deformed = ui.want_export_deformed_cage = false;
    if (target == 0 ? s.result != nullptr : deform_bound(s)) {
      ui.export_target = target;
      ui.dialog_error.clear();
      ui.overwrite_confirmed.clear();
      // The folder of the last export, else the model's when it is writable (a data folder may
      // not be), else the working folder; the model's name.
      std::string base = s.model_path.empty() ? std::string("cage") : replace_extension(s.model_path, "");
      // The last export's folder, else the working folder (the model's may be a source tree or a
      // read-only data folder).
      std::string dir = ui.export_dir;
      std::error_code ec;
      if (dir.empty()) dir = std::filesystem::current_path(ec).string();
      if (!dir.empty()) base = dir + "/" + std::filesystem::path(base).filename().string();
      std::snprintf(ui.export_path, sizeof ui.export_path, "%s%s%s", base.c_str(), kExportSuffix[target], kFormatExt[ui.export_format]);
      ImGui::OpenPopup("###Export cage");
    } else {
      s.error = target == 0 ? "no cage to export yet" : "nothing deformed yet: the model is not bound to a cage";
    }
  }
  const char* titles[] = {"Export cage###Export cage", "Export deformed model###Export cage",
                          "Export deformed cage###Export cage"};
  centre_next_dialog();
  if (!ImGui::BeginPopupModal(titles[std::clamp(ui.export_target, 0, 2)], nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "export";
  bool go = false;
  if (ImGui::IsWindowAppearing() || ui.refocus_path) focus_path_field(ui);
  ImGui::SetNextItemWidth(480);
  if (path_field("##export", ui.export_path, sizeof ui.export_path, ui)) go = true;
  // The format follows a typed extension (the file's extension decides what is written).
  const std::string typed = std::filesystem::path(ui.export_path).extension().string();
  for (int f = 0; f < 4; ++f)
    if (strcasecmp(typed.c_str(), kFormatExt[f]) == 0) ui.export_format = f;
  ImGui::SetNextItemWidth(100);
  if (ImGui::Combo("format", &ui.export_format, kFormats, 4)) {
    const std::string p = replace_extension(ui.export_path, kFormatExt[ui.export_format]);
    std::snprintf(ui.export_path, sizeof ui.export_path, "%s", p.c_str());
    ui.refocus_path = true;  // Enter exports, as before the combo took the keyboard
  }
  if (deform_bound(s)) {
    const char* targets[] = {"generated cage", "deformed model", "deformed cage"};
    ImGui::SameLine();
    ImGui::SetNextItemWidth(160);
    const int before = ui.export_target;
    if (ImGui::Combo("what", &ui.export_target, targets, 3)) ui.refocus_path = true;
    if (ui.export_target != before) {
      // The suggested name follows: "cow_cage.obj" becomes "cow_deformed.obj".
      const std::filesystem::path p(ui.export_path);
      std::string stem = p.stem().string();
      const std::string old_suffix = kExportSuffix[before];
      if (stem.size() >= old_suffix.size() && stem.compare(stem.size() - old_suffix.size(), old_suffix.size(), old_suffix) == 0) {
        stem = stem.substr(0, stem.size() - old_suffix.size()) + kExportSuffix[ui.export_target];
        const std::string renamed = (p.parent_path() / (stem + p.extension().string())).string();
        std::snprintf(ui.export_path, sizeof ui.export_path, "%s", renamed.c_str());
      }
    }
  }
  if (ImGui::Button("Export")) go = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  if (go && refused_as_folder(ui.export_path, ui)) go = false;
  if (go && std::filesystem::path(ui.export_path).extension().empty()) {  // no extension: the chosen format's
    const std::string p = std::string(ui.export_path) + kFormatExt[ui.export_format];
    std::snprintf(ui.export_path, sizeof ui.export_path, "%s", p.c_str());
  }
  // An existing file is replaced only when asked twice for the same path and the same content
  // (a warning given for the generated cage does not hold once "what" says deformed cage).
  const std::string confirm_key = std::string(ui.export_path) + '\n' + std::to_string(ui.export_target);
  if (!ui.overwrite_confirmed.empty() && ui.overwrite_confirmed != confirm_key) {
    ui.overwrite_confirmed.clear();
    ui.dialog_error.clear();  // the warning about the other path or content
  }
  std::error_code ec;
  if (go && !s.model_path.empty() && same_file(ui.export_path, s.model_path)) {  // the model would be lost
    ui.dialog_error = std::string("'") + ui.export_path + "' is the open model's file: give the export another name";
    ui.refocus_path = true;
    go = false;
  }
  if (go && std::filesystem::exists(ui.export_path, ec) && ui.overwrite_confirmed != confirm_key) {
    ui.overwrite_confirmed = confirm_key;
    ui.dialog_error = std::string("'") + ui.export_path + "' exists: Export again (Enter) to replace it";
    ui.refocus_path = true;
    go = false;
  }
  const auto run = [&]() {
    if (ui.export_target == 1) return export_deformed_model(s, ui.export_path);
    if (ui.export_target == 2) return export_deformed_cage(s, ui.export_path);
    return export_cage(s, ui.export_path);
  };
  if (go) {
    const std::string error_before = s.error;
    const std::string error = run();
    if (error.empty()) {
      s.error.clear();  // about earlier work
      s.notice = std::string("exported ") + ui.export_path + (ui.export_target == 0 ? export_verdict(s) : "");
      ui.export_dir = parent_dir(ui.export_path);
      ImGui::CloseCurrentPopup();
    } else {
      ui.dialog_error = error;
      s.error = error_before;  // the dialog's own failure stays in the dialog
      ui.refocus_path = true;
    }
  }
  if (!ui.dialog_error.empty()) dialog_error(ui.dialog_error);
  ImGui::EndPopup();
}

// File > Save project as (Ctrl+Shift+S; Ctrl+S without a project yet): a path, .cagekit.
void project_dialog(EditorState& s, PanelsUi& ui) {
  if (ui.want_save_project && !s.project_path.empty()) {  // Ctrl+S with a project: saved at once
    ui.want_save_project = false;
    save_project_file(s, s.project_path);
  }
  if (ui.want_save_project || ui.want_save_project_as) {
    ui.want_save_project = ui.want_save_project_as = false;
    if (s.model) {
      // The project's path, else next to the last export or in the working folder, as exports.
      std::string base = s.project_path;
      if (base.empty()) {
        std::error_code ec;
        const std::string dir = !ui.export_dir.empty() ? ui.export_dir : std::filesystem::current_path(ec).string();
        base = dir + "/" + std::filesystem::path(replace_extension(s.model_path, "")).filename().string() + ".cagekit";
      }
      std::snprintf(ui.project_path, sizeof ui.project_path, "%s", base.c_str());
      ui.dialog_error.clear();
      ui.overwrite_confirmed.clear();
      ImGui::OpenPopup("Save project");
    }
  }
  centre_next_dialog();
  if (!ImGui::BeginPopupModal("Save project", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "project";
  bool go = false;
  if (ImGui::IsWindowAppearing() || ui.refocus_path) focus_path_field(ui);
  ImGui::SetNextItemWidth(480);
  if (path_field("##project", ui.project_path, sizeof ui.project_path, ui)) go = true;
  ImGui::TextDisabled("the model's path, the settings, the cage with its edits, the pose, the keys and the view");
  if (ImGui::Button("Save")) go = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  if (go && refused_as_folder(ui.project_path, ui)) go = false;
  if (go && std::filesystem::path(ui.project_path).extension() != ".cagekit") {
    const std::string p = std::string(ui.project_path) + ".cagekit";
    std::snprintf(ui.project_path, sizeof ui.project_path, "%s", p.c_str());
  }
  std::error_code ec;
  if (go && std::filesystem::exists(ui.project_path, ec) && ui.overwrite_confirmed != ui.project_path &&
      absolute_path(ui.project_path) != s.project_path) {
    ui.overwrite_confirmed = ui.project_path;
    ui.dialog_error = std::string("'") + ui.project_path + "' exists: Save again (Enter) to replace it";
    ui.refocus_path = true;
    go = false;
  }
  if (go) {
    const std::string error = save_project_file(s, ui.project_path);
    if (error.empty()) ImGui::CloseCurrentPopup();
    else ui.dialog_error = error, ui.refocus_path = true;
  }
  if (!ui.dialog_error.empty()) dialog_error(ui.dialog_error);
  ImGui::EndPopup();
}

// At start, after a session that ended without quitting: restore its unsaved work?
void restore_dialog(EditorState& s, PanelsUi& ui) {
  if (ui.want_restore) {
    ui.want_restore = false;
    ImGui::OpenPopup("Restore unsaved work?");
  }
  centre_next_dialog();
  if (!ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "restore";
  ImGui::Text("The last session ended without quitting; its unsaved work was saved at %s.", ui.restore_time.c_str());
  ImGui::TextDisabled("Restore opens it (its model, cage, pose, keys and settings), unsaved.");
  if (ImGui::Button("Restore (Enter)") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false)) {
    ImGui::CloseCurrentPopup();
    restore_autosave(s);
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard it") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    ImGui::CloseCurrentPopup();
    discard_autosave();
  }
  ImGui::EndPopup();
}

void screenshot_dialog(PanelsUi& ui) {
  if (ui.want_screenshot) {
    ui.want_screenshot = false;
    const std::string absolute = absolute_path(ui.shot_path);  // where it goes, shown
    std::snprintf(ui.shot_path, sizeof ui.shot_path, "%s", absolute.c_str());
    ui.dialog_error.clear();
    ui.overwrite_confirmed.clear();
    ImGui::OpenPopup("Save screenshot");
  }
  centre_next_dialog();
  if (!ImGui::BeginPopupModal("Save screenshot", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "screenshot";
  bool go = false;
  if (ImGui::IsWindowAppearing() || ui.refocus_path) focus_path_field(ui);
  ImGui::SetNextItemWidth(480);
  if (path_field("##shot", ui.shot_path, sizeof ui.shot_path, ui)) go = true;
  ImGui::Checkbox("include the panels", &ui.shot_with_panels);
  if (ImGui::Button("Save PNG")) go = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  if (go && refused_as_folder(ui.shot_path, ui)) go = false;
  if (go && std::filesystem::path(ui.shot_path).extension().empty()) {
    const std::string p = std::string(ui.shot_path) + ".png";
    std::snprintf(ui.shot_path, sizeof ui.shot_path, "%s", p.c_str());
  }
  if (go && strcasecmp(std::filesystem::path(ui.shot_path).extension().string().c_str(), ".png") != 0) {
    ui.dialog_error = "screenshots are PNG files: end the name with .png";
    ui.refocus_path = true;
    go = false;
  }
  // As Export: an existing file is replaced only when asked twice; a bad folder is said here.
  if (ui.overwrite_confirmed != ui.shot_path) ui.overwrite_confirmed.clear();
  std::error_code ec;
  if (go && std::filesystem::exists(ui.shot_path, ec) && ui.overwrite_confirmed != ui.shot_path) {
    ui.overwrite_confirmed = ui.shot_path;
    ui.dialog_error = std::string("'") + ui.shot_path + "' exists: Save again (Enter) to replace it";
    ui.refocus_path = true;
    go = false;
  }
  if (go) {
    try {
      check_writable(ui.shot_path);
      ui.screenshot_request = ui.shot_path;
      ui.screenshot_request_panels = ui.shot_with_panels;
      ImGui::CloseCurrentPopup();
    } catch (const std::exception& e) {
      ui.dialog_error = e.what();
      ui.refocus_path = true;
    }
  }
  if (!ui.dialog_error.empty()) dialog_error(ui.dialog_error);
  ImGui::EndPopup();
}

// Edit > Preferences: how the mouse moves the camera and which axis is up; each change is saved.
void preferences_window(EditorState& s, PanelsUi& ui) {
  if (ui.want_preferences) {
    ui.want_preferences = false;
    ImGui::OpenPopup("Preferences");
  }
  centre_next_dialog();
  if (!ImGui::BeginPopupModal("Preferences", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.dialog = "preferences";
  Preferences& p = s.prefs;
  bool changed = false;
  ImGui::TextUnformatted("Navigation");
  changed |= ImGui::RadioButton("Blender: middle drag orbits, Shift+middle pans, Ctrl+middle zooms;\n"
                                "left click and drag select, in every mode",
                                &ui.navigation_choice, 0);
  changed |= ImGui::RadioButton("Classic: left drag orbits and Shift+left or middle pans;\n"
                                "in deform mode left selects and middle pans",
                                &ui.navigation_choice, 1);
  ui.hook_items["classic_radio"] = glm::vec2(ImGui::GetItemRectMin().x + 8.0f, centre_of_item().y);  // its circle
  ImGui::TextDisabled("In both: Alt+left drag orbits, Alt+Shift+left pans, the wheel zooms.");
  ImGui::Separator();
  ImGui::TextUnformatted("Up axis of the models (View > Z up sets one model's)");
  int up = s.camera.z_up ? 1 : 0;
  bool up_changed = ImGui::RadioButton("Y up", &up, 0);
  ImGui::SameLine();
  up_changed |= ImGui::RadioButton("Z up (front view from -Y)", &up, 1);
  if (up_changed) {
    s.camera.z_up = up == 1;
    changed = true;
  }
  if (changed) {
    p.classic_navigation = ui.navigation_choice == 1;
    p.z_up = s.camera.z_up;
    save_preferences(p);
    if (up_changed) remember_z_up(s.model_path, s.camera.z_up);
  }
  if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void shortcuts_window(PanelsUi& ui) {
  if (ui.want_shortcuts) {
    ui.want_shortcuts = false;
    ImGui::OpenPopup("Shortcuts");
  }
  centre_next_dialog();
  if (ImGui::BeginPopupModal("Shortcuts", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ui.dialog = "shortcuts";
    ImGui::TextUnformatted(kShortcutsText);
    if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace

// A strip just right of the side panel: dragging it resizes the panel (the width is remembered).
void panel_splitter(EditorState& s, PanelsUi& ui) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  constexpr float kStrip = 6.0f;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + ui.panel_width, vp->WorkPos.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kStrip, vp->WorkSize.y), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##panel splitter", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                                ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
  ImGui::InvisibleButton("##resize", ImVec2(kStrip, vp->WorkSize.y));
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (ImGui::IsItemActive())
    ui.panel_width = std::clamp(ImGui::GetIO().MousePos.x - vp->WorkPos.x - 0.5f * kStrip, kMinPanelWidth,
                                std::max(kMinPanelWidth, 0.7f * vp->WorkSize.x));
  if (ImGui::IsItemDeactivated()) {
    s.prefs.panel_width = ui.panel_width;
    save_preferences(s.prefs);
  }
  ui.splitter_x = vp->WorkPos.x + ui.panel_width + 0.5f * kStrip;
  ImGui::End();
  ImGui::PopStyleVar();
}

void draw_panels(EditorState& s, PanelsUi& ui) {
  ui.dialog.clear();
  menu_bar(s, ui);
  if (!ui.panel_hidden) side_panel(s, ui), panel_splitter(s, ui);
  open_dialog(s, ui);
  export_dialog(s, ui);
  screenshot_dialog(ui);
  project_dialog(s, ui);
  restore_dialog(s, ui);
  shortcuts_window(ui);
  preferences_window(s, ui);
  discard_dialog(s, ui);
}

}  // namespace cagekit::editor
