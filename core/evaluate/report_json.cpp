#include "core/evaluate/report_json.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace cagekit {
namespace {

// Minimal JSON writer: keys in insertion order, non-finite numbers as null.
class Json {
 public:
  Json& open(const char* key = nullptr, char bracket = '{') {
    sep(key);
    out_ << bracket;
    first_ = true;
    return *this;
  }
  Json& close(char bracket = '}') {
    out_ << bracket;
    first_ = false;
    return *this;
  }
  Json& num(const char* key, double v) {
    sep(key);
    if (std::isfinite(v)) out_ << std::setprecision(10) << v;
    else out_ << "null";
    return *this;
  }
  Json& integer(const char* key, int64_t v) {
    sep(key);
    out_ << v;
    return *this;
  }
  Json& boolean(const char* key, bool v) {
    sep(key);
    out_ << (v ? "true" : "false");
    return *this;
  }
  Json& str(const char* key, const std::string& v) {
    sep(key);
    out_ << '"';
    for (char c : v) {
      if (c == '"' || c == '\\') out_ << '\\' << c;
      else if (static_cast<unsigned char>(c) < 0x20) out_ << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
      else out_ << c;
    }
    out_ << '"';
    return *this;
  }
  Json& vec(const char* key, const Vec3& v) {
    open(key, '[');
    for (int k = 0; k < 3; ++k) num(nullptr, v[k]);
    return close(']');
  }
  std::string text() const { return out_.str() + "\n"; }

 private:
  void sep(const char* key) {
    if (!first_) out_ << ", ";
    first_ = false;
    if (key) out_ << '"' << key << "\": ";
  }
  std::ostringstream out_;
  bool first_ = true;
};

void write_checks(Json& j, const CageChecks& c) {
  j.open("checks")
      .boolean("closed", c.closed)
      .boolean("manifold", c.manifold)
      .boolean("oriented_outward", c.oriented_outward)
      .boolean("self_intersecting", c.self_intersecting)
      .integer("vertices_outside", c.vertices_outside)
      .boolean("surfaces_intersect", c.surfaces_intersect)
      .boolean("encloses", c.encloses)
      .close();
}

void write_model(Json& j, const ModelInfo& m) {
  j.open("model").str("path", m.path).integer("vertices", m.vertices).integer("faces", m.faces).close();
}

void write_quality(Json& j, const Evaluation& e) {
  j.open("cage").integer("vertices", e.cage_vertices).integer("faces", e.cage_faces).num("volume", e.cage_volume).close();
  j.num("model_volume", e.model_volume).num("volume_ratio", e.volume_ratio).num("S", e.similarity).num("E_c", e.quality);
  j.num("min_angle_degrees", e.min_angle_degrees).num("median_aspect_ratio", e.median_aspect_ratio);
  write_checks(j, e.checks);
}

// The plane as {normal, offset}: its points p have normal . p = offset.
void write_symmetry(Json& j, const SymmetryResult& s) {
  j.open("symmetry");
  if (s.measured) {
    j.open("plane").vec("normal", s.plane.plane.normal).num("offset", s.plane.plane.normal.dot(s.plane.plane.point)).close();
    j.num("asymmetry_max", s.plane.max).num("asymmetry_mean", s.plane.mean).boolean("model_symmetric", s.plane.symmetric);
  }
  j.boolean("symmetric_cage", s.symmetric_cage);
  if (!s.reason.empty()) j.str("reason", s.reason);
  j.open("pairs", '[');
  for (const auto& p : s.pairs) j.open(nullptr, '[').integer(nullptr, p[0]).integer(nullptr, p[1]).close(']');
  j.close(']').open("on_plane", '[');
  for (const int v : s.on_plane) j.integer(nullptr, v);
  j.close(']').close();
}

}  // namespace

