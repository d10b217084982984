// cagekit: the editor. A GLFW + Dear ImGui + OpenGL 3.3 core program following imgui's
// example_glfw_opengl3 loop: poll, new frame, panels, render, swap. Usage: see kUsage.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes an open menu
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <string>
#include <vector>

#include "app/editor_actions.hpp"
#include "app/editor_deform.hpp"
#include "app/editor_edit.hpp"
#include "app/editor_project.hpp"
#include "app/editor_files.hpp"
#include "app/editor_animation.hpp"
#include "app/editor_panels.hpp"
#include "app/editor_scene.hpp"
#include "app/editor_state.hpp"
#include "core/mesh/mesh_io.hpp"

namespace {

using namespace cagekit;
using namespace cagekit::editor;

const char* kUsage =
    "usage: cagekit [MESH] [options]\n"
    "  MESH                 OBJ, OFF, PLY or STL file (default: assets/creature.off)\n"
    "  --voxel-size S       fixed voxel size instead of the automatic one\n"
    "  --layers L1,L2,...   layers shown: model wireframe voxels surface inner outer groups broad\n"
    "                       narrow obbs initial cage cage-faces cage-edges cage-vertices\n"
    "  --view front|side|top|back|bottom  camera preset\n"
    "  --size WxH           window size (default 1280x800)\n"
    "  --slice A:LO:HI      show only voxels with LO <= cell[A] <= HI (A: i, j or k; grid indices)\n"
    "  --screenshot OUT.png wait for the cage, save the viewport and exit (1 if generation failed)\n"
    "  --screenshot-panels  the screenshot includes the panels\n"
    "  --export-cage OUT    wait for the cage, export it (format from the extension) and exit\n"
    "  --ui-state FILE      keep FILE up to date with the UI state for tests driving it with X events:\n"
    "                       frame, voxel_slider X0 X1 Y, status, dialog, generations, previews\n"
    "  --verbose            print timings to stderr\n";

struct Options {
  std::string slice, mesh, screenshot, export_cage, layers, view, ui_state;
  double voxel_size = 0.0;
  int width = 1280, height = 800;
  bool screenshot_panels = false, verbose = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "cagekit: %s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--screenshot") o.screenshot = value();
    else if (a == "--screenshot-panels") o.screenshot_panels = true;
    else if (a == "--export-cage") o.export_cage = value();
    else if (a == "--layers") o.layers = value();
    else if (a == "--view") o.view = value();
    else if (a == "--ui-state") o.ui_state = value();
    else if (a == "--verbose") o.verbose = true;
    else if (a == "--slice") o.slice = value();
    else if (a == "--voxel-size") {
      const char* v = value();
      char* end = nullptr;
      o.voxel_size = std::strtod(v, &end);
      if (end == v || *end || !(o.voxel_size > 0)) {
        std::fprintf(stderr, "cagekit: --voxel-size needs a positive number, got '%s'\n", v);
        return false;
      }
    } else if (a == "--size") {
      if (std::sscanf(value(), "%dx%d", &o.width, &o.height) != 2 || o.width < 200 || o.height < 200) {
        std::fprintf(stderr, "cagekit: --size needs WxH, at least 200x200\n");
        return false;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "cagekit: unknown option %s\n%s", a.c_str(), kUsage);
      return false;
    } else if (o.mesh.empty()) o.mesh = a;
    else {
      std::fprintf(stderr, "cagekit: one mesh at a time (got %s and %s)\n", o.mesh.c_str(), a.c_str());
      return false;
    }
  }
  return true;
}

std::vector<std::string> g_dropped;  // filled by the GLFW drop callback, consumed by the loop

// Frames still to draw after the last input. An idle editor waits for input instead of
// redrawing (it used a whole core doing nothing); a few frames after each event let Dear ImGui
// settle (hover, popups opening).
constexpr int kFramesAfterInput = 6;
int g_frames_to_draw = kFramesAfterInput;
void on_input() { g_frames_to_draw = kFramesAfterInput; }

void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
  on_input();
}
// The cursor as the events left it (X11's glfwGetCursorPos asks the server for where it is now:
// a press followed at once by a move was taken where the move ended, and a fast drag on a cage
// vertex missed it).
glm::dvec2 g_cursor(0.0);
bool g_cursor_seen = false;
void on_cursor(GLFWwindow*, double x, double y) {
  g_cursor = glm::dvec2(x, y), g_cursor_seen = true;
  on_input();
}
void on_scroll(GLFWwindow*, double, double) { on_input(); }
void on_refresh(GLFWwindow*) { on_input(); }

// Key presses since the last frame. ImGui 1.86 keeps only key-down state per frame, so a press
// and release between two (slow, software-rendered) frames would be lost; shortcuts read this.
struct KeyPress {
  int key, mods;
};
std::vector<KeyPress> g_key_presses;
KeyPress g_last_key{0, 0};  // the test hook's last_key line

// Key and character events for Dear ImGui, handed over in order, a frame apart where ImGui
// 1.86 would lose them or take them out of order: it samples key state once a frame (a press and
// release within one frame never reached text fields: Ctrl+A, End, Enter were lost to fast
// typing and xdotool), and within a frame a text field takes characters before keys (typed text
// went in before the Ctrl+A that came first). So a key other than a plain printable one changes
// at most once a frame, and characters wait for the next frame after such a key press.
struct InputEvent {
  bool is_char;
  int key, scancode, action, mods;  // key events
  unsigned int codepoint;           // characters
};
std::deque<InputEvent> g_imgui_input;  // not yet handed to ImGui
std::vector<int> g_keys_changed;      // such keys ImGui saw change since this frame began
bool g_key_pressed_this_frame = false;

