// The studio session reader: a session reads back what it holds, and every wrong field is an InputError naming it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pinch/core/error.h"
#include "pinch/io/json_files.h"
#include "session_file.h"

using namespace pinch;
using nlohmann::json;

namespace {
json good_session() {
  core::Skeleton skel;
  skel.nodes = {{0, 0, 0}, {0, 40, 0}};
  skel.segments = {{0, 1}};
  core::GripperSpec g;
  g.max_opening = 44.0;
  core::Params p;
  p.delta_d = 7.0;
  return {{"format", "pinch-session"}, {"version", 1}, {"units", "mm"}, {"frame", "part"},
          {"part", {{"file", "/parts/conrod.stl"}, {"units", "mm"}, {"sha256", "ab"}}},
          {"skeleton", json::parse(io::skeleton_to_json(skel))}, {"gripper", json::parse(io::gripper_to_json(g))},
          {"params", json::parse(io::params_to_json(p))},
          {"view", {{"filter", "top"}, {"colour_by", "r"}, {"part_alpha", 0.4}, {"wireframe", true}, {"top_percent", 5.0}}},
          {"nominal", json::array({{{"name", "N1"}, {"point", {1, 2, 3}}, {"approach", {0, 0, 2}}, {"pinch", {1, 0, 0}}}})}};
}
// the field named by reading J as a session, or "accepted"
std::string refused_field(const json& j) {
  try {
    studio::parse_session(j.dump(), "s.pinch.json");
    return "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file().rfind("s.pinch.json", 0), 0u) << e.what();
    return e.field();
  }
}
}  // namespace

TEST(SessionFile, ReadsBackWhatItHolds) {
  const studio::SessionFile s = studio::parse_session(good_session().dump(), "s.pinch.json");
  EXPECT_EQ(s.part_file, "/parts/conrod.stl");
  EXPECT_EQ(s.part_units, "mm");
  EXPECT_EQ(s.skeleton.nodes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.gripper.max_opening, 44.0);
  EXPECT_DOUBLE_EQ(s.params.delta_d, 7.0);
  ASSERT_EQ(s.nominal.size(), 1u);
  EXPECT_DOUBLE_EQ(s.nominal[0].approach.z(), 1.0) << "normalised as in a nominal file";
  ASSERT_TRUE(s.view.has_value());
  EXPECT_EQ(s.view->filter, render::GlyphFilter::kTop);
  EXPECT_EQ(s.view->colour_by, render::ColourBy("r"));
  EXPECT_DOUBLE_EQ(s.view->part_alpha, 0.4);
  EXPECT_TRUE(s.view->wireframe);
  EXPECT_DOUBLE_EQ(s.view->top_percent, 5.0);
  EXPECT_TRUE(s.database.empty());
}

TEST(SessionFile, EveryWrongFieldIsNamed) {
  auto with = [](const json::json_pointer& at, const json& value) {
    json j = good_session();
    j[at] = value;
    return refused_field(j);
  };
  EXPECT_EQ(with(json::json_pointer("/database"), "s.pinch.json.h5"), "accepted");
  EXPECT_EQ(with(json::json_pointer("/format"), 3), "format");
  EXPECT_EQ(with(json::json_pointer("/version"), 1.5e76), "version");
  EXPECT_EQ(with(json::json_pointer("/part/file"), 12), "part.file");
  EXPECT_EQ(with(json::json_pointer("/view/part_alpha"), 2.0), "view.part_alpha");
  EXPECT_EQ(with(json::json_pointer("/view/filter"), "sparkly"), "view.filter");
  EXPECT_EQ(with(json::json_pointer("/view/wireframe"), "yes"), "view.wireframe");
  EXPECT_EQ(with(json::json_pointer("/nominal/0/pinch"), json::array({0, 0, 1})), "nominal[0].pinch");
  EXPECT_EQ(with(json::json_pointer("/skeleton"), json::array()), "skeleton");
  EXPECT_EQ(with(json::json_pointer("/colour"), "Q"), "colour");
  json j = good_session();
  j.erase("params");
  EXPECT_EQ(refused_field(j), "params");
  // a nested file's own fields are named by its reader, the session's field in the file name
  j = good_session();
  j["gripper"]["max_opening"] = -1.0;
  EXPECT_EQ(refused_field(j), "max_opening");
}