std::string generation_report_json(const ModelInfo& model, const CageResult& r, double total_ms) {
  Json j;
  j.open();
  write_model(j, model);
  j.num("voxel_size", r.voxel_size);
  const Eigen::Vector3i g = r.grid.frame.interior_dims();
  j.open("grid", '[').integer(nullptr, g.x()).integer(nullptr, g.y()).integer(nullptr, g.z()).close(']');
  j.open("voxels")
      .integer("inner", r.grid.count(VoxelClass::Inner))
      .integer("surface", r.grid.count(VoxelClass::Surface))
      .integer("outer", r.grid.count(VoxelClass::Outer))
      .close();
  j.integer("inner_groups", r.parts.inner_groups).integer("broad_parts", r.parts.broad_parts)
      .integer("narrow_parts", r.parts.narrow_parts).integer("absorbed_parts", r.parts.absorbed_parts);
  j.open("obbs", '[');
  for (const OrientedBox& b : r.parts.narrow_boxes) {
    j.open().vec("center", b.center);
    j.open("axes", '[');
    for (int k = 0; k < 3; ++k) j.vec(nullptr, b.axes.col(k));
    j.close(']').vec("extents", 2.0 * b.half_extents).close();
  }
  j.close(']');
  j.integer("voxels_added_for_manifold", r.partial.voxels_added_for_manifold);
  j.str("union_path", r.union_path);
  j.str("cage_source", r.cage_source);
  j.open("far_pieces", '[');
  for (const FarPiece& p : r.far_pieces)
    j.open().integer("vertices", p.vertices).num("size", p.size).num("distance", p.distance).close();
  j.close(']').boolean("far_pieces_dropped", r.far_pieces_dropped);
  write_symmetry(j, r.symmetry);
  if (r.max_cage_vertices > 0)
    j.open("vertex_budget").integer("max", r.max_cage_vertices).boolean("met", r.vertex_budget_met).close();
  if (!r.union_fallback_reason.empty()) j.str("union_fallback_reason", r.union_fallback_reason);
  j.open("auto").boolean("used", r.auto_sized).boolean("converged", r.auto_size.converged);
  if (r.auto_sized) j.str("rule", r.auto_size.rule).num("mu0", r.auto_size.mu0).num("mu1", r.auto_size.mu1);
  j.open("iterations", '[');
  for (const auto& it : r.auto_size.iterations)
    j.open().num("voxel_size", it.voxel_size).num("f", it.f).integer("narrow_parts", it.narrow_parts)
        .integer("inner_voxels", it.inner_voxels).num("broad_fraction", it.broad_fraction)
        .num("partial_volume", it.partial_volume).num("largest_box_share", it.largest_box_share)
        .boolean("shell", it.shell).close();
  j.close(']');
  j.open("finalists", '[');
  for (const auto& f : r.auto_finalists)
    j.open().num("voxel_size", f.voxel_size).num("E_c", f.quality).integer("cage_vertices", f.cage_vertices).close();
  j.close(']').close();
  j.open("refine").integer("coplanar_merges", r.refine_stats.coplanar_merges)
      .integer("close_merges", r.refine_stats.close_merges).integer("refused", r.refine_stats.refused)
      .integer("shrink_moves", r.refine_stats.shrink_moves).close();
  j.open("tighten").boolean("ran", r.tighten_target > 0);
  if (r.tighten_target > 0)
    j.integer("target_vertices", r.tighten_target).num("method_volume", r.method_volume)  // 0: not refined
        .num("tightened_volume", r.tightened_volume).integer("collapses", r.tighten_stats.collapses)
        .integer("moves", r.tighten_stats.moves).integer("flips", r.tighten_stats.flips)
        .integer("refused", r.tighten_stats.refused).num("collapse_ms", r.tighten_stats.collapse_ms)
        .num("sweep_ms", r.tighten_stats.sweep_ms);
  if (r.tighten_target > 0 && r.cage_source != "voxels" && r.voxel_cage_vertices > 0)
    j.integer("voxel_cage_vertices", r.voxel_cage_vertices);
  if (r.tighten_target > 0 && r.reference_size > 0.0)
    j.num("reference_voxel_size", r.reference_size).integer("reference_vertices", r.reference_vertices);
  j.close();
  j.open("timings_ms")
      .num("load", model.load_ms)
      .num("auto_size", r.ms.auto_size)
      .num("voxelize", r.ms.voxelize)
      .num("decompose", r.ms.decompose)
      .num("partial_cages", r.ms.partial_cages)
      .num("union", r.ms.union_)
      .num("refine", r.ms.refine)
      .num("wrap", r.ms.wrap)
      .num("tighten", r.ms.tighten)
      .num("evaluate", r.ms.evaluate)
      .num("total", total_ms)
      .close();
  write_quality(j, r.evaluation);
  j.close();
  return j.text();
}

std::string evaluation_report_json(const ModelInfo& model, const std::string& cage_path,
                                   const Evaluation& e, double evaluate_ms) {
  Json j;
  j.open();
  write_model(j, model);
  j.str("cage_path", cage_path);
  j.open("timings_ms").num("load", model.load_ms).num("evaluate", evaluate_ms).close();
  write_quality(j, e);
  j.close();
  return j.text();
}

}  // namespace cagekit