bool g_hold_input = false;  // a path field is about to take the keyboard: input waits for it

bool is_modifier(int key) { return key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER; }

void hand_input_to_imgui(GLFWwindow* w) {
  while (!g_hold_input && !g_imgui_input.empty()) {
    const InputEvent e = g_imgui_input.front();
    if (e.is_char) {
      if (g_key_pressed_this_frame) break;
      g_imgui_input.pop_front();
      ImGui_ImplGlfw_CharCallback(w, e.codepoint);
      continue;
    }
    const bool plain_text = e.key >= GLFW_KEY_SPACE && e.key <= GLFW_KEY_GRAVE_ACCENT &&
                            !(e.mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER));
    if (!plain_text && e.action != GLFW_REPEAT) {
      if (std::find(g_keys_changed.begin(), g_keys_changed.end(), e.key) != g_keys_changed.end()) break;
      // A modifier let go right after a key (Ctrl up before A up, as fast typing and xdotool
      // do) waits a frame: ImGui must see the key with its modifier down.
      if (e.action == GLFW_RELEASE && is_modifier(e.key) && g_key_pressed_this_frame) break;
      g_keys_changed.push_back(e.key);
      if (e.action == GLFW_PRESS && !is_modifier(e.key)) g_key_pressed_this_frame = true;
    }
    g_imgui_input.pop_front();
    ImGui_ImplGlfw_KeyCallback(w, e.key, e.scancode, e.action, e.mods);
  }
}

// Installed after ImGui's backend, replacing its key and character callbacks (called from
// hand_input_to_imgui).
void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (action == GLFW_PRESS) g_key_presses.push_back({key, mods}), g_last_key = {key, mods};
  g_imgui_input.push_back({false, key, scancode, action, mods, 0});
  hand_input_to_imgui(w);
  on_input();
}
void on_char(GLFWwindow* w, unsigned int c) {
  g_imgui_input.push_back({true, 0, 0, 0, 0, c});
  hand_input_to_imgui(w);
  on_input();
}

// At the start of a frame: ImGui has seen the last one, so waiting events may go.
void begin_frame_input(GLFWwindow* w) {
  g_keys_changed.clear();
  g_key_pressed_this_frame = false;
  hand_input_to_imgui(w);
}

// Mouse button events since the last frame, with the cursor where they happened: a click that
// goes down and up between two slow frames still selects (ImGui samples the state per frame).
struct MouseEvent {
  int button, action, mods;
  glm::vec2 pos;
};
std::vector<MouseEvent> g_mouse_events;

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  if (!g_cursor_seen) glfwGetCursorPos(w, &g_cursor.x, &g_cursor.y);
  g_mouse_events.push_back({button, action, mods, glm::vec2(g_cursor)});
  on_input();
}

void on_glfw_error(int code, const char* text) { std::fprintf(stderr, "cagekit: GLFW %d: %s\n", code, text); }

