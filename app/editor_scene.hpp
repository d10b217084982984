// The viewport's contents: uploads the layers of the editor state to the GPU when they change and
// draws the enabled ones. UI thread only.
#pragma once
#include <memory>

#include "app/editor_state.hpp"
#include "render/gpu_batches.hpp"
#include "render/renderer.hpp"

namespace cagekit::editor {

// Legend colours, shared by the scene and the layers panel.
namespace legend {
inline const glm::vec4 kModel{0.78f, 0.76f, 0.72f, 1.0f};
inline const glm::vec4 kWire{0.15f, 0.15f, 0.18f, 1.0f};
inline const glm::vec4 kSurface{0.95f, 0.62f, 0.22f, 1.0f};
inline const glm::vec4 kInner{0.25f, 0.55f, 0.95f, 1.0f};
inline const glm::vec4 kOuter{0.65f, 0.68f, 0.72f, 0.35f};
inline const glm::vec4 kBroadPartVertex{0.62f, 0.62f, 0.62f, 1.0f};
inline const glm::vec4 kInitialCage{0.95f, 0.45f, 0.10f, 1.0f};
inline const glm::vec4 kSymmetryPlane{0.55f, 0.80f, 1.00f, 1.0f};
inline const glm::vec4 kCageFace{0.30f, 0.70f, 0.45f, 1.0f};
inline const glm::vec4 kCageFold{1.00f, 0.45f, 0.10f, 1.0f};  // faces of an edited cage that fold
inline const glm::vec4 kCageEdge{0.05f, 0.35f, 0.15f, 1.0f};
inline const glm::vec4 kCageVertex{0.85f, 0.10f, 0.10f, 1.0f};
inline const glm::vec4 kCageSelected{1.00f, 0.85f, 0.15f, 1.0f};
inline const glm::vec4 kCageUnmatched{0.80f, 0.30f, 0.95f, 1.0f};  // mirroring on: a vertex without a partner
inline const glm::vec4 kGhost{0.55f, 0.65f, 0.85f, 0.25f};  // the rest model behind the deformed one
inline const glm::vec4 kBackground{0.17f, 0.18f, 0.21f, 1.0f};
}  // namespace legend

class EditorScene {
 public:
  EditorScene();  // needs the OpenGL context (compiles programs)

  // Re-uploads whatever the state's dirty flags name, and clears them. Returns the time spent (ms).
  double update(EditorState& s);
  void draw(const EditorState& s, float aspect);

  // The grid the voxel layers show (preview or result), or nullptr.
  static const VoxelGrid* shown_grid(const EditorState& s);
  static const Decomposition* shown_parts(const EditorState& s);

 private:
  void upload_model(const EditorState& s);
  void upload_voxels(const EditorState& s);
  void upload_cage(const EditorState& s);
  void upload_deformed(EditorState& s);
  std::vector<glm::vec4> model_colors(const EditorState& s) const;

  render::Renderer renderer_;
  render::TriangleBatch model_;
  render::LineBatch model_points_;  // a model without faces: its points
  const Mesh* uploaded_model_ = nullptr;
  render::VoxelBatch voxels_surface_, voxels_inner_, voxels_outer_, inner_groups_, broad_groups_;
  render::LineBatch obbs_;
  render::LineBatch symmetry_plane_;
  VoxelFrame frame_;
  render::LineBatch initial_edges_;
  render::TriangleBatch cage_faces_;
  render::TriangleBatch fold_faces_;  // the edited cage's folded faces (DeformState::folds)
  render::LineBatch cage_edges_, cage_vertices_;
  render::TriangleBatch deformed_;  // the model as the cage moves it
  const CageDeformer* uploaded_deformer_ = nullptr;
  std::vector<glm::vec3> positions_;  // staging for deformed_
};

}  // namespace cagekit::editor
