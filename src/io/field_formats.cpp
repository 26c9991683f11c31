// The field's text and array formats (field_formats.h): graspnet .npy, MoveIt YAML, GraspIt! XML, VGN CSV.
#include "pinch/io/field_formats.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace pinch::io {

namespace {
constexpr double kM = 1e-3;  // mm to m

// shortest text that reads back to the same double
std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
  return s;
}

// a YAML double-quoted scalar: names are free text
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') { out += "\\n"; continue; }
    out += c;
  }
  return out + "\"";
}

std::string xml_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

Eigen::Isometry3d part_T_base(const FieldExport& e, const ExportGrasp& g) { return g.part_T_gripper * e.hand.gripper_T_base; }

std::string yaml_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + num(v[k]);
  return s + "]";
}

std::string yaml_names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + quoted(v[k]);
  return s + "]";
}
}  // namespace

std::vector<double> ExportHand::joint_values(double gap) const {
  const double span = max_opening - min_opening;
  const double t = span > 0 ? std::clamp((gap - min_opening) / span, 0.0, 1.0) : 1.0;
  std::vector<double> v(joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) v[k] = closed[k] + t * (open[k] - closed[k]);
  return v;
}

Eigen::Matrix3d graspnet_R_from_gripper(const Eigen::Matrix3d& R) {
  Eigen::Matrix3d out;
  out << R.col(2), R.col(0), R.col(1);  // x approach (G's z), y closing (G's x), z = x × y (G's y)
  return out;
}

Eigen::Matrix3d vgn_R_from_gripper(const Eigen::Matrix3d& R) {
  Eigen::Matrix3d out;
  out << -R.col(1), R.col(0), R.col(2);  // y closing (G's x), z approach (G's z), x = y × z (G's -y)
  return out;
}

std::string graspnet_npy(const FieldExport& e) {
  std::vector<float> rows;
  for (const ExportGrasp& g : e.grasps) {
    const Eigen::Matrix3d R = graspnet_R_from_gripper(g.part_T_gripper.linear());
    const Eigen::Vector3d t = g.part_T_gripper.translation() * kM;
    const double row[4] = {g.score, g.width * kM, e.hand.finger_width * kM, e.hand.insertion_depth * kM};
    for (double v : row) rows.push_back(static_cast<float>(v));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rows.push_back(static_cast<float>(R(r, c)));
    for (int k = 0; k < 3; ++k) rows.push_back(static_cast<float>(t[k]));
    rows.push_back(static_cast<float>(e.object_id));
  }
  // NPY 1.0: magic, header length, a Python dict literal padded with spaces to a multiple of 64 bytes, then the data
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(e.grasps.size()) + ", 17), }";
  const std::size_t total = 10 + header.size() + 1;
  header += std::string((64 - total % 64) % 64, ' ') + "\n";
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  static_assert(sizeof(float) == 4);
  for (float f : rows) {  // little-endian float32
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int b = 0; b < 4; ++b) out += static_cast<char>((u >> (8 * b)) & 0xff);
  }
  return out;
}

namespace {
// a JointTrajectory with one point: the hand's joints at `values`
std::string posture(const ExportHand& h, const std::vector<double>& values, const std::string& indent) {
  return indent + "  header: {frame_id: " + quoted(h.base_link) + "}\n" + indent + "  joint_names: " + yaml_names(h.joints) + "\n" +
         indent + "  points:\n" + indent + "    - positions: " + yaml_list(values) + "\n" + indent +
         "      time_from_start: {secs: 0, nsecs: 0}\n";
}

// a GripperTranslation: along `v` (in the base link's frame), the desired distance and half of it as the least
std::string translation(const ExportHand& h, const Eigen::Vector3d& v, double distance_mm) {
  return "    direction:\n      header: {frame_id: " + quoted(h.base_link) + "}\n      vector: {x: " + num(v.x()) + ", y: " + num(v.y()) +
         ", z: " + num(v.z()) + "}\n    desired_distance: " + num(distance_mm * kM) + "\n    min_distance: " + num(0.5 * distance_mm * kM) + "\n";
}
}  // namespace

std::string moveit_grasps_yaml(const FieldExport& e) {
  const ExportHand& h = e.hand;
  // the approach (G's z) in the base link's frame
  const Eigen::Vector3d approach = h.gripper_T_base.linear().transpose() * Eigen::Vector3d::UnitZ();
  std::ostringstream y;
  y << "# moveit_msgs/Grasp list written by pinch export from " << e.database << "\n"
    << "# grasp_pose: the pose of " << h.base_link << " (the end-effector's parent link) in frame " << e.frame_id
    << "; metres; quaternion x, y, z, w. grasp_quality: " << e.score_name << ". postures: joints in m or rad\n";
  for (const ExportGrasp& g : e.grasps) {
    const Eigen::Isometry3d T = part_T_base(e, g);
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d p = T.translation() * kM;
    y << "- id: " << quoted("pinch_" + std::to_string(g.sample)) << "\n";
    y << "  pre_grasp_posture:\n" << posture(h, h.open, "  ");
    y << "  grasp_posture:\n" << posture(h, h.joint_values(g.width), "  ");
    y << "  grasp_pose:\n    header: {frame_id: " << quoted(e.frame_id) << "}\n    pose:\n      position: {x: " << num(p.x())
      << ", y: " << num(p.y()) << ", z: " << num(p.z()) << "}\n      orientation: {x: " << num(q.x()) << ", y: " << num(q.y())
      << ", z: " << num(q.z()) << ", w: " << num(q.w()) << "}\n";
    y << "  grasp_quality: " << num(g.score) << "\n";
    y << "  pre_grasp_approach:\n" << translation(h, approach, e.approach_distance);
    y << "  post_grasp_retreat:\n" << translation(h, -approach, e.retreat_distance);
    y << "  post_place_retreat:\n" << translation(h, -approach, e.retreat_distance);
    y << "  max_contact_force: 0\n  allowed_touch_objects: []\n";
  }
  return y.str();
}

