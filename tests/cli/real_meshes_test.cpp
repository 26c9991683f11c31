// Every third-party mesh in ../shared/parts/real/ through info, suggest-skeleton, generate and render: sensible
// output, or one clear line refusing it (the open ARIAC con-rod cannot have a suggested skeleton; a 50 mm
// gripper cannot close on the 70 mm regulator block).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
std::string last_line(const std::string& s) {
  const std::string t = s.substr(0, s.find_last_not_of('\n') + 1);
  return t.substr(t.find_last_of('\n') == std::string::npos ? 0 : t.find_last_of('\n') + 1);
}
}  // namespace

TEST(RealMeshes, InfoSuggestGenerateAndRenderGiveOutputOrAClearRefusal) {
  if (!std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) GTEST_SKIP() << "../shared/parts/real/ not present";
  const std::string pinch = test::pinch_binary(), gripper = test::source_path("assets/grippers/parallel_jaw_50.json");
  int generated = 0, refused = 0;
  const std::string base = test::temp_dir();
  for (const char* name : {"conrod_ariac.stl", "regulator_ariac.stl", "bolt_m12_factory.obj", "gear_small_factory.obj",
                           "bracket_wrs.stl", "housing_cap_wrs.stl", "shaft_d_wrs.stl", "plate_featuretype_trimesh.stl"}) {
    SCOPED_TRACE(name);
    const std::string part = test::shared_path(std::string("parts/real/") + name), dir = base + "/" + name;
    std::filesystem::create_directories(dir);
    std::string out;
    ASSERT_EQ(test::run(pinch + " info --json " + part, &out), 0) << out;
    const auto info = nlohmann::json::parse(out.substr(out.find('{')));
    EXPECT_GT(info["volume_mm3"].get<double>(), 0.0);

    // a suggested skeleton, or for a part that cannot have one, the simple one: its longest box axis through the
    // middle of the box
    const std::string skeleton = dir + "/skeleton.json";
    if (test::run(pinch + " suggest-skeleton " + part + " -o " + skeleton, &out) != 0) {
      EXPECT_NE(last_line(out).find(name), std::string::npos) << out;
      EXPECT_NE(last_line(out).find("closed mesh"), std::string::npos) << out;
      const geom::Part p = geom::load_part(part, io::Units::kAuto);
      const auto& b = p.report.bounds;
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (b.size()[k] > b.size()[axis]) axis = k;
      core::Skeleton s;
      Eigen::Vector3d a = (b.min + b.max) / 2, c = a;
      a[axis] = b.min[axis] + 0.2 * b.size()[axis];
      c[axis] = b.min[axis] + 0.8 * b.size()[axis];
      s.nodes = {a, c};
      s.segments = {{0, 1}};
      io::write_skeleton(skeleton, s);
    }
    // the convex pieces the physics gets from it: at most the cap, covering the solid (their hulls hold more)
    ASSERT_EQ(test::run(pinch + " info --json " + part + " --skeleton " + skeleton, &out), 0) << out;
    const auto fit = nlohmann::json::parse(out.substr(out.find('{')))["convex_pieces"];
    EXPECT_GE(fit["count"].get<int>(), 1);
    EXPECT_LE(fit["count"].get<int>(), 12);
    EXPECT_GE(fit["hull_volume_mm3"].get<double>(), info["volume_mm3"].get<double>() * (1 - 1e-9));
    EXPECT_GE(fit["deepest_outside_mm"].get<double>(), 0.0);
    const std::string db = dir + "/grasps.h5";
    const int rc = test::run(pinch + " generate " + part + " -s " + skeleton + " -g " + gripper + " --delta-d 6 -o " + db + " --json", &out);
    std::string render = pinch + " render --part " + part + " -s " + skeleton + " --size 320x200 -o " + dir + "/view.png";
    if (rc == 0) {
      ++generated;
      const auto j = nlohmann::json::parse(out.substr(out.find('{')));
      EXPECT_GT(j["with_contacts"].get<int>(), 0);
      render += " --grasps " + db + " --filter stable";
    } else {
      ++refused;  // one line, naming the gripper and its opening
      EXPECT_NE(last_line(out).find("max_opening"), std::string::npos) << out;
      EXPECT_FALSE(std::filesystem::exists(db));
    }
    ASSERT_EQ(test::run(render, &out), 0) << out;
    EXPECT_GT(std::filesystem::file_size(dir + "/view.png"), 1000u);
  }
  EXPECT_GE(generated, 6);
  EXPECT_LE(refused, 2);
}
