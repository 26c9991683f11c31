// The measure registry end to end: a toy measure registered from this file alone reaches the scores, the database,
// the ranking of `select --by` and the studio's colour-by list; λ in generated sets; p_hold's draws; old databases.
#include <gtest/gtest.h>

#include <cmath>

#include "document.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/hold_probability.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/contacts.h"
#include "pinch/geom/cross_section.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/measures.h"
#include "pinch/grasp/score.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {

// the toy: how many contacts a sample has (more is better, for the test's sake)
const bool kToyRegistered = grasp::register_measure(
    {"contact_count", "", "contacts", "no contacts", "contacts of the sample (a test's toy measure)",
     [](const core::GraspSet& set, const core::Params&) {
       std::vector<double> v;
       for (const auto& s : set.samples) v.push_back(s.contact_count);
       return v;
     }});

struct Generated {
  geom::Part part;
  core::GripperSpec gripper;
  core::Params params;
  core::GraspSet set;
};

const Generated& conrod_set() {
  static const Generated g = [] {
    Generated out{geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre),
                  describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")), core::Params{}, {}};
    const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
    out.set = grasp::generate_grasps(out.part, skeleton, out.gripper, out.params);
    io::record_inputs(out.set, "mm", skeleton, out.gripper, out.params);  // the test writes it
    grasp::score_grasps(out.set, out.params);
    return out;
  }();
  return g;
}

}  // namespace

TEST(Measures, ARegisteredToyReachesScoresDatabaseSelectionAndTheStudioList) {
  ASSERT_TRUE(kToyRegistered);
  EXPECT_FALSE(grasp::register_measure({"lambda", "", "", "", "", [](const core::GraspSet&, const core::Params&) {
                                          return std::vector<double>{};
                                        }}));  // a taken name
  const core::GraspSet& set = conrod_set().set;
  const std::vector<double>* toy = set.scores.values("contact_count");
  ASSERT_NE(toy, nullptr);
  ASSERT_EQ(toy->size(), set.samples.size());
  for (std::size_t i = 0; i < set.samples.size(); ++i) ASSERT_EQ((*toy)[i], set.samples[i].contact_count);
  // ranked by it: the first robust sample has the most contacts of all robust ones
  const auto top = core::top_count_by_measure(set, "contact_count", 5);
  ASSERT_EQ(top.size(), 5u);
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (set.scores.flags[i] & core::GraspScores::kRobust) EXPECT_GE((*toy)[top[0]], (*toy)[i]);
  EXPECT_THROW(core::top_count_by_measure(set, "no_such_measure", 5), core::InputError);

  const std::string db = test::temp_dir() + "/toy.h5";
  io::write_grasp_db(db, set);
  const core::GraspSet back = io::read_grasp_db(db);
  ASSERT_NE(back.scores.values("contact_count"), nullptr);
  EXPECT_EQ(*back.scores.values("contact_count"), *toy);
  EXPECT_EQ(back.scores.lambda, set.scores.lambda);
  EXPECT_EQ(back.scores.binding, set.scores.binding);
  EXPECT_DOUBLE_EQ(back.scores.mass, set.scores.mass);
  EXPECT_DOUBLE_EQ(back.volume, set.volume);

  studio::Document doc;
  doc.data.database = back;
  const auto choices = doc.colour_by_choices();
  EXPECT_NE(std::find(choices.begin(), choices.end(), "contact_count"), choices.end());
  EXPECT_NE(std::find(choices.begin(), choices.end(), "lambda"), choices.end());
  EXPECT_EQ(std::find(choices.begin(), choices.end(), "p_hold"), choices.end());  // not drawn in this set
}

TEST(Measures, LambdaOfAGeneratedSetIsTheClosedFormOfItsOwnContacts) {
  const Generated& g = conrod_set();
  const core::GraspScores& sc = g.set.scores;
  EXPECT_NEAR(sc.mass, core::kDefaultDensity * g.part.report.volume * 1e-9, 1e-12);
  EXPECT_DOUBLE_EQ(g.set.pad_radius, core::pad_contact_radius(g.gripper));
  const grasp::LoadModel model = grasp::load_model(g.set, g.params);
  std::size_t holding = 0, contacts = 0;
  for (std::size_t i = 0; i < g.set.samples.size(); ++i) {
    const auto& s = g.set.samples[i];
    if (s.status != core::GraspStatus::kContacts) {
      EXPECT_EQ(sc.lambda[i], 0.0);
      continue;
    }
    ++contacts;
    const auto lr = grasp::load_resistance(g.set.contacts.data() + s.contact_begin, s.contact_count, s.pose, {},
                                           s.pose.linear().col(2), model);
    EXPECT_EQ(sc.lambda[i], lr.lambda);
    holding += sc.lambda[i] >= 1.0;
  }
  // the con-rod, steel, at 40 N: some of its grasps hold it and some do not
  EXPECT_GT(holding, 0u);
  EXPECT_LT(holding, contacts);
}

