// The model as Algorithm 1 searches it (for the measuring tools): unit-scaled, in its PCA box's
// frame, with the box centred at the origin.
#pragma once
#include <string>

#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/unit_scale.hpp"

namespace cagekit {

struct SearchedModel {
  Mesh model;
  OrientedBox box;
  double unit = 1.0;  // world lengths per unit-scaled length
};

inline SearchedModel searched_model(const std::string& path) {
  const Mesh world = load_mesh(path);
  const double unit = unit_scale(world.V);
  const Mesh scaled = scaled_down(world, unit);
  const OrientedBox world_box = validated_model_box(scaled);
  SearchedModel m{world_to_box(world_box, scaled), OrientedBox{}, unit};
  m.box.half_extents = world_box.half_extents;
  return m;
}

}  // namespace cagekit
