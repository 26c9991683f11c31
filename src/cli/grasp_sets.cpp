// The pile verbs' shared pieces: grasp poses, the recorded gripper, ratings as JSON.
#include "grasp_sets.h"

#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/io/pile_file.h"

#include "pinch/core/error.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/io/json_files.h"

namespace pinch::cli {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Eigen::Isometry3d> poses_of(const io::GraspSelection& s) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& g : s.grasps) out.push_back(g.pose);
  return out;
}

std::vector<Eigen::Isometry3d> poses_of(const std::vector<io::NominalGraspEntry>& n) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& g : n) out.push_back(g.pose());
  return out;
}

core::GripperSpec gripper_of(const io::GraspSelection& s, const std::string& path, const std::string& override_path) {
  if (!override_path.empty()) return describe::read_gripper_file(override_path);
  if (s.gripper_json.empty() || s.gripper_json == "{}") throw core::InputError(path, "gripper", "missing: pass --gripper");
  return describe::parse_gripper_file(s.gripper_json, path + " (gripper)", ".");
}

nlohmann::json blame_json(const bin_picking::PileRating& r) {
  using Kind = collide::Blocker::Kind;
  std::size_t count[6] = {};
  for (const auto& c : r.all)
    for (const collide::Blocker& b : c.blocked_by) ++count[static_cast<int>(b.kind)];
  nlohmann::json j{{"free", count[int(Kind::kFree)]}, {"ground", count[int(Kind::kGround)]}, {"wall", count[int(Kind::kWall)]},
                   {"unreachable", count[int(Kind::kUnreachable)]}, {"other_parts", count[int(Kind::kPart)]}};
  if (count[int(Kind::kSensed)] > 0) j["sensed_cloud"] = count[int(Kind::kSensed)];  // on sensed piles only
  return j;
}

nlohmann::json rating_json(const bin_picking::PileRating& r, const std::vector<std::string>& names) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < r.ranked.size(); ++k) {
    const auto& c = r.ranked[k];
    list.push_back({{"rank", k + 1}, {"part", c.part}, {"free_grasps", c.free_grasps.size()}, {"best_grasp", c.best},
                    {"best_name", c.best >= 0 && c.best < static_cast<int>(names.size()) ? names[c.best] : ""},
                    {"free", c.free_grasps}});
    if (!c.turned.empty()) {  // the free grasps that are free only moved: turned toward straight down, or raised
      list.back()["turned"] = nlohmann::json::array();
      for (const auto& t : c.turned)
        if (!c.is_raised(t.first)) list.back()["turned"].push_back(t.first);
      if (!c.raised.empty()) list.back()["raised"] = c.raised;
    }
  }
  return list;
}

RatedPileInputs load_rated_pile_inputs(const std::string& pile_path, const std::string& grasps_path,
                                       const std::string& gripper_override, const PartArgs& part_args) {
  RatedPileInputs in{io::read_pile(pile_path), io::read_grasp_selection(grasps_path), {}, {}};
  in.gripper = gripper_of(in.set, grasps_path, gripper_override);
  in.part = part_args.load_recorded(in.pile.part_file, in.pile.part_sha256, pile_path, "part.sha256", "pile", in.gripper.max_opening);
  return in;
}

}  // namespace pinch::cli
