// The MuJoCo pick's phases over a loaded scene (mujoco_pick.cpp builds it, mujoco_phases.cpp runs it).
#pragma once
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "pick_common.h"

namespace pinch::bin_picking {

struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };
struct MujocoScene {
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
};

/// A scene's model and data from its MJCF text, with Pinch's MuJoCo hooks set (the box-hull contacts, warnings
/// kept quiet). Throws core::InputError naming `pile`'s part file when MuJoCo cannot build it.
MujocoScene load_scene(const std::string& xml, const core::Pile& pile);

/// Makes MuJoCo's box-mesh pairs (pads and walls against the part's pieces) use mujoco_box_hull.cpp's test.
void use_box_hull_contacts();

/// Closing, lift and hold, then (with `settle`) the pile left to rest, in the scene of scene_xml: bodies "p<i>" for
/// the parts that move, "palm" on the vertical slide "lift" (actuator 2) with "finger0" and "finger1" on slides "slide0" and "slide1", their velocity
/// servos the actuators 0 and 1, pads "pad0" and "pad1".
PickResult run_mujoco_phases(mjModel& mm, mjData& d, const PileModel::Impl& m, const core::Pile& pile, int part,
                             const std::vector<bool>& moves, const Eigen::Isometry3d& world_T_gripper,
                             const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                             PickResult result);

}  // namespace pinch::bin_picking
