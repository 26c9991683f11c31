// Any part a user brings: the project's messy variants of the hex nut and the con-rod, and every part of
// ../shared/parts/real, through info -> suggest-skeleton -> generate -> select -> pile -> evaluate with Table I's
// parameters (piles of 12 parts to stay fast). Each reaches a non-empty online set {G}, or is refused in one line saying why.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "support/test_paths.h"

using namespace pinch;

namespace {
nlohmann::json json_of(const std::string& out) { return nlohmann::json::parse(out.substr(out.find('{'))); }
std::string last_line(const std::string& s) {
  const std::string t = s.substr(0, s.find_last_not_of('\n') + 1);
  return t.substr(t.find_last_of('\n') == std::string::npos ? 0 : t.find_last_of('\n') + 1);
}
}  // namespace

TEST(AnyPart, EveryMessyVariantAndRealPartReachesAnOnlineSetOrSaysWhyNot) {
  const std::string pinch = test::pinch_binary(), gripper = test::source_path("assets/grippers/parallel_jaw_50.json");
  const std::string dir = test::temp_dir();
  std::string out;
  ASSERT_EQ(test::run(pinch + " make-test-parts -o " + dir + "/parts", &out), 0) << out;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/parts")) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 24u);  // the nut, 8 variants of each part, and the 7 hard parts
  if (std::filesystem::exists(test::shared_path("parts/real/SOURCES.md")))
    for (const char* f : {"conrod_ariac.stl", "regulator_ariac.stl", "bolt_m12_factory.obj", "gear_small_factory.obj",
                          "bracket_wrs.stl", "housing_cap_wrs.stl", "shaft_d_wrs.stl", "plate_featuretype_trimesh.stl"})
      files.push_back(test::shared_path(std::string("parts/real/") + f));
  // make-test-parts' hard parts (hard_parts.h)
  const std::set<std::string> hard = {"conrod_pinched_edge", "coupling_double_sided", "cup_rolled_rim_metres",
                                      "hammer_inch",         "dome_sheet_metres",     "gear_many_teeth",
                                      "conrod_scan_specks"};
  // the parts that truly cannot give a set, and the word their one-line refusal must hold
  const std::map<std::string, std::string> refusals = {
      {"regulator_ariac", "max_opening"},  // a 70 x 115 mm block: the 50 mm fingers collide wherever they close on it
      {"dome_sheet_metres", "but its rim"},  // a 470 mm open sheet: the fingers reach it only at its rim
      {"cup_rolled_rim_metres", "max_opening"}};  // its suggestion is the cup's axis, and the cup is 95 mm across
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // under sanitizers (three times slower) every kind of damage on the nut, the hard parts and three real parts:
  // each repair path, the wrap, the principal axis and MCF (on the repaired mesh and on a wrap) still run
  std::erase_if(files, [&](const std::string& f) {
    const std::string n = std::filesystem::path(f).stem().string();
    if (hard.count(n)) return false;
    return n.rfind("conrod_", 0) == 0 ? n != "conrod_ariac" : n.rfind("hex_nut", 0) != 0 && n != "gear_small_factory" &&
                                                                  n != "bolt_m12_factory";
  });
#endif
  int reached = 0;
  for (const std::string& part : files) {
    const std::string name = std::filesystem::path(part).stem().string(), base = dir + "/" + name;
    SCOPED_TRACE(name);
    ASSERT_EQ(test::run(pinch + " info --json " + part, &out), 0) << out;
    const auto info = json_of(out);
    EXPECT_GT(info["volume_mm3"].get<double>(), 0.0);
    EXPECT_TRUE(info["closed"].get<bool>() || info["repair"]["wrapped"].get<bool>()) << out;
    // Table I's delta_d: the few positions along d of a small part are what is at stake. Under sanitizers the two
    // large hard parts (there for their repair and suggestion paths) take 6 mm: an eighth of the samples
    std::string dd = "3";
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
    if (name == "hammer_inch" || name == "conrod_pinched_edge") dd = "6";
#endif
    int rc = test::run(pinch + " suggest-skeleton " + part + " --delta-d " + dd + " -o " + base + ".skel.json", &out);
    if (rc == 0)
      rc = test::run(pinch + " generate " + part + " -s " + base + ".skel.json -g " + gripper + " --delta-d " + dd + " -o " +
                       base + ".h5 --json", &out);
    if (rc == 0) rc = test::run(pinch + " select " + base + ".h5 -o " + base + ".top.json", &out);
    if (rc != 0) {
      ASSERT_TRUE(refusals.count(name)) << out;
      EXPECT_NE(last_line(out).find(refusals.at(name)), std::string::npos) << out;
      EXPECT_FALSE(std::filesystem::exists(base + ".top.json"));
      continue;
    }
    EXPECT_FALSE(refusals.count(name)) << name << " now reaches a set: take it off the refusals";
    ASSERT_EQ(test::run(pinch + " pile " + part + " -s " + base + ".skel.json --count 12 --seed 1 -o " + base +
                            ".pile.json --json", &out), 0) << out;
    EXPECT_LT(json_of(out)["max_penetration_mm"].get<double>(), 1.5) << out;
    ASSERT_EQ(test::run(pinch + " evaluate " + base + ".pile.json --grasps " + base + ".top.json --json", &out), 0) << out;
    const auto eval = json_of(out);
    EXPECT_GT(eval["generated"]["grasps"].get<int>(), 0) << out;
    ++reached;
  }
  EXPECT_GE(reached, static_cast<int>(files.size()) - static_cast<int>(refusals.size()));
}
