// Strict reader of the studio's session file.
#include "pinch/scene/scene_file.h"
#include "session_file.h"

#include <filesystem>

#include "pinch/describe/gripper_file.h"
#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"

namespace pinch::studio {

SessionFile parse_session(const std::string& text, const std::string& file) {
  const nlohmann::json j = io::parse_json(text, file);
  io::JsonFields f(j, file);
  f.expect_part_frame_header("pinch-session");
  SessionFile s;
  {
    io::JsonFields p(f.raw("part"), file, "part");
    s.part_file = p.string("file");
    s.part_units = p.string_or("units", s.part_units);
    p.string_or("sha256", "");  // which part the session was made on; the part file itself is what is opened
    p.finish();
  }
  // the nested files are read by their own strict readers, named as the session's fields
  const auto nested = [&](const char* key) {
    if (!f.raw(key).is_object()) f.fail(key, "expected a JSON object");
    return f.raw(key).dump();
  };
  s.skeleton = io::parse_skeleton(nested("skeleton"), file + ": skeleton");
  s.gripper = describe::parse_gripper_file(nested("gripper"), file + ": gripper", std::filesystem::path(file).parent_path().string());
  s.params = io::parse_params(nested("params"), file + ": params");
  if (f.has("nominal")) s.nominal = io::parse_nominal_grasps(f.raw("nominal").dump(), file, "nominal", true);
  if (f.has("view")) {
    io::JsonFields v(f.raw("view"), file, "view");
    render::Scene view;
    scene::read_display_fields(v, view);
    v.finish();
    s.view = view;
  }
  s.database = f.string_or("database", "");
  f.finish();
  return s;
}

}  // namespace pinch::studio
