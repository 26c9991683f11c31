// Strict reader of the studio's session file.
#include "session_file.h"

#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"
#include "pinch/render/scene.h"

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
  s.gripper = io::parse_gripper(nested("gripper"), file + ": gripper");
  s.params = io::parse_params(nested("params"), file + ": params");
  if (f.has("nominal")) s.nominal = io::parse_nominal_grasps(f.raw("nominal").dump(), file, "nominal", true);
  if (f.has("view")) {
    io::JsonFields v(f.raw("view"), file, "view");
    SessionView view;
    view.filter = v.string_or("filter", view.filter);
    if (!render::is_filter_name(view.filter)) v.fail("filter", "expected all, feasible, stable, robust or top");
    view.colour_by = v.string_or("colour_by", view.colour_by);
    if (!render::is_colour_by_name(view.colour_by)) v.fail("colour_by", "expected q, r or Q");
    view.part_alpha = v.number_or("part_alpha", view.part_alpha, 0.0, 1.0);
    view.wireframe = v.boolean_or("wireframe", view.wireframe);
    view.top_percent = v.number_or("top_percent", view.top_percent, 0.0, 100.0);
    if (!(view.top_percent > 0)) v.fail("top_percent", "expected 0 < share <= 100");
    v.finish();
    s.view = view;
  }
  s.database = f.string_or("database", "");
  f.finish();
  return s;
}

}  // namespace pinch::studio