// Reads the framebuffer rectangle (origin bottom-left, pixels) and writes a PNG, atomically
// (temporary sibling + rename). Returns "" or what went wrong.
std::string save_png(const std::string& path, int x, int y, int w, int h) {
  if (w <= 0 || h <= 0) return "cannot write " + path + ": the window has no pixels";
  std::vector<unsigned char> px(size_t(w) * size_t(h) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(x, y, w, h, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  std::vector<unsigned char> flipped(px.size());
  const size_t row = size_t(w) * 3;
  for (int r = 0; r < h; ++r) std::memcpy(&flipped[size_t(r) * row], &px[size_t(h - 1 - r) * row], row);
  std::string png;
  auto append = [](void* to, void* data, int size) { static_cast<std::string*>(to)->append(static_cast<const char*>(data), size_t(size)); };
  if (!stbi_write_png_to_func(append, &png, w, h, 3, flipped.data(), int(row))) return "cannot encode the PNG";
  try {
    write_file_atomically(path, png);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The camera's mouse gestures (Edit > Preferences > Navigation).
// Blender (the default), in every mode: middle drag orbits, Shift+middle pans, Ctrl+middle
// zooms, the wheel zooms; the left button is the cage's (select, drag, box select).
// Classic: outside deform mode left drag orbits and Shift+left or middle pans; in deform mode
// middle pans. In both, Alt+left orbits and Alt+Shift+left pans (for a mouse without a middle
// button), unless a cage gesture holds the left button.
void navigate(EditorState& s, bool deforming, float viewport_h) {
  const ImGuiIO& io = ImGui::GetIO();
  // Motion that came in the frame a button went down happened before the press: no drag yet (a
  // middle click right after a 200 px move turned the view 90 degrees).
  const bool pressed_now = ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  const ImVec2 d = pressed_now ? ImVec2(0.0f, 0.0f) : io.MouseDelta;
  const bool middle = ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f);
  const bool left = ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) &&
                    !(deforming && (s.deform.gesture != CageGesture::None || s.deform.tool != CageTool::None));
  bool orbit = false, pan = false, zoom = false;
  if (left && io.KeyAlt) {
    (io.KeyShift ? pan : orbit) = true;
  } else if (!s.prefs.classic_navigation) {
    if (middle) (io.KeyShift ? pan : io.KeyCtrl ? zoom : orbit) = true;
  } else if (deforming) {
    pan = middle;
  } else {
    pan = middle || (left && io.KeyShift);
    orbit = left && !io.KeyShift;
  }
  if (pan) s.camera.pan(d.x, d.y, viewport_h);
  else if (orbit) s.camera.orbit(d.x, d.y);
  else if (zoom && d.y != 0.0f) s.camera.zoom(-d.y / 20.0f);
  if (io.MouseWheel != 0.0f && !io.WantCaptureMouse && !proportional_wheel(s, io.MouseWheel))
    s.camera.zoom(io.MouseWheel);
}

// Keys and mouse for the viewport; only when ImGui does not want them.
void handle_input(EditorState& s, PanelsUi& ui, float viewport_h) {
  ImGuiIO& io = ImGui::GetIO();
  // G, R and S start from where the mouse is now (a key right after a move came with the
  // previous frame's position, and the selection jumped by the move).
  if (s.deform.mode != CageMode::View && deform_bound(s) && !deform_dragging(s)) s.deform.mouse = glm::vec2(io.MousePos.x, io.MousePos.y);
  // Application shortcuts work even when a text field has focus.
  for (const KeyPress& k : g_key_presses) {
    const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
    if (ctrl && k.key == GLFW_KEY_O) ui.want_open = true;
    if (ctrl && k.key == GLFW_KEY_E) ui.want_export = true;
    if (ctrl && k.key == GLFW_KEY_Q) request_quit(s);
    if (ctrl && k.key == GLFW_KEY_S) ((k.mods & GLFW_MOD_SHIFT) ? ui.want_save_project_as : ui.want_save_project) = true;
    if (ctrl && !io.WantCaptureKeyboard) {  // opposite views, as in Blender
      if (k.key == GLFW_KEY_1) s.camera.set_view(render::ViewPreset::Back);
      if (k.key == GLFW_KEY_3) s.camera.set_view(render::ViewPreset::OtherSide);
      if (k.key == GLFW_KEY_7) s.camera.set_view(render::ViewPreset::Bottom);
    }
    if (k.key == GLFW_KEY_F12) ui.want_screenshot = true;
    const bool shift = (k.mods & GLFW_MOD_SHIFT) != 0;
    // A dialog asked for by an earlier key of this batch opens next frame: the keys after it
    // (typed at once, for its path field) are not viewport keys.
    const bool dialog_asked = ui.want_open || ui.want_export || ui.want_export_deformed || ui.want_export_deformed_cage ||
                              ui.want_save_project || ui.want_save_project_as ||
                              ui.want_load_cage || ui.want_load_deformed || ui.want_screenshot;
    const bool open_popup = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId);
    const bool popup = dialog_asked || open_popup;
    const bool alt = (k.mods & GLFW_MOD_ALT) != 0;
    if (ctrl && shift && k.key == GLFW_KEY_E) ui.want_export = false, ui.want_export_deformed = true;
    if (ctrl && alt && k.key == GLFW_KEY_E) ui.want_export = false, ui.want_export_deformed_cage = true;
    if (ctrl && shift && k.key == GLFW_KEY_L) ui.want_load_deformed = true;
    if (ctrl && !shift && k.key == GLFW_KEY_L) ui.want_load_cage = true;
    if (ctrl && !io.WantCaptureKeyboard && !popup) {  // cage edits, in any mode
      if (k.key == GLFW_KEY_Z && !shift) undo_edit(s);
      if ((k.key == GLFW_KEY_Z && shift) || k.key == GLFW_KEY_Y) redo_edit(s);
      if (k.key == GLFW_KEY_R) reset_to_rest(s);
    }
    // Esc closes an open menu or combo list (ImGui 1.86 does so only with keyboard navigation
    // on, which would take the arrow keys); the dialogs handle Esc themselves.
    if (open_popup && k.key == GLFW_KEY_ESCAPE && ui.dialog.empty()) ImGui::ClosePopupToLevel(0, true);
    if (io.WantCaptureKeyboard || ctrl || popup) continue;
    if (k.key == GLFW_KEY_TAB) {  // Deform mode on and off; in Edit mode, back to Deform mode
      cancel_cage_transform(s);
      if (s.deform.mode == CageMode::Edit) leave_edit_mode(s);
      else s.deform.mode = s.deform.mode == CageMode::View ? CageMode::Deform : CageMode::View;
      continue;
    }
    if (k.key == GLFW_KEY_E && !alt && !shift) {  // Edit mode on and off
      toggle_edit_mode(s);
      continue;
    }
    const CageMode mode = s.deform.mode;
    if (mode != CageMode::View &&
        (edit_key(s, k.key, k.mods) || deform_key(s, k.key, k.mods) ||
         (mode == CageMode::Deform && animation_key(s, k.key, k.mods))))
      continue;
    LayerToggles& l = s.layers;
    // One meaning per key in both modes: the letters deform mode uses (G, R, S, A, X, ...) are
    // never layer keys; layers are Alt+letter, the side panel N (as Blender's sidebar).
    if (alt) {
      switch (k.key) {
        case GLFW_KEY_M: l.model = !l.model; break;
        case GLFW_KEY_W: l.wireframe = !l.wireframe; break;
        case GLFW_KEY_V: l.voxels = !l.voxels, s.voxels_dirty = true; break;
        case GLFW_KEY_G: l.inner_groups = !l.inner_groups, groups_layer_changed(s); break;
        case GLFW_KEY_B: l.broad_groups = !l.broad_groups, groups_layer_changed(s); break;
        case GLFW_KEY_N: l.narrow_parts = !l.narrow_parts; s.model_dirty = true; break;
        case GLFW_KEY_O: l.obbs = !l.obbs; break;
        case GLFW_KEY_I: l.initial_cage = !l.initial_cage; break;
        case GLFW_KEY_C: l.cage = !l.cage; break;
        case GLFW_KEY_A:
          if (s.model) s.params.auto_size = true, request_generation(s);
          break;
        default: break;
      }
    } else {
      switch (k.key) {
        case GLFW_KEY_F: frame_model(s); break;
        case GLFW_KEY_1: s.camera.set_view(render::ViewPreset::Front); break;
        case GLFW_KEY_3: s.camera.set_view(render::ViewPreset::Side); break;
        case GLFW_KEY_7: s.camera.set_view(render::ViewPreset::Top); break;
        case GLFW_KEY_N: ui.panel_hidden = !ui.panel_hidden; break;
        case GLFW_KEY_ESCAPE:  // what runs: reading a model, generating, binding
          s.load_job.cancel();
          cancel_generation(s);
          break;
        default: break;
      }
    }
    const VoxelGrid* g = EditorScene::shown_grid(s);
    if (!g) continue;
    if (alt && k.key == GLFW_KEY_X) {
      s.slice.axis = s.slice.axis >= 2 ? -1 : s.slice.axis + 1;
      if (s.slice.axis >= 0) s.slice.lo = 0, s.slice.hi = g->frame.dims[s.slice.axis] - 1;
    }
    if (s.slice.axis >= 0) {
      const int n = g->frame.dims[s.slice.axis] - 1;
      if (k.key == GLFW_KEY_RIGHT_BRACKET) s.slice.hi = std::min(n, s.slice.hi + 1);
      if (k.key == GLFW_KEY_LEFT_BRACKET) s.slice.hi = std::max(s.slice.lo, s.slice.hi - 1);
    }
  }
  g_key_presses.clear();
  const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool deforming = s.deform.mode != CageMode::View && deform_bound(s);
  if (deforming) {
    // Deform mode: the left button edits the cage (Alt+left is the camera's). Releases always
    // reach the cage (a drag may end over a panel), presses only in the viewport.
    for (const MouseEvent& e : g_mouse_events) {
      const bool press = e.action == GLFW_PRESS;
      if (press && io.WantCaptureMouse) continue;
      deform_mouse_button(s, e.button, press, e.mods, e.pos);
      deform_mouse_move(s, e.pos);
    }
    deform_mouse_move(s, mouse);
  } else {
    s.deform.mouse = mouse;
  }
  g_mouse_events.clear();
  if (io.WantCaptureMouse && !(deforming && deform_dragging(s))) return;
  navigate(s, deforming, viewport_h);
}

const char* status_word(const EditorState& s) {
  if (s.load_job.busy()) return "loading";
  if (s.generation.busy()) return "generating";
  if (s.generation_failed) return "failed";
  if (s.result) return "ready";
  return "idle";
}

const char* bind_word(const EditorState& s) {
  if (s.deform.bind_job.busy()) return "binding";
  if (deform_bound(s)) return "ready";
  if (s.deform.bind_failed) return "failed";
  return "none";
}

// The test hook's view of the UI (see --ui-state).
// printf-style append (each piece is short; a long file name is cut, never overflows).
void appendf(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& out, const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  if (n > 0) out.append(buf, size_t(std::min(n, int(sizeof buf) - 1)));
}

std::string ui_state_text(const EditorState& s, const PanelsUi& ui) {
  std::string out;
  appendf(out, "frame %d\nvoxel_slider %d %d %d\nstatus %s\ndialog %s\nmodel %s\ngenerations %d\npreviews %d\n",
          ImGui::GetFrameCount(), int(ui.slider_x0), int(ui.slider_x1), int(ui.slider_y), status_word(s),
          ui.dialog.empty() ? "none" : ui.dialog.c_str(), s.model ? file_name(s.model_path).c_str() : "-",
          s.stats.generations, s.stats.previews);
  const DeformState& d = s.deform;
  appendf(out, "bind %s\ndeform_mode %d\nselected %d\nundo %d\nredo %d\ntext_input %d\n", bind_word(s),
          d.mode == CageMode::Deform ? 1 : 0, selected_count(s), int(d.undo.size()), int(d.redo.size()),
          ImGui::GetIO().WantTextInput ? 1 : 0);
  const glm::vec3 eye_dir = glm::normalize(s.camera.eye() - s.camera.target);
  appendf(out, "up %s\neye_dir %.3f %.3f %.3f\n", s.camera.z_up ? "z" : "y", eye_dir.x, eye_dir.y, eye_dir.z);
  appendf(out, "target %.4g %.4g %.4g\ndistance %.4g\nnavigation %s\n", s.camera.target.x, s.camera.target.y,
          s.camera.target.z, s.camera.distance, s.prefs.classic_navigation ? "classic" : "blender");
  appendf(out, "panel_width %d\nsplitter %d\n", int(ui.shown_panel_width()), int(ui.splitter_x));
  appendf(out, "mu0_field %d %d\nmu0 %.2f\npanel %d\nlayers %d%d%d%d\n", int(ui.mu0_x), int(ui.mu0_y), s.params.mu0,
          ui.panel_hidden ? 0 : 1, s.layers.model ? 1 : 0, s.layers.voxels ? 1 : 0, s.layers.inner_groups ? 1 : 0,
          s.layers.obbs ? 1 : 0);
  if (s.result) appendf(out, "result_vertices %d\n", int(s.result->cage.V.rows()));
  auto one_line = [](const std::string& text) {  // "-" for none, at most 160 characters
    std::string line = text.empty() ? "-" : text.substr(0, 160);
    std::replace(line.begin(), line.end(), '\n', ' ');
    return line;
  };
  appendf(out, "error %s\nmodel_warning %s\n", one_line(s.error).c_str(), one_line(s.model_warning).c_str());
  if (s.result) {
    appendf(out, "status_ec %.3f\ncage_source %s\n", s.result->evaluation.quality, s.result->cage_source.c_str());
    appendf(out, "symmetric_cage %d %zu %zu\n", int(s.result->symmetry.symmetric_cage), s.result->symmetry.pairs.size(),
            s.result->symmetry.on_plane.size());
    for (int i = 0; i < 2; ++i) appendf(out, "finalist_%d %s\n", i, one_line(ui.finalist_lines[i]).c_str());
    appendf(out, "auto_rule %s\nvoxel_size %.6g\n", s.result->auto_sized ? s.result->auto_size.rule.c_str() : "-",
            s.result->voxel_size);
  }
  for (const auto& [name, at] : ui.hook_items) appendf(out, "%s %d %d\n", name.c_str(), int(at.x), int(at.y));
  appendf(out, "last_key %d %d\nwant_capture_keyboard %d\ngesture %d\n", g_last_key.key, g_last_key.mods,
          ImGui::GetIO().WantCaptureKeyboard ? 1 : 0, int(s.deform.gesture));
  appendf(out, "anim_unsaved %d\ncage_edited %d\n", animation_unsaved(s) ? 1 : 0, deform_edited(s) ? 1 : 0);
  {  // the project: its file, unsaved changes, and fingerprints of what it holds
    const Project p = current_project(s);
    auto fnv = [](const void* data, size_t n) {
      uint64_t h = 1469598103934665603ull;
      for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<const uint8_t*>(data)[i]) * 1099511628211ull;
      return static_cast<unsigned long long>(h);
    };
    appendf(out, "project %s\nproject_dirty %d\n", s.project_path.empty() ? "-" : file_name(s.project_path).c_str(),
            s.model && project_dirty(s) ? 1 : 0);
    appendf(out, "cage_hash %016llx\npose_hash %016llx\n",
            p.cage ? fnv(p.cage->V.data(), size_t(p.cage->V.size()) * sizeof(double)) ^
                         fnv(p.cage->F.data(), size_t(p.cage->F.size()) * sizeof(int))
                   : 0ull,
            fnv(p.pose.data(), size_t(p.pose.size()) * sizeof(double)));
    uint64_t keys = 0;
    for (const CageKey& k : s.anim.animation.keys())
      keys = keys * 31 + fnv(k.pose.data(), size_t(k.pose.size()) * sizeof(double)) + fnv(&k.time, sizeof k.time);
    appendf(out, "anim_hash %016llx\n", static_cast<unsigned long long>(keys));
    appendf(out, "params %d %.6g %.3g %.3g %d %d\n", s.params.auto_size ? 1 : 0, s.params.voxel_size, s.params.mu0,
            s.params.mu1, s.params.max_vertices, s.params.union_method);
  }
  {
    std::string times;
    for (const CageKey& k : s.anim.animation.keys()) {
      char t[32];
      std::snprintf(t, sizeof t, "%s%.3f", times.empty() ? "" : " ", k.time);
      times += t;
    }
    appendf(out, "anim_key_times %s\n", times.empty() ? "-" : times.substr(0, 400).c_str());
  }
  appendf(out, "anim_keys %d\nanim_time %.3f\nanim_playing %d\nanim_status %s\n", int(s.anim.animation.keys().size()),
          s.anim.time, s.anim.playing ? 1 : 0, s.anim.status.empty() ? "-" : s.anim.status.c_str());
  appendf(out, "mode %s\nmirror %d\nproportional %d\n",
          d.mode == CageMode::Edit ? "edit" : d.mode == CageMode::Deform ? "deform" : "view", d.mirror ? 1 : 0,
          d.proportional ? 1 : 0);
  if (d.mode == CageMode::Edit)
    appendf(out, "validity %s\noffending_faces %d\nvalidity_stale %d\n", one_line(d.edit.validity.summary()).c_str(),
            int(d.edit.validity.offending_faces().size()), d.edit.validity_stale ? 1 : 0);
  appendf(out, "cage_vertices %d\nedit_status %s\nnotice %s\n", int(d.cage.rows()), one_line(d.edit.status).c_str(),
          one_line(s.notice).c_str());
  if (deform_bound(s)) {
    appendf(out, "coordinates %s\n", coordinates_name(s.deform.deformer->coordinates()));
    // Whether the cage on screen (and the "generated cage" export) is the one the model is bound to.
    appendf(out, "folds %d\n", d.folds.folded_faces());
    appendf(out, "bound_vertices %d\nresult_is_bound %d\n", int(d.rest->V.rows()),
            s.result && s.result->cage.V.rows() == d.rest->V.rows() && s.result->cage.V == d.rest->V ? 1 : 0);
    // A cage vertex the test can grab: well apart from the others on screen.
    glm::vec2 at;
    const int v = well_separated_cage_vertex(s, &at);
    if (v >= 0)
      appendf(out, "target_vertex %d %d %d %.9g %.9g %.9g\n", v, int(std::lround(at.x)), int(std::lround(at.y)),
              d.cage(v, 0), d.cage(v, 1), d.cage(v, 2));
    const std::vector<int> partners =
        d.mirror ? mirror_partners(d.cage, editor_mirror_plane(s), kMirrorTolerance * s.model_extent) : std::vector<int>();
    if (const int f = first_selected(s); f >= 0) {
      appendf(out, "selected_vertex %d\nselected_position %.9g %.9g %.9g\n", f, d.cage(f, 0), d.cage(f, 1), d.cage(f, 2));
      // One selected vertex: a neighbour of it the test can shift+click (an edge to split).
      const Triangles& faces = shown_cage_faces(s);
      std::vector<char> adjacent(size_t(d.cage.rows()), 0);
      for (Eigen::Index t = 0; t < faces.rows(); ++t)
        if ((faces.row(t).array() == f).any())
          for (int k = 0; k < 3; ++k) adjacent[size_t(faces(t, k))] = faces(t, k) != f;
      glm::vec2 nat;
      if (selected_count(s) == 1)
        if (const int n = well_separated_cage_vertex(s, &nat, [&](int i) { return adjacent[size_t(i)] != 0; }); n >= 0)
          appendf(out, "selected_neighbour %d %d %d\n", n, int(std::lround(nat.x)), int(std::lround(nat.y)));
      if (!partners.empty())
        if (const int q = partners[size_t(f)]; q >= 0 && q != f)
          appendf(out, "partner_position %d %.9g %.9g %.9g\n", q, d.cage(q, 0), d.cage(q, 1), d.cage(q, 2));
    }
    if (d.mirror) {  // the plane, and a vertex with a mirror partner other than itself, to click
      const MirrorPlane mp = editor_mirror_plane(s);
      appendf(out, "mirror_unmatched %d\n", int(std::count(partners.begin(), partners.end(), -1)));
      appendf(out, "mirror_plane %.9g %.9g %.9g %.9g %.9g %.9g\n", mp.normal.x(), mp.normal.y(), mp.normal.z(),
              mp.point.x(), mp.point.y(), mp.point.z());
      const std::vector<int>& p = partners;
      glm::vec2 mat;
      if (const int m = well_separated_cage_vertex(s, &mat, [&](int i) { return p[size_t(i)] >= 0 && p[size_t(i)] != i; });
          m >= 0)
        appendf(out, "mirrored_vertex %d %d %d\n", m, int(std::lround(mat.x)), int(std::lround(mat.y)));
    }
    appendf(out, "model_center %.9g %.9g %.9g\n", s.model_box.center.x(), s.model_box.center.y(), s.model_box.center.z());
    appendf(out, "grid_step %.9g\n", grab_grid_step(s));
    int off_screen = 0;  // cage vertices outside the viewport (F frames them all)
    for (Eigen::Index i = 0; i < d.cage.rows(); ++i) {
      glm::vec2 q;
      const ViewportInfo& v = d.viewport;
      if (!project_to_window(v, d.cage.row(i).transpose(), q) || q.x < v.x0 || q.x > v.x0 + v.w || q.y < v.y0 ||
          q.y > v.y0 + v.h)
        ++off_screen;
    }
    appendf(out, "cage_off_screen %d\n", off_screen);
    appendf(out, "tool %s\n",
            d.tool == CageTool::Grab     ? "grab"
            : d.tool == CageTool::Rotate ? "rotate"
            : d.tool == CageTool::Scale  ? "scale"
                                         : "none");
    const glm::mat4 inv = glm::inverse(d.viewport.view);
    appendf(out, "view_right %.6f %.6f %.6f\nview_up %.6f %.6f %.6f\n", inv[0][0], inv[0][1], inv[0][2], inv[1][0],
            inv[1][1], inv[1][2]);
  }
  return out;
}

