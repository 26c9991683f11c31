// A scene to render: plain data naming the files and view options (its file and its loading: scene/scene_file.h);
// the studio and `pinch render` both turn it into a DrawList with build_draw_list, so they show literally the same
// scenes.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "pinch/core/gripper.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/pile.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"
#include "pinch/core/grasp_selection.h"
#include "pinch/render/draw_list.h"
#include "pinch/render/view_options.h"

namespace pinch::render {

constexpr long kInspectBest = -2;  ///< Scene::inspect: the grasp with the highest Q
/// More glyphs than this are drawn as 1-pixel line T's instead of solid bars (the studio's "all samples" view).
constexpr std::size_t kSolidGlyphLimit = 4000;

/// mm: glyphs, skeleton nodes, contacts and the grid have their nominal sizes on parts with at least this bounding-box
/// diagonal, and shrink in proportion on smaller ones.
constexpr double kDrawnPartDiagonal = 150.0;

struct Scene {
  int width = 1280, height = 720;             ///< pixels
  ViewDirection view = ViewDirection::kIso;  ///< kCamera: use `camera`
  std::optional<Camera> camera;               ///< world frame, mm
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};
  std::string part, units = "auto";           ///< the part mesh, drawn at the world origin (part frame = world)
  double part_alpha = 1.0;                    ///< < 1: see-through, so the skeleton inside stays visible
  bool wireframe = false;
  std::string skeleton;                       ///< skeleton JSON: segments and nodes
  std::string grasps;                         ///< grasp database (.h5) or grasp set (.json): T glyphs
  GlyphFilter filter = GlyphFilter::kRobust;  ///< which samples of a database (a set: every grasp)
  double top_percent = 10.0;                  ///< filter "top": this share of the robust grasps, best by Q
  ColourBy colour_by = "Q";                   ///< a measure's name, normalised by the shown maximum
  double glyph_size = 12.0;                   ///< mm: stem and bar length of the best glyph (scaled by Q̂) on a part of
                                              ///< kDrawnPartDiagonal or more; in proportion on smaller parts
  long inspect = -1;                          ///< sample index (database) or grasp index (set): gripper, section, contacts

  std::string gripper;                        ///< gripper JSON (default: the one recorded in the grasps file)
  std::string pile;                           ///< pile JSON: every part at its pose, candidates coloured
  std::string pile_grasps;                    ///< grasp set to rate the pile with: options numbered by rating (the
                                              ///< caller rates it into SceneData::pile_options)
  int candidates = 15;
  bool grid = true, legend = true;
};

/// What a scene's files hold, loaded once: the studio keeps its own (an edited skeleton, a fresh grasp set) and
/// rebuilds the draw list from it; `pinch render` loads it from the files.
struct SceneData {
  std::optional<geom::Part> part;
  std::optional<core::Skeleton> skeleton;
  std::optional<core::GraspSet> database;
  std::optional<core::GraspSelection> selection;
  std::optional<core::Pile> pile;
  std::optional<core::GraspSelection> pile_selection;
  std::optional<core::PileOptions> pile_options;  ///< the pile rated with pile_selection (bin_picking::shown_options)
  std::optional<core::GripperSpec> gripper;  ///< default: the one recorded with the grasps
  /// A gripper in motion (a simulated pick): world_T_solid of its three solids in core::open_gripper_solids' order,
  /// each drawn about its own centre; with a pile, drawn instead of the first option's open gripper.
  std::optional<std::array<Eigen::Isometry3d, 3>> gripper_solids;
};
/// The geometry of the scene's layers from loaded data; the scene's file names are only used in messages.
DrawList build_draw_list(const Scene& scene, const SceneData& data);

}  // namespace pinch::render
