// Proportional (soft) editing (issue 24): how much each vertex follows a transform of the
// selection, by its distance to the nearest selected vertex, as Blender's proportional editing.
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

enum class Falloff { Smooth, Linear, Sharp };

// The weight at `r` radii from the selection: 1 at 0, 0 from 1 on, decreasing between. Smooth:
// 1 - (3x^2 - 2x^3) of r (flat at both ends); linear: 1 - r; sharp: (1 - r)^2.
double falloff_weight(Falloff falloff, double r);

// Per point: 1 when selected; otherwise falloff_weight of (distance to the nearest selected
// point) / radius (0 without a radius or a selection). O(points x selected).
std::vector<double> soft_selection_weights(const Points& points, const std::vector<char>& selected, double radius,
                                           Falloff falloff);

}  // namespace cagekit