std::string moveit_gripper_yaml(const FieldExport& e) {
  const ExportHand& h = e.hand;
  const Eigen::Isometry3d tcp_T_base = h.gripper_T_tcp.inverse() * h.gripper_T_base;
  const Eigen::Vector3d t = tcp_T_base.translation() * kM, rpy = tcp_T_base.linear().eulerAngles(2, 1, 0).reverse();
  std::ostringstream y;
  y << "# MoveIt Grasps end-effector config for " << quoted(h.name) << ", written by pinch export; metres\n"
    << "base_link: " << quoted(h.base_link) << "\n"
    << "hand:\n  end_effector_name: \"hand\"\n  end_effector_type: \"finger\"\n"
    << "  grasp_resolution: 0.005\n  angle_resolution: 15\n"
    << "  grasp_max_depth: " << num(h.pad_length * kM) << "\n  grasp_min_depth: " << num(0.25 * h.pad_length * kM) << "\n"
    << "  grasp_depth_resolution: 0.005\n"
    << "  approach_distance_desired: " << num(e.approach_distance * kM) << "\n  retreat_distance_desired: " << num(e.retreat_distance * kM)
    << "\n  lift_distance_desired: 0.02\n  grasp_padding_on_approach: 0.005\n"
    << "  define_tcp_by_name: false\n  tcp_name: \"tcp\"\n"
    << "  tcp_to_eef_mount_transform: [" << num(t.x()) << ", " << num(t.y()) << ", " << num(t.z()) << ", " << num(rpy.x()) << ", "
    << num(rpy.y()) << ", " << num(rpy.z()) << "]\n"
    << "  pregrasp_time_from_start: 0.0\n  grasp_time_from_start: 0.0\n"
    << "  pregrasp_posture: " << yaml_list(h.open) << "\n  grasp_posture: " << yaml_list(h.closed) << "\n"
    << "  joints: " << yaml_names(h.joints) << "\n"
    << "  max_finger_width: " << num(h.max_opening * kM) << "\n  min_finger_width: " << num(h.min_opening * kM) << "\n"
    << "  max_grasp_width: " << num(h.max_opening * kM) << "\n  gripper_finger_width: " << num(h.finger_width * kM) << "\n";
  return y.str();
}

std::string graspit_world_xml(const FieldExport& e) {
  auto full_transform = [](const Eigen::Isometry3d& T) {
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d p = T.translation();
    return "(" + num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z()) + ")[" + num(p.x()) + " " + num(p.y()) + " " +
           num(p.z()) + "]";
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!-- written by pinch export from " << xml_text(e.database) << ": mm, quaternions w first; one robot per grasp"
    << " at the pose of " << xml_text(e.hand.base_link) << ", best first; " << xml_text(e.score_name) << " in each robot's comment -->\n<world>\n";
  x << "  <graspableBody>\n    <filename>" << xml_text(e.part_file) << "</filename>\n    <transform>\n      <fullTransform>"
    << full_transform(Eigen::Isometry3d::Identity()) << "</fullTransform>\n    </transform>\n  </graspableBody>\n";
  for (const ExportGrasp& g : e.grasps) {
    std::vector<double> dofs = e.hand.joint_values(g.width);
    if (e.hand.prismatic)
      for (double& v : dofs) v /= kM;  // GraspIt! takes prismatic DOFs in mm
    std::string values;
    for (double v : dofs) values += num(v) + " ";
    x << "  <!-- sample " << g.sample << ", " << xml_text(e.score_name) << " " << num(g.score) << " -->\n  <robot>\n    <filename>"
      << xml_text(e.graspit_robot) << "</filename>\n    <dofValues>" << values << "</dofValues>\n    <transform>\n      <fullTransform>"
      << full_transform(part_T_base(e, g)) << "</fullTransform>\n    </transform>\n  </robot>\n";
  }
  x << "</world>\n";
  return x.str();
}

std::string vgn_csv(const FieldExport& e) {
  std::ostringstream c;
  c << "scene_id,qx,qy,qz,qw,x,y,z,width,label\n";
  for (const ExportGrasp& g : e.grasps) {
    const Eigen::Isometry3d tcp = g.part_T_gripper * e.hand.gripper_T_tcp;
    const Eigen::Quaterniond q(vgn_R_from_gripper(tcp.linear()));
    const Eigen::Vector3d p = tcp.translation() * kM;
    c << e.scene_id << ',' << num(q.x()) << ',' << num(q.y()) << ',' << num(q.z()) << ',' << num(q.w()) << ',' << num(p.x()) << ','
      << num(p.y()) << ',' << num(p.z()) << ',' << num(g.width * kM) << ',' << (g.success ? 1 : 0) << '\n';
  }
  return c.str();
}

}  // namespace pinch::io
