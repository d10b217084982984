// Live validity of a cage being edited (issue 24): what fails and where, cheap enough to run
// after every edit of a cage of a few hundred vertices. The same verdict as check_cage
// (cage_checks.hpp) with the offending faces named, against a clearance structure of the model
// built once per model instead of once per check.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/cage_checks.hpp"
#include "core/mesh/model_clearance.hpp"

namespace cagekit {

struct CageValidity {
  CageChecks checks;                      // as check_cage would say
  std::vector<int> faces_meeting_model;   // cage faces that meet the model's surface or points
  std::vector<int> faces_meeting_cage;    // faces that meet another face (self-intersection)
  std::vector<int> faces_turned;          // faces turned over against the reference (if given)
  std::vector<int> offending_faces() const;  // all three lists, ascending, each once
  bool valid() const { return checks.all_pass() && faces_turned.empty(); }
  // "valid", or what fails with counts: "12 model vertices outside, 3 faces meet the model, ...".
  std::string summary() const;
};

// `cage`: a triangle mesh (any; an open or non-manifold one fails closed / manifold and stops
// there). `clearance`: built from `model`. `reference`: positions the faces are compared with
// for turned faces (the cage as it was before the edits; same vertex count), or null.
CageValidity check_cage_validity(const Mesh& cage, const Mesh& model, const ModelClearance& clearance,
                                 const Points* reference = nullptr);

}  // namespace cagekit
