// Region decomposition into broad and narrow parts (paper, section 3.2).
#pragma once
#include <vector>

#include "core/generate/oriented_box.hpp"
#include "core/generate/voxel_grid.hpp"

namespace cagekit {

struct Decomposition {
  // Per voxel (indexed like VoxelGrid::label), -1 where it does not apply.
  std::vector<int> inner_group;  // connected group g_i of an inner voxel (26-neighbourhood)
  std::vector<int> broad_part;   // merged dilated group g_i^m (inner voxels + one surface layer)
  std::vector<int> narrow_part;  // narrow part of a surface voxel outside every dilated group
                                 // (a piece of a split component, see narrow_part_boxes)
  int inner_groups = 0;          // groups before merging
  int broad_parts = 0;           // dilated groups after merging
  int narrow_parts = 0;
  int narrow_components = 0;     // the paper's P_j^n: narrow parts before loose ones are split
  int absorbed_parts = 0;        // shell remnants joined to a broad part (see decompose)
  // One box per narrow part, holding every vertex of every triangle that overlaps the part's
  // voxels, and the loose vertices (see loose_vertices) in them; tight, no margin added. Loose
  // parts are split first (see narrow_part_boxes).
  std::vector<OrientedBox> narrow_boxes;
  // Per model vertex, from its voxel: its broad part, narrow part and narrow component (or -1).
  std::vector<int> vertex_broad_part;
  std::vector<int> vertex_narrow_part;
  std::vector<int> vertex_narrow_component;
  // The paper's P_j^n as it defines them: every group of surface voxels outside the dilated
  // groups, shell remnants included (Algorithm 1's f, auto_voxel_size.hpp); per vertex (or -1).
  int paper_narrow_parts = 0;
  std::vector<int> vertex_paper_narrow_part;
};

// Groups inner voxels, dilates each group by one layer of surface voxels (26-neighbourhood),
// merges groups whose dilations share a surface voxel, groups the remaining surface voxels into
// narrow parts and bounds each by a PCA box. A grid without inner voxels gives no broad part; a
// model without narrow parts gives no box.
// One addition to the paper: a would-be narrow part all of whose voxels touch (26-neighbourhood)
// a dilated group is the second layer of a thick surface shell, not a limb; it joins that group
// (the first one it touches). This keeps enclosure (a triangle meeting only broad voxels lies in
// their union) and avoids dozens of tiny boxes around every broad part.
Decomposition decompose(const Mesh& model, const VoxelGrid& grid);

}  // namespace cagekit
