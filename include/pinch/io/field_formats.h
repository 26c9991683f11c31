// Grasps in the field's own formats: ACRONYM's HDF5, graspnetAPI's GraspGroup .npy, MoveIt's Grasp messages and
// a MoveIt Grasps gripper config as YAML, a GraspIt! world, and VGN's CSV; each in its own frames and units.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace pinch::io {

/// One grasp as Pinch has it: G in the part frame (mm; G's x pinching, z approach, origin the grasp point).
struct ExportGrasp {
  int sample = 0;                                                  ///< its index in the database
  Eigen::Isometry3d part_T_gripper = Eigen::Isometry3d::Identity();
  double width = 0.0;    ///< mm: the jaw gap when the pads touch the part (the contacts' spread along x)
  double score = 0.0;    ///< the named measure (FieldExport::score_name)
  bool success = false;  ///< the success rule (FieldExport::success_rule)
};

/// The hand as the formats name it. The link whose pose MoveIt, GraspIt! and ACRONYM take is the description's
/// root link (for the box gripper, "palm" of `pinch describe-gripper --write-urdf`, whose frame is G).
struct ExportHand {
  std::string name;                                                  ///< ACRONYM's gripper/type
  std::string base_link = "palm";
  Eigen::Isometry3d gripper_T_base = Eigen::Isometry3d::Identity();  ///< the base link's frame in G, mm
  Eigen::Isometry3d gripper_T_tcp = Eigen::Isometry3d::Identity();   ///< VGN's TCP in G (default the grasp point)
  double max_opening = 0.0, min_opening = 0.0;                       ///< mm between the pads
  double finger_width = 0.0, insertion_depth = 0.0, pad_length = 0.0;  ///< mm
  std::vector<std::string> joints;   ///< the actuated joints
  std::vector<double> open, closed;  ///< their values fully open and closed: m (prismatic) or rad (revolute)
  bool prismatic = true;             ///< the joints are prismatic (GraspIt! takes them in mm), else revolute
  /// the joints' values when the pads are `gap` mm apart: linear between closed (min_opening) and open
  std::vector<double> joint_values(double gap) const;
};

/// What every format is written from.
struct FieldExport {
  std::string database;             ///< the grasp database the grasps come from
  std::string part_file;            ///< the mesh as given to Pinch
  double part_file_to_metre = 1.0;  ///< ACRONYM's object/scale: the mesh file's numbers to metres
  double mass = 0.0;                ///< kg
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< mm, part frame
  double density = 0.0, friction = 0.0;                       ///< kg/m³ and μ
  ExportHand hand;
  std::vector<ExportGrasp> grasps;  ///< best first
  std::string score_name, success_rule;
  std::string frame_id = "part";    ///< MoveIt's grasp_pose header
  std::string scene_id;             ///< VGN's scene_id
  int object_id = 0;                ///< graspnet's object_id
  std::string graspit_robot;        ///< GraspIt!'s robot file
  double approach_distance = 100.0, retreat_distance = 100.0;  ///< mm: MoveIt's desired distances (min: half)
};

/// ACRONYM: grasps/transforms (N×4×4, m, base link in the mesh frame), grasps/qualities/flex/object_in_gripper
/// (N int), object/{file, scale, mass, com, density, friction}, gripper/type; written atomically.
void write_acronym(const std::string& path, const FieldExport& e);
/// graspnetAPI GraspGroup rows, float32 N×17 [score, width, height, depth, R (row-major), t, object_id] in m, its
/// grasp frame x = approach, y = closing, t the grasp point, depth from t to the fingertips: a .npy file's bytes.
std::string graspnet_npy(const FieldExport& e);
/// moveit_msgs/Grasp messages, a YAML list: grasp_pose the base link's pose (m, quaternion x, y, z, w).
std::string moveit_grasps_yaml(const FieldExport& e);
/// A MoveIt Grasps end-effector config (grasp_data YAML) for the hand.
std::string moveit_gripper_yaml(const FieldExport& e);
/// A GraspIt! world: the part at the origin, one robot per grasp at the base link's fullTransform (mm,
/// quaternion w first) with its dofValues.
std::string graspit_world_xml(const FieldExport& e);
/// VGN/GIGA: scene_id,qx,qy,qz,qw,x,y,z,width,label with the TCP's pose (m; y closing, z approach).
std::string vgn_csv(const FieldExport& e);

/// The formats' grasp frames in G, shared by the writers and their tests.
Eigen::Matrix3d graspnet_R_from_gripper(const Eigen::Matrix3d& part_R_gripper);
Eigen::Matrix3d vgn_R_from_gripper(const Eigen::Matrix3d& part_R_gripper);

}  // namespace pinch::io
