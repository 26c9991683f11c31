// A scene to render: plain data naming the files and view options, saved as JSON; the studio and `pinch render`
// both turn it into a DrawList with build_draw_list, so they show literally the same scenes.
#pragma once
#include <optional>
#include <string>

#include "pinch/render/draw_list.h"

namespace pinch::render {

constexpr long kInspectBest = -2;  ///< Scene::inspect: the grasp with the highest Q

struct Scene {
  int width = 1280, height = 720;             ///< pixels
  std::string view = "iso";                   ///< iso | top | front | camera (use `camera`)
  std::optional<Camera> camera;               ///< world frame, mm
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};
  std::string part, units = "auto";           ///< the part mesh, drawn at the world origin (part frame = world)
  double part_alpha = 1.0;                    ///< < 1: see-through, so the skeleton inside stays visible
  bool wireframe = false;
  std::string skeleton;                       ///< skeleton JSON: segments and nodes
  std::string grasps;                         ///< grasp database (.h5) or grasp set (.json): T glyphs
  std::string filter = "robust";              ///< all | feasible | stable | robust (database only)
  std::string colour_by = "Q";                ///< q | r | Q, normalised by the shown maximum
  double glyph_size = 12.0;                   ///< mm: stem and bar length of the best glyph (scaled by Q̂)
  long inspect = -1;                          ///< sample index (database) or grasp index (set): gripper, section, contacts

  std::string gripper;                        ///< gripper JSON (default: the one recorded in the grasps file)
  std::string pile;                           ///< pile JSON: every part at its pose, candidates coloured
  std::string pile_grasps;                    ///< grasp set to rate the pile with: options numbered by rating
  int candidates = 15;
  bool grid = true, legend = true;
};

/// Strict reader and atomic writer of {"format": "pinch-scene", "version": 1, ...}; paths in the file are taken
/// relative to the file's folder. Throws InputError(path, field, why).
Scene read_scene(const std::string& path);
void write_scene(const std::string& path, const Scene& scene);

/// Loads every file the scene names and builds the geometry. Throws InputError naming the file and field.
DrawList build_draw_list(const Scene& scene);

}  // namespace pinch::render