TEST(Measures, LambdaPatchIsTheClosedFormOverEachRobustGraspsOwnPatchesOnAnyThreadCount) {
  const Generated& g = conrod_set();
  const std::vector<double> column = grasp::lambda_patch(g.part, g.gripper, g.params, g.set, 2);
  ASSERT_EQ(column.size(), g.set.samples.size());
  ASSERT_EQ(column, grasp::lambda_patch(g.part, g.gripper, g.params, g.set, 1));  // positions on threads: same column
  const grasp::LoadModel model = grasp::load_model(g.set, g.params);
  std::size_t below = 0, above = 0;
  std::vector<geom::SectionSegment> section;
  std::vector<core::Contact> contacts;
  for (std::size_t i = 0; i < g.set.samples.size(); ++i) {
    const auto& s = g.set.samples[i];
    if (!(g.set.scores.flags[i] & core::GraspScores::kRobust)) {
      EXPECT_EQ(column[i], 0.0);
      continue;
    }
    // the patches found again from scratch, where contacts_at slices the part
    ASSERT_EQ(grasp::contacts_at(geom::TriangleIndex(g.part.mesh), g.gripper, s.pose, g.params.epsilon, section, contacts), core::GraspStatus::kContacts);
    const auto pads = grasp::pad_patches(g.part.mesh, geom::triangles_near(g.part.mesh, s.pose.translation(), 1e3), s.pose, g.gripper,
                                         grasp::contact_gap(contacts.data(), contacts.size(), s.pose), g.params.epsilon);
    ASSERT_GT(pads[0].area, 0.0);
    ASSERT_GT(pads[1].area, 0.0);
    EXPECT_EQ(column[i], grasp::load_resistance(contacts.data(), contacts.size(), s.pose, pads, s.pose.linear().col(2), model).lambda);
    below += column[i] < g.set.scores.lambda[i] * (1 - 1e-6);
    above += column[i] > g.set.scores.lambda[i] * (1 + 1e-6);
  }
  // pads on ribs and edges press less than the pad-sized disc, pads flat on the shank's faces more
  EXPECT_GT(below, 0u);
  EXPECT_GT(above, 0u);
}

TEST(Measures, HoldProbabilityIsTheSameBytesOnOneAndTwoThreadsAndTheVerdictWithoutNoise) {
  const Generated& g = conrod_set();
  core::Params p = g.params;
  p.draws = 3;
  grasp::GenerateOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = grasp::hold_probability(g.part, g.gripper, p, g.set, one);
  const auto b = grasp::hold_probability(g.part, g.gripper, p, g.set, two);
  ASSERT_EQ(a.size(), g.set.samples.size());
  EXPECT_EQ(a, b);
  core::Params still = p;
  still.sigma_translation = still.sigma_rotation = still.sigma_mu = still.sigma_mass = still.sigma_com = 0.0;
  still.draws = 1;
  const auto c = grasp::hold_probability(g.part, g.gripper, still, g.set, two);
  std::size_t robust = 0, differs = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!(g.set.scores.flags[i] & core::GraspScores::kRobust)) {
      EXPECT_EQ(c[i], 0.0);
      continue;
    }
    ++robust;
    EXPECT_EQ(c[i], g.set.scores.lambda[i] >= 1.0 ? 1.0 : 0.0) << i;
    differs += a[i] != c[i];
  }
  EXPECT_GT(robust, 0u);
  EXPECT_GT(differs, 0u);  // the noise moves some verdicts
  const grasp::Draw d0 = grasp::standard_draw(7, 0), d1 = grasp::standard_draw(7, 1);
  EXPECT_NE(d0.translation, d1.translation);
  EXPECT_EQ(d0.translation, grasp::standard_draw(7, 0).translation);
}

TEST(Measures, ALayoutVersionOneDatabaseStillReadsWithoutLambda) {
  // written by the Pinch before the measures (the con-rod, parallel_jaw_50, delta_d 30, dtheta = dphi = 1 rad)
  const core::GraspSet old = io::read_grasp_db(test::source_path("tests/data/db/conrod_layout_v1.h5"));
  EXPECT_EQ(old.samples.size(), 168u);
  EXPECT_TRUE(old.scores.present());
  EXPECT_TRUE(old.scores.lambda.empty());
  EXPECT_EQ(old.scores.values("lambda"), nullptr);
  EXPECT_NE(old.scores.values("Q"), nullptr);
}
