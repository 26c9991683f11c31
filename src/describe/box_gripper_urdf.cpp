// The box gripper as URDF text and the Pinch gripper file that points at it.
#include "pinch/describe/box_gripper_urdf.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace pinch::describe {

namespace {
std::string m(double mm) {  // mm to URDF's metres, with every digit
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", mm / 1000.0);
  return b;
}
std::string box(const char* name, double cx, double cz, double sx, double sy, double sz) {
  return "    <collision name=\"" + std::string(name) + "\"><origin xyz=\"" + m(cx) + " 0 " + m(cz) + "\" rpy=\"0 0 0\"/>" +
         "<geometry><box size=\"" + m(sx) + " " + m(sy) + " " + m(sz) + "\"/></geometry></collision>\n";
}
}  // namespace

std::string box_gripper_urdf(const core::GripperSpec& g) {
  const auto solids = core::open_gripper_solids(g);
  const double z_tip = g.insertion_depth, z_root = z_tip - g.finger_length, z_pad = z_tip - g.pad_length;
  std::string u = "<?xml version=\"1.0\"?>\n<!-- the box gripper \"" + g.name + "\" written by Pinch (describe::box_gripper_urdf) -->\n";
  u += "<robot name=\"pinch_box_gripper\">\n  <link name=\"palm\">\n";
  u += box("palm", 0.0, solids[2].centre.z(), g.palm_width, g.palm_depth, g.palm_height);
  u += "  </link>\n";
  for (int f = 0; f < 2; ++f) {
    const double side = f == 0 ? -1.0 : 1.0;  // finger 1 at -x; its link frame sits on its inner face
    const std::string n = "finger_" + std::to_string(f + 1);
    u += "  <link name=\"" + n + "\">\n";
    u += box("finger", side * 0.5 * g.finger_thickness, 0.5 * (z_root + z_pad), g.finger_thickness, g.finger_width, z_pad - z_root);
    u += box("pad", side * 0.5 * g.finger_thickness, 0.5 * (z_pad + z_tip), g.finger_thickness, g.finger_width, g.pad_length);
    u += "  </link>\n";
    u += "  <joint name=\"" + n + "_joint\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"" + n + "\"/>" +
         "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"" + (f == 0 ? "-1" : "1") + " 0 0\"/>" +
         "<limit lower=\"0\" upper=\"" + m(0.5 * g.max_opening) + "\" effort=\"100\" velocity=\"0.1\"/>" +
         (f == 1 ? "<mimic joint=\"finger_1_joint\"/>" : "") + "</joint>\n";
  }
  return u + "</robot>\n";
}

std::string box_gripper_file(const core::GripperSpec& g, const std::string& urdf_path) {
  const nlohmann::json j{{"format", "pinch-gripper"}, {"version", 2}, {"units", "mm"}, {"name", g.name + " (as URDF)"},
                         {"description", urdf_path}, {"geometry", "collision"}, {"fingers", {"finger_1", "finger_2"}},
                         {"palm", {"palm"}}, {"joints", {{"finger_1_joint", {{"open", 0.5 * g.max_opening}, {"closed", 0.0}}}}},
                         {"closing", "prismatic"},
                         {"pads", {{{"link", "finger_1"}, {"element", "pad"}}, {{"link", "finger_2"}, {"element", "pad"}}}},
                         {"approach", {0.0, 0.0, 1.0}}, {"tcp", {{"link", "palm"}, {"xyz_mm", {0.0, 0.0, 0.0}}}},
                         {"grasp_point", "tcp"}};
  return j.dump(2) + "\n";
}

}  // namespace pinch::describe
