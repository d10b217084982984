#include "app/editor_scene.hpp"

#include "app/editor_deform.hpp"
#include "app/editor_edit.hpp"
#include "core/generate/symmetric_cage.hpp"
#include "render/layer_data.hpp"

namespace cagekit::editor {

EditorScene::EditorScene() = default;

const VoxelGrid* EditorScene::shown_grid(const EditorState& s) {
  if (s.preview) return &s.preview->layers.grid;
  if (s.result) return &s.result->grid;
  return nullptr;
}

const Decomposition* EditorScene::shown_parts(const EditorState& s) {
  if (s.preview) return &s.preview->layers.parts;
  if (s.result) return &s.result->parts;
  return nullptr;
}

double EditorScene::update(EditorState& s) {
  const auto t0 = Clock::now();
  if (s.model_dirty) upload_model(s), s.model_dirty = false, s.deform.colors_dirty = true;
  if (s.voxels_dirty) upload_voxels(s), s.voxels_dirty = false, s.deform.colors_dirty = true;
  if (s.cage_dirty) upload_cage(s), s.cage_dirty = false;
  if (s.deform.model_dirty || s.deform.colors_dirty) upload_deformed(s);
  return ms_since(t0);
}

std::vector<glm::vec4> EditorScene::model_colors(const EditorState& s) const {
  std::vector<glm::vec4> colors;
  const Decomposition* parts = shown_parts(s);
  const DeformState& d = s.deform;
  if (d.influence && deform_bound(s) && first_selected(s) >= 0) {
    // Influence of the selected cage vertices (the sum of their weights), scaled to its largest.
    Eigen::VectorXf w = Eigen::VectorXf::Zero(d.deformer->model_points());
    for (size_t i = 0; i < d.selected.size(); ++i)
      if (d.selected[i]) w += d.deformer->weights().col(Eigen::Index(i));
    const float top = std::max(w.maxCoeff(), 1e-6f);
    colors.resize(size_t(w.size()));
    for (Eigen::Index i = 0; i < w.size(); ++i) colors[size_t(i)] = render::influence_color(w[i] / top);
  } else if (s.layers.narrow_parts && parts && parts->vertex_narrow_part.size() == size_t(s.model->V.rows())) {
    colors.resize(parts->vertex_narrow_part.size());
    for (size_t i = 0; i < colors.size(); ++i)
      colors[i] = render::part_color(parts->vertex_narrow_part[i], legend::kBroadPartVertex);
  } else {
    colors.assign(size_t(s.model->V.rows()), legend::kModel);
  }
  return colors;
}

void EditorScene::upload_deformed(EditorState& s) {
  DeformState& d = s.deform;
  if (rebinding_with_pose(s)) return;  // the model stays as shown until the edited cage is bound
  if (!deform_bound(s) || !s.model || d.model.rows() != s.model->V.rows()) {
    deformed_.clear();
    uploaded_deformer_ = nullptr;
    d.model_dirty = d.colors_dirty = false;
    return;
  }
  if (uploaded_deformer_ != d.deformer.get()) {
    deformed_.upload_smooth(*s.model, model_colors(s), legend::kModel);
    uploaded_deformer_ = d.deformer.get();
    d.model_dirty = true;
  } else if (d.colors_dirty) {
    deformed_.update_colors(model_colors(s));
  }
  if (d.model_dirty) {
    const Eigen::MatrixXf& m = d.model;
    positions_.resize(size_t(m.rows()));
    for (Eigen::Index i = 0; i < m.rows(); ++i) positions_[size_t(i)] = glm::vec3(m(i, 0), m(i, 1), m(i, 2));
    deformed_.update_positions(positions_);
  }
  d.model_dirty = d.colors_dirty = false;
}

void EditorScene::upload_model(const EditorState& s) {
  if (!s.model) {
    model_.clear();
    model_points_.clear();
    uploaded_model_ = nullptr;
    return;
  }
  const std::vector<glm::vec4> colors = model_colors(s);
  if (uploaded_model_ == s.model.get()) {
    model_.update_colors(colors);
  } else {
    model_.upload_smooth(*s.model, colors, legend::kModel);
    // A model without faces (a point cloud) is drawn as its points.
    render::LineData points;
    if (s.model->F.rows() == 0) render::add_mesh_points(*s.model, legend::kModel, points);
    model_points_.upload(points.points, points.colors);
    uploaded_model_ = s.model.get();
  }
}

void EditorScene::upload_voxels(const EditorState& s) {
  const VoxelGrid* grid = shown_grid(s);
  const Decomposition* parts = shown_parts(s);
  render::VoxelInstances surface, inner, outer, groups, broad;
  render::LineData boxes;
  if (grid) {
    frame_ = grid->frame;
    const int64_t n = int64_t(grid->label.size());
    const bool have_parts = parts && parts->inner_group.size() == size_t(n);
    // Outer voxels are most of a fine grid (a million at voxel 0.006 on the cow, a frozen frame
    // of seconds): built only while shown (toggling the layer rebuilds).
    const bool outer_shown = s.layers.voxels && s.layers.voxels_outer;
    for (int64_t i = 0; i < n; ++i) {
      const VoxelClass c = grid->label[size_t(i)];
      if (c == VoxelClass::Surface) surface.add(grid->frame, i, legend::kSurface);
      else if (c == VoxelClass::Inner) inner.add(grid->frame, i, legend::kInner);
      else if (outer_shown) {
        // Outer voxels: skip the padding layer, which only exists for the flood fill.
        const Eigen::Vector3i v = grid->frame.cell(i);
        const Eigen::Vector3i d = grid->frame.dims;
        if (v.minCoeff() > 0 && v.x() < d.x() - 1 && v.y() < d.y() - 1 && v.z() < d.z() - 1)
          outer.add(grid->frame, i, legend::kOuter);
      }
      if (have_parts) {
        if (parts->inner_group[size_t(i)] >= 0)
          groups.add(grid->frame, i, render::part_color(parts->inner_group[size_t(i)]));
        if (parts->broad_part[size_t(i)] >= 0)
          broad.add(grid->frame, i, render::part_color(parts->broad_part[size_t(i)] + 7));
      }
    }
    if (parts)
      for (size_t b = 0; b < parts->narrow_boxes.size(); ++b)
        render::add_box_edges(parts->narrow_boxes[b], render::part_color(int(b)), boxes);
  }
  voxels_surface_.upload(surface.cells, surface.colors);
  voxels_inner_.upload(inner.cells, inner.colors);
  voxels_outer_.upload(outer.cells, outer.colors);
  inner_groups_.upload(groups.cells, groups.colors);
  broad_groups_.upload(broad.cells, broad.colors);
  obbs_.upload(boxes.points, boxes.colors);
  // Narrow-part colours of the model follow the shown decomposition.
  if (s.layers.narrow_parts) upload_model(s);
}

void EditorScene::upload_cage(const EditorState& s) {
  render::LineData initial, edges, verts;
  if (s.result) render::add_mesh_edges(s.result->initial_cage, legend::kInitialCage, initial);
  // The cage shown: the bound one as edited, else the one being bound, else the generated one.
  const DeformState& d = s.deform;
  Mesh shown;
  if (deform_bound(s)) shown.V = d.cage, shown.F = shown_cage_faces(s);
  else if (rebinding_with_pose(s)) shown.V = d.binding_pose, shown.F = d.binding->F;  // edited, posed
  else if (d.binding) shown = *d.binding;
  else if (s.result) shown = s.result->cage;
  if (shown.F.rows() > 0) {
    render::add_mesh_edges(shown, legend::kCageEdge, edges);
    render::add_mesh_points(shown, legend::kCageVertex, verts);
    if (deform_bound(s) && d.mirror && d.mode != CageMode::View) {  // vertices without a mirror partner
      const std::vector<int> p = mirror_partners(shown.V, editor_mirror_plane(s), kMirrorTolerance * s.model_extent);
      for (size_t i = 0; i < p.size() && i < verts.colors.size(); ++i)
        if (p[i] < 0) verts.colors[i] = legend::kCageUnmatched;
    }
    if (deform_bound(s) && d.selected.size() == verts.colors.size())
      for (size_t i = 0; i < d.selected.size(); ++i)
        if (d.selected[i]) verts.colors[i] = legend::kCageSelected;
    cage_faces_.upload_flat(shown, legend::kCageFace);
  } else {
    cage_faces_.clear();
  }
  fold_faces_.clear();
  if (deform_bound(s) && d.folds.folded_faces() > 0) {
    const std::vector<int>& folded = d.folds.folded;
    Mesh faces;
    faces.V = shown.V;
    faces.F.resize(Eigen::Index(folded.size()), 3);
    Eigen::Index n = 0;
    for (int f : folded)
      if (f < shown.F.rows()) faces.F.row(n++) = shown.F.row(f);  // indices of the faces shown
    faces.F.conservativeResize(n, 3);
    fold_faces_.upload_flat(faces, legend::kCageFold);
  }
  initial_edges_.upload(initial.points, initial.colors);
  // The symmetry plane: a grid of 9 by 9 lines across the model's extent, centred at the model's
  // centre's foot on the plane.
  render::LineData plane;
  const SymmetryPlane* sym = s.result && s.result->symmetry.measured ? &s.result->symmetry.plane : s.deform.symmetry.get();
  if (sym && s.model && s.model->V.rows() > 0) {
    const OrientedBox frame = mirror_plane_frame(sym->plane);
    const Vec3 centre = 0.5 * (s.model->V.colwise().minCoeff() + s.model->V.colwise().maxCoeff()).transpose();
    const Vec3 foot = centre - (centre - sym->plane.point).dot(frame.axes.col(0)) * frame.axes.col(0);
    const double half = 0.6 * bounding_diagonal(s.model->V);
    const Vec3 u = frame.axes.col(1) * half, v = frame.axes.col(2) * half;
    auto f3 = [](const Vec3& p) { return glm::vec3(float(p.x()), float(p.y()), float(p.z())); };
    for (int i = 0; i <= 8; ++i) {
      const double t = -1.0 + 0.25 * i;
      plane.add(f3(foot + t * u - v), f3(foot + t * u + v), legend::kSymmetryPlane);
      plane.add(f3(foot - u + t * v), f3(foot + u + t * v), legend::kSymmetryPlane);
    }
  }
  symmetry_plane_.upload(plane.points, plane.colors);
  cage_edges_.upload(edges.points, edges.colors);
  cage_vertices_.upload(verts.points, verts.colors);
}

void EditorScene::draw(const EditorState& s, float aspect) {
  renderer_.set_camera(s.camera.view(), s.camera.projection(aspect));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  const LayerToggles& l = s.layers;

  render::VoxelSlice slice;
  if (s.slice.axis >= 0) {
    slice.axis = s.slice.axis;
    slice.lo = s.slice.lo;
    slice.hi = s.slice.hi;
  }
  // Opaque first.
  // Edit mode edits the cage at rest: the model is shown at rest.
  const bool deformed =
      (deform_bound(s) || rebinding_with_pose(s)) && !deformed_.empty() && s.deform.mode != CageMode::Edit;
  if (l.model || l.narrow_parts) {  // narrow parts are the model coloured by part: shown with it
    const render::TriangleBatch& m = deformed ? deformed_ : model_;
    renderer_.draw_shaded(m);
    if (l.wireframe) renderer_.draw_wireframe(m, legend::kWire);
    if (!deformed) renderer_.draw_points(model_points_, 3.0f);
  }
  if (l.voxels) {
    if (l.voxels_surface) renderer_.draw_voxels(voxels_surface_, frame_, slice, s.voxel_shrink);
    if (l.voxels_inner) renderer_.draw_voxels(voxels_inner_, frame_, slice, s.voxel_shrink);
  }
  if (l.inner_groups) renderer_.draw_voxels(inner_groups_, frame_, slice, s.voxel_shrink * 0.98f);
  if (l.broad_groups) renderer_.draw_voxels(broad_groups_, frame_, slice, s.voxel_shrink);
  if (l.obbs) renderer_.draw_lines(obbs_, 2.0f, 0.0005f);
  if (l.initial_cage) renderer_.draw_lines(initial_edges_, 1.0f, 0.0005f);
  if (l.symmetry_plane) renderer_.draw_lines(symmetry_plane_, 1.0f, 0.0f);
  if (l.cage) {
    if (l.cage_edges) renderer_.draw_lines(cage_edges_, 1.5f, 0.0008f);
    if (l.cage_vertices) renderer_.draw_points(cage_vertices_, s.deform.mode != CageMode::View ? 9.0f : 6.0f);
  }
  // Translucent last.
  if (l.voxels && l.voxels_outer) renderer_.draw_voxels(voxels_outer_, frame_, slice, s.voxel_shrink, 0.25f);
  if (deformed && s.deform.ghost) renderer_.draw_ghost(model_, legend::kGhost);
  if (l.cage && l.cage_faces) renderer_.draw_shaded(cage_faces_, s.cage_alpha);
  // A warning, drawn even without the cage's faces, translucent: 8 solid faces hid ogre's arm.
  if (l.cage && !fold_faces_.empty()) renderer_.draw_shaded(fold_faces_, 0.45f);
}

}  // namespace cagekit::editor
