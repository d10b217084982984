#include "core/edit/cage_validity.hpp"

#include <algorithm>
#include <iterator>

#include "core/deform/cage_folds.hpp"
#include "core/mesh/mesh_topology.hpp"

namespace cagekit {

std::vector<int> CageValidity::offending_faces() const {
  std::vector<int> all = faces_meeting_model;
  all.insert(all.end(), faces_meeting_cage.begin(), faces_meeting_cage.end());
  all.insert(all.end(), faces_turned.begin(), faces_turned.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

std::string CageValidity::summary() const {
  if (valid()) return "valid";
  std::vector<std::string> parts;
  auto count = [](size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  if (!checks.closed) parts.push_back("not closed");
  if (!checks.manifold) parts.push_back("not 2-manifold");
  if (checks.closed && checks.manifold && !checks.oriented_outward) parts.push_back("not oriented outward");
  if (checks.vertices_outside > 0)
    parts.push_back(count(size_t(checks.vertices_outside), "model vertex outside", "model vertices outside"));
  if (!faces_meeting_model.empty())
    parts.push_back(count(faces_meeting_model.size(), "face meets the model", "faces meet the model"));
  if (!faces_meeting_cage.empty())
    parts.push_back(count(faces_meeting_cage.size(), "face meets the cage", "faces meet the cage"));
  if (!faces_turned.empty()) parts.push_back(count(faces_turned.size(), "face turned over", "faces turned over"));
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

CageValidity check_cage_validity(const Mesh& cage, const Mesh& model, const ModelClearance& clearance,
                                 const Points* reference) {
  CageValidity v;
  CageChecks& c = v.checks;
  const TopologyReport topo = check_topology(cage);
  c.closed = topo.closed;
  c.manifold = topo.manifold;
  c.oriented_outward = topo.oriented && signed_volume(cage) > 0.0;
  if (!c.closed || !c.manifold || !topo.oriented) return v;
  if (reference) {
    const CageFolds folds = find_cage_folds(Mesh{*reference, cage.F}, cage.V);
    v.faces_meeting_cage = folds.intersecting_faces;
    v.faces_turned = folds.inverted_faces;
  } else {
    v.faces_meeting_cage = self_intersecting_faces(cage);
  }
  c.self_intersecting = !v.faces_meeting_cage.empty();
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) {
    auto corner = [&](int k) { return Vec3(cage.V.row(cage.F(f, k)).transpose()); };
    if (!clearance.triangle_is_clear(corner(0), corner(1), corner(2))) v.faces_meeting_model.push_back(int(f));
  }
  c.surfaces_intersect = !v.faces_meeting_model.empty();
  c.vertices_outside = c.oriented_outward ? count_points_not_inside(cage, model.V) : model.V.rows();
  c.encloses = c.closed && c.manifold && c.oriented_outward && !c.self_intersecting && c.vertices_outside == 0 &&
               !c.surfaces_intersect;
  return v;
}

}  // namespace cagekit
