// A gripper model from a maker's description: the Pinch gripper file's choices, and the fully opened hand
// they make, its palm and fingers as meshes in the gripper frame G with Psi_g found on the pads.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/describe/gripper_description.h"

namespace pinch::describe {

/// Which of a link's elements are its solids.
enum class SolidSource : std::uint8_t { kCollision, kVisual };
/// kPrismatic: every actuated joint slides along the pinching direction; kLinkage: the fingers swing (the
/// Robotiq's four-bar), and Psi_g follows the pads' path along the approach while they close.
enum class Closing : std::uint8_t { kPrismatic, kLinkage };
/// Where G's origin is along the approach: kPads, the centre of Psi_g (the paper's grasp point), or kTcp, the
/// declared TCP's height (its x and y stay the pads' centre, so Psi_g stays between the fingers).
enum class GraspPoint : std::uint8_t { kPads, kTcp };
/// The names the Pinch gripper file spells them with: "collision", "visual", "prismatic", "linkage", "pads", "tcp".
std::string_view name(SolidSource s);
std::string_view name(Closing c);
std::string_view name(GraspPoint g);

/// What Pinch needs that a description does not say. Joint values are the description's: mm or rad.
struct GripperChoices {
  std::string name;
  std::string description;       ///< the URDF, xacro or SDF file (absolute once read)
  PackageMap packages;           ///< package name -> folder (absolute once read)
  SolidSource geometry = SolidSource::kCollision;
  std::array<std::vector<std::string>, 2> fingers;  ///< the links of finger 1 and finger 2
  std::vector<std::string> palm;  ///< the palm's links; empty: every link that is not a finger's
  /// the joints that open the hand; each at its "open" value in the fully opened pose and its "closed" value when
  /// shut (unset: the limit that gives the wider, narrower gap)
  struct Actuated {
    std::string joint;
    std::optional<double> open, closed;
  };
  std::vector<Actuated> joints;
  /// pre-shaped: the hand opened only until its pads are this far apart (mm), not fully (the paper's)
  std::optional<double> opening;
  Closing closing = Closing::kPrismatic;
  /// per finger, where its pad is: a link, and optionally the name of one of its collision (or visual) elements;
  /// unset: the finger's face nearest the other finger
  struct Pad {
    std::string link, element;
  };
  std::array<std::optional<Pad>, 2> pads;
  /// the approach direction in the root link's frame; unset: from the palm's centroid towards the pads
  std::optional<Eigen::Vector3d> approach;
  /// the tool centre point a robot program drives to, in a link's frame (mm, roll-pitch-yaw rad)
  struct Tcp {
    std::string link;
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  };
  std::optional<Tcp> tcp;
  GraspPoint grasp_point = GraspPoint::kPads;
};

/// What building the model found, for the recorded file and `pinch describe-gripper`.
struct GripperModelFacts {
  std::map<std::string, double> open, closed;  ///< actuated joint values used
  Eigen::Isometry3d root_T_gripper = Eigen::Isometry3d::Identity();  ///< G in the root link's frame, mm
  std::optional<Eigen::Isometry3d> gripper_T_tcp;                    ///< the declared TCP in G, mm
  double min_opening = 0.0;                      ///< pad gap when closed, mm
  std::array<double, 2> pad_height{0.0, 0.0};    ///< each pad face's extent along the approach, mm
  std::array<double, 2> pad_width{0.0, 0.0};     ///< and across it (along y), mm
};

/// Builds the fully opened hand: every link posed by forward kinematics at the open joint values, its solids
/// (meshes scaled to mm as the description says; boxes, cylinders and spheres meshed) gathered into finger 1,
/// finger 2 and the palm and expressed in G: x from finger 1's pad to finger 2's, z the approach, origin the
/// centre of Psi_g (the overlap of the two pad faces) or at the TCP's height. Errors name `file` (the Pinch gripper file) and the field,
/// or the description and its element (core::InputError).
core::GripperSpec build_gripper(const GripperDescription& d, const GripperChoices& c, const std::string& file,
                                GripperModelFacts* facts = nullptr);

/// The largest extent a single solid of a hand may have (mm): larger is a mesh read in the wrong units.
constexpr double kMaxHandSolidMm = 1000.0;

}  // namespace pinch::describe
