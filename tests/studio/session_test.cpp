// The studio's Session driven directly, with no ImGui context and no GL context: the pipeline a user clicks
// through, its typed status, a cancelled generation and the fit requests a viewport would carry out.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "session.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Session, RunsGenerationAndAPileWithoutImGuiAndMatchesTheLibrary) {
  ::setenv("PINCH_STATE_DIR", test::temp_dir().c_str(), 1);
  studio::Session s;
  std::vector<studio::FitRequest> fits;
  s.on_fit = [&](const studio::FitRequest& r) { fits.push_back(r); };
  const std::string part = test::source_path("assets/parts/conrod/conrod.stl");
  ASSERT_TRUE(s.open_part(part, "mm")) << s.status.text;
  ASSERT_EQ(fits.size(), 1u);  // the part framed once, from the camera's direction
  EXPECT_FALSE(fits[0].direction);
  ASSERT_TRUE(s.open_skeleton(test::source_path("assets/parts/conrod/skeleton.json"))) << s.status.text;
  ASSERT_TRUE(s.open_gripper(test::source_path("assets/grippers/parallel_jaw_50.json"))) << s.status.text;
  s.doc.params.delta_d = 6.0;  // an eighth of Table I's samples: the test runs under the sanitizers too
  const int before = s.view_revision();
  s.generate();
  s.wait_for_generation();
  ASSERT_FALSE(s.status.failed()) << s.status.text;
  EXPECT_GT(s.view_revision(), before);  // the viewport would draw the new set
  ASSERT_TRUE(s.doc.data.database);
  // the same set as the library's own calls on the same inputs
  core::GraspSet direct = grasp::generate_grasps(*s.doc.data.part, s.doc.editor.skeleton(), s.doc.gripper, s.doc.params);
  grasp::score_grasps(direct, s.doc.params);
  EXPECT_EQ(s.doc.data.database->samples.size(), direct.samples.size());
  EXPECT_EQ(s.doc.data.database->scores.q, direct.scores.q);
  EXPECT_EQ(s.doc.data.database->scores.flags, direct.scores.flags);
  EXPECT_EQ(s.doc.data.database->scores.lambda, direct.scores.lambda);
  EXPECT_GT(direct.scores.count(core::GraspScores::kStable), 0u);

  // a generation cancelled at once brings the previous set back and says so as an error
  const std::vector<double> q = s.doc.data.database->scores.q;
  s.generate();
  EXPECT_TRUE(s.generating());
  s.cancel_generation();
  s.wait_for_generation();
  EXPECT_TRUE(s.status.failed());
  EXPECT_EQ(s.status.text, "error: generation cancelled");
  ASSERT_TRUE(s.doc.data.database);
  EXPECT_EQ(s.doc.data.database->scores.q, q);

  // a pile, rated with {G}: the view asks to frame every part from the iso direction
  s.make_pile(3);
  s.wait_for_pile();
  ASSERT_FALSE(s.status.failed()) << s.status.text;
  ASSERT_TRUE(s.pile());
  EXPECT_TRUE(s.show_pile);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[1].direction, render::ViewDirection::kIso);
  EXPECT_EQ(fits[1].poses.size(), s.pile()->pile.poses.size());
  EXPECT_GE(s.pile()->valid_g, 0);
  EXPECT_EQ(s.pile()->g, grasp::top_by_quality(*s.doc.data.database, 10.0).size());
}