// `unsaved`: project_dirty, shown as "*" after the name.
std::string window_title(const EditorState& s, bool unsaved) {
  std::string t = "cagekit";
  if (!s.project_path.empty()) t += " - " + file_name(s.project_path);
  if (unsaved) t += "*";
  if (s.model) t += " - " + file_name(s.model_path);
  if (s.model) t += std::string(" - ") + status_word(s);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) return 2;

  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "cagekit: cannot initialise GLFW (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  // Multisampling doubles the frame time of Mesa's software renderer: off there by default.
  if (const char* e = std::getenv("CAGEKIT_SAMPLES")) glfwWindowHint(GLFW_SAMPLES, std::atoi(e));
  else glfwWindowHint(GLFW_SAMPLES, std::getenv("LIBGL_ALWAYS_SOFTWARE") ? 0 : 4);
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "cagekit", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "cagekit: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  glfwSetDropCallback(window, on_drop);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);  // ImGui's backend chains to these two
  glfwSetWindowRefreshCallback(window, on_refresh);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout; nothing to remember between runs
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Colors[ImGuiCol_PopupBg].w = 1.0f;  // menus: the panel's text showed through
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  glfwSetKeyCallback(window, on_key);  // after the backend: these hand events to it (see there)
  glfwSetCharCallback(window, on_char);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int status = 0;
  {
    EditorState s;
    PanelsUi ui;
    std::unique_ptr<EditorScene> scene;
    try {
      scene = std::make_unique<EditorScene>();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cagekit: %s\n", e.what());
      return 1;
    }
    s.recent = load_recent_files();
    s.prefs = load_preferences();
    s.camera.z_up = s.prefs.z_up;
    ui.panel_width = s.prefs.panel_width;
    if (!opt.layers.empty()) {
      const std::string bad = apply_layer_list(s.layers, opt.layers);
      if (!bad.empty()) {
        std::fprintf(stderr, "cagekit: unknown layer '%s' in --layers\n%s", bad.c_str(), kUsage);
        return 2;
      }
    }
    const bool hook = !opt.screenshot.empty() || !opt.export_cage.empty();
    if (!hook) {  // the last session ended without quitting: offer its unsaved work
      ui.restore_time = crashed_session_time();
      ui.want_restore = !ui.restore_time.empty();
    }
    const std::string first = opt.mesh.empty() ? default_model_path() : opt.mesh;
    if (first.empty()) s.error = "no default model found (assets/creature.off); use File > Open";
    else if (s.open_voxel_size = opt.voxel_size; !open_path(s, first)) {
      std::fprintf(stderr, "cagekit: %s\n", s.error.c_str());
      if (hook) return 1;
    }
    if (!opt.slice.empty()) {
      char axis = 0;
      if (std::sscanf(opt.slice.c_str(), "%c:%d:%d", &axis, &s.slice.lo, &s.slice.hi) != 3 || axis < 'i' || axis > 'k') {
        std::fprintf(stderr, "cagekit: --slice needs A:LO:HI with A one of i, j, k\n");
        return 2;
      }
      s.slice.axis = axis - 'i';
    }
    if (opt.view == "front") s.camera.set_view(render::ViewPreset::Front);
    else if (opt.view == "side") s.camera.set_view(render::ViewPreset::Side);
    else if (opt.view == "top") s.camera.set_view(render::ViewPreset::Top);
    else if (opt.view == "back") s.camera.set_view(render::ViewPreset::Back);
    else if (opt.view == "bottom") s.camera.set_view(render::ViewPreset::Bottom);
    else if (!opt.view.empty()) {
      std::fprintf(stderr, "cagekit: --view needs front, side, top, back or bottom\n");
      return 2;
    }

    std::string title;
    int frames_since_ready = -1;  // test hook: frames drawn since the cage was on screen
    std::string ui_state_written;
    int frames_since_ready_log = -1;
    bool was_dragging = false;
    bool unsaved = false;  // project_dirty, as update_project found it this frame
    double bind_ms_logged = -1;
    Clock::time_point frame_start = Clock::now();
    while (!s.quit) {
      // Redraw while something moves (a job, a drag, frames after input) or a test hook waits.
      const bool working = s.load_job.busy() || s.generation.busy() || s.preview_job.busy() || s.deform.bind_job.busy() ||
                           deform_dragging(s) || hook || !opt.ui_state.empty() || !g_dropped.empty() ||
                           !g_imgui_input.empty();
      begin_frame_input(window);
      // Only a background job's progress to show: frames wait twice their drawing time (at most
      // 0.25 s), or until input. A software renderer took 560 ms a frame for a 1.2M-triangle
      // model, one of the two cores the generation had.
      const bool progress_only = (s.load_job.busy() || s.generation.busy() || s.preview_job.busy() || s.deform.bind_job.busy()) &&
                                 g_frames_to_draw == 0 && !deform_dragging(s) && g_dropped.empty() &&
                                 g_imgui_input.empty();
      if (progress_only) {
        glfwWaitEventsTimeout(std::clamp(2e-3 * s.stats.draw_ms, 1e-3, 0.25));
      } else if (working || g_frames_to_draw > 0) {
        glfwPollEvents();
        g_frames_to_draw = std::max(0, g_frames_to_draw - 1);
      } else {
        glfwWaitEventsTimeout(0.5);
      }
      const Clock::time_point draw_start = Clock::now();
      if (glfwWindowShouldClose(window)) {  // the close button asks too when there are edits
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        request_quit(s);
      }
      const double frame_ms = ms_since(frame_start);
      frame_start = Clock::now();
      const bool busy = s.generation.busy();
      if (busy) {
        Stats& st = s.stats;
        st.frame_ms_busy_avg = (st.frame_ms_busy_avg * st.frames_busy + frame_ms) / (st.frames_busy + 1);
        st.frame_ms_busy_max = std::max(st.frame_ms_busy_max, frame_ms);
        ++st.frames_busy;
      }
      for (const std::string& p : g_dropped) open_path(s, p);
      g_dropped.clear();
      collect_jobs(s);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      draw_panels(s, ui);
      g_hold_input = ui.path_focus_frames > 0;
      ui.path_focus_frames = std::max(0, ui.path_focus_frames - 1);

      int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      glfwGetWindowSize(window, &win_w, &win_h);
      const float sx = win_w > 0 ? float(fb_w) / float(win_w) : 1.0f;
      const float sy = win_h > 0 ? float(fb_h) / float(win_h) : 1.0f;
      const float panel_w = ui.shown_panel_width();
      const int vx = int(panel_w * sx), vw = std::max(1, fb_w - vx);
      const int vh = std::max(1, fb_h - int(ui.top * sy));
      {
        ViewportInfo& v = s.deform.viewport;
        v.x0 = panel_w;
        v.y0 = ui.top;
        v.w = std::max(1.0f, float(win_w) - panel_w);
        v.h = std::max(1.0f, float(win_h) - ui.top);
        v.view = s.camera.view();
        v.proj = s.camera.projection(float(vw) / float(vh));
      }
      handle_input(s, ui, float(vh) / sy);
      update_animation(s);
      update_edit_validity(s);
      unsaved = update_project(s);
      if (s.deform.mode != CageMode::View) deform_overlay(s);
      status_overlay(s);
      const bool dragging = deform_dragging(s);
      if (dragging && !was_dragging) s.deform.stats.begin_drag();
      if (!dragging && was_dragging && opt.verbose) {
        const DeformStats& d = s.deform.stats;
        std::fprintf(stderr, "cagekit: drag (%s): %d frames, frame avg %.1f ms, max %.1f ms; model update avg %.2f ms, max %.2f ms; upload avg %.2f ms, max %.2f ms\n",
                     d.columns ? "weight columns" : "full product", d.drag_frames, d.drag_frame_avg, d.drag_frame_max,
                     d.update_avg, d.update_max, d.upload_avg, d.upload_max);
      }
      was_dragging = dragging;
      ImGui::Render();

      const bool cage_before = s.stats.cage_arrived && s.result;  // a generated cage arrived
      s.stats.cage_arrived = false;
      const double upload_ms = scene->update(s);
      if (dragging) record_drag_frame(s, frame_ms, upload_ms);
      else s.deform.stats.frame_update_ms = 0;
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(legend::kBackground.r, legend::kBackground.g, legend::kBackground.b, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glViewport(vx, 0, vw, vh);
      scene->draw(s, float(vw) / float(vh));

      // Test hook: export and screenshot once the cage has been on screen for a few frames.
      const bool ready = s.result && !s.generation.busy() && !s.preview_job.busy();
      if (hook) {
        if ((s.generation_failed && !s.generation.busy()) || (s.load_failed && !s.load_job.busy())) {
          std::fprintf(stderr, "cagekit: %s\n", s.error.c_str());
          status = 1;
          break;
        }
        frames_since_ready = ready ? frames_since_ready + 1 : -1;
      }
      const bool hook_now = hook && frames_since_ready >= 3;
      std::string shot = ui.screenshot_request;
      bool shot_panels = ui.screenshot_request_panels;
      ui.screenshot_request.clear();
      if (hook_now && !opt.screenshot.empty()) shot = opt.screenshot, shot_panels = opt.screenshot_panels;
      std::string shot_error;
      if (!shot.empty() && !shot_panels) shot_error = save_png(shot, vx, 0, vw, vh);
      glViewport(0, 0, fb_w, fb_h);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (!shot.empty() && shot_panels) shot_error = save_png(shot, 0, 0, fb_w, fb_h);
      if (!shot.empty()) {
        if (!shot_error.empty()) s.error = shot_error;
        else s.notice = "saved screenshot " + shot;
        if (opt.verbose && shot_error.empty()) std::fprintf(stderr, "cagekit: screenshot %s\n", shot.c_str());
      }
      glfwSwapBuffers(window);
      s.stats.draw_ms = ms_since(draw_start);

      // Measurements, taken after the swap that put the new content on screen.
      if (cage_before && s.awaiting_first_cage) {
        s.awaiting_first_cage = false;
        s.stats.open_to_cage_ms = ms_since(s.opened_at);
        if (opt.verbose)
          std::fprintf(stderr, "cagekit: %s: cage on screen %.0f ms after open (generation %.0f ms)\n",
                       file_name(s.model_path).c_str(), s.stats.open_to_cage_ms, s.stats.last_generation_ms);
      }
      if (cage_before && opt.verbose)
        std::fprintf(stderr, "cagekit: cage: voxel size %.4g%s, %d vertices, E_c %.3f, %s\n", s.result->voxel_size,
                     s.result->auto_sized ? " (auto)" : "", int(s.result->cage.V.rows()), s.result->evaluation.quality,
                     s.result->evaluation.checks.all_pass() ? "all checks pass"
                                                           : ("FAILS " + s.result->evaluation.checks.failures()).c_str());
      if (opt.verbose && s.deform.stats.bind_ms >= 0 && s.deform.stats.bind_ms != bind_ms_logged) {
        bind_ms_logged = s.deform.stats.bind_ms;
        std::fprintf(stderr, "cagekit: bound %d model vertices to %d cage vertices (%s) in %.0f ms%s\n",
                     s.deform.stats.bind_points, s.deform.stats.bind_cage_vertices, s.deform.source.c_str(),
                     s.deform.stats.bind_ms, s.deform.warning.empty() ? "" : " (the cage does not enclose the model)");
      }
      if (s.stats.preview_arrived) {
        s.stats.preview_arrived = false;
        s.stats.preview_latency_ms = ms_since(s.stats.preview_requested);
        if (opt.verbose) std::fprintf(stderr, "cagekit: preview on screen %.1f ms after the slider moved (compute_voxel_layers %.1f ms, upload %.1f ms, frame %.1f ms)\n",
                                     s.stats.preview_latency_ms, s.stats.preview_compute_ms, upload_ms, ms_since(frame_start));
      }
      if (opt.verbose && !busy && s.stats.frames_busy > 0 && cage_before)
        std::fprintf(stderr, "cagekit: frames while generating: %d, avg %.1f ms, max %.1f ms\n", s.stats.frames_busy,
                     s.stats.frame_ms_busy_avg, s.stats.frame_ms_busy_max);

      if (opt.verbose && frames_since_ready_log >= 0 && ++frames_since_ready_log == 60)
        std::fprintf(stderr, "cagekit: idle frame %.1f ms to draw\n", s.stats.draw_ms);
      if (cage_before) frames_since_ready_log = 0;
      if (!opt.ui_state.empty()) {
        const std::string text = ui_state_text(s, ui);
        if (ui_state_written != text) {  // rewritten atomically whenever it changes
          std::ofstream(opt.ui_state + ".tmp") << text;
          std::rename((opt.ui_state + ".tmp").c_str(), opt.ui_state.c_str());
          ui_state_written = text;
        }
      }
      if (const std::string t = window_title(s, unsaved); t != title) {
        title = t;
        glfwSetWindowTitle(window, title.c_str());
      }
      if (hook_now) {
        if (!opt.export_cage.empty()) {
          const std::string err = export_cage(s, opt.export_cage);
          if (!err.empty()) {
            std::fprintf(stderr, "cagekit: %s\n", err.c_str());
            status = 1;
          }
        }
        break;
      }
    }
    if (!hook) autosave_at_quit(s);
    s.generation.cancel();
    s.preview_job.cancel();
    scene.reset();  // GL objects go before the context
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
