// The approach check both pick engines run before any physics (pick_common.h).
#include "pick_common.h"

#include "pinch/collide/scene_collider.h"

namespace pinch::bin_picking {

bool approach_is_free(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                      const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                      PickResult& result, std::vector<int>& neighbours) {
  const auto solids = core::open_gripper_solids(gripper);
  // the approach: the open gripper every approach_step mm from the stand-off in, the grasped part included
  const collide::SceneCollider scene(m.part, pile.poses, gripper, pile.spec.walls);
  neighbours = scene.parts_touching(part);
  const Eigen::Vector3d back = -world_T_gripper.linear().col(2);
  // recorded, the approach is shown at approach_speed with the frames' spacing in time (it is checked, not simulated)
  const double frame_spacing = frame_every * spec.time_step * spec.approach_speed;  // mm
  double next_frame = spec.standoff;
  for (double s = spec.standoff; s >= 0.0; s -= spec.approach_step) {
    const Eigen::Isometry3d at = Eigen::Translation3d(back * s) * world_T_gripper;
    const collide::Blocker hit = scene.blocker(at, -1);
    if (frame_every > 0 && s > 0.0 && (s <= next_frame + 1e-9 || !hit.free())) {
      PickFrame frame;
      frame.time = -s / spec.approach_speed;
      frame.parts = pile.poses;
      for (int k = 0; k < 3; ++k) frame.gripper[k] = at * Eigen::Translation3d(solids[k].centre);
      result.frames.push_back(std::move(frame));
      next_frame -= frame_spacing;
    }
    if (!hit.free()) {
      result.outcome = PickOutcome::kCollidedOnApproach;
      result.blocker = hit;
      if (settle) result.after = pile.poses;  // nothing was touched
      return false;
    }
  }
  return true;
}

}  // namespace pinch::bin_picking
