// The scene's layers, one builder each: part, skeleton, glyphs (with the inspected grasp's gripper, section and
// contacts, and the legend), pile, ground grid. build_draw_list calls them in this order.
#pragma once
#include <Eigen/Geometry>

#include "pinch/render/draw_list.h"
#include "pinch/render/scene.h"

namespace pinch::render {

/// What every layer adds to: the list, the shared unit-cube batch (bars, nodes, gripper boxes), the scene's bounds,
/// and the size factor k (glyphs, nodes and the grid shrink with parts smaller than kDrawnPartDiagonal).
struct LayerTarget {
  DrawList& list;
  MeshBatch& cubes;
  Eigen::AlignedBox3d& box;
  double k;
  core::GripperSpec gripper;
};

void add_part_layer(const Scene& s, const SceneData& d, LayerTarget& t);
void add_skeleton_layer(const SceneData& d, LayerTarget& t);
void add_glyph_layer(const Scene& s, const SceneData& d, LayerTarget& t);
void add_pile_layer(const Scene& s, const SceneData& d, LayerTarget& t);
void add_grid_layer(const SceneData& d, LayerTarget& t);

}  // namespace pinch::render
