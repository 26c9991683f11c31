// pinch-studio: chords and picking rays, skeleton editing with undo, and the real program driven by a script
// (headless, OSMesa) and in a window (Xvfb).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <thread>

#include "generation_job.h"
#include "orbit_camera.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/render/image.h"
#include "pinch/render/renderer.h"
#include "skeleton_editor.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Studio, ChordMidpointIsTheMiddleOfTheSolidAlongTheRay) {
  const core::Mesh box = test::box_mesh({10, 20, 5}, {40, 20, 10});  // x 10±20, y 20±10, z 5±5
  const auto p = studio::chord_midpoint(box, {13, 22, 100}, {0, 0, -1});
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p - Eigen::Vector3d(13, 22, 5)).norm(), 0.0, 1e-9);
  // slanted: entry at z = 10, exit at z = 0 along (1, 0, -1)/√2 from (0, 22, 20)
  const auto q = studio::chord_midpoint(box, {0, 22, 20}, Eigen::Vector3d(1, 0, -1).normalized());
  ASSERT_TRUE(q);
  EXPECT_NEAR((*q - Eigen::Vector3d(15, 22, 5)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(studio::chord_midpoint(box, {100, 100, 100}, {0, 0, -1}));
}

TEST(Studio, PickingRayPassesThroughTheProjectedPoint) {
  studio::OrbitCamera cam;
  cam.target = {10, 50, 0};
  cam.distance = 300;
  for (const auto view : {render::ViewDirection::kIso, render::ViewDirection::kTop, render::ViewDirection::kFront}) {
    cam.standard(view);
    render::DrawList l;
    l.camera = cam.camera();
    const Eigen::Vector3d x(30, 80, 7);
    const Eigen::Vector2d px = render::Renderer::project(l, x, 800, 500);
    const auto [o, d] = cam.ray(px.x(), px.y(), 800, 500);
    const Eigen::Vector3d closest = o + d * (x - o).dot(d);
    EXPECT_NEAR((closest - x).norm(), 0.0, 1e-6) << render::name(view);
  }
}

TEST(Studio, EditorChainsBranchesJoinsAndUndoes) {
  studio::SkeletonEditor e;
  e.add_node({0, 0, 0});
  e.add_node({0, 10, 0});
  e.add_node({0, 20, 0});
  ASSERT_EQ(e.skeleton().segments.size(), 2u);
  e.click_node(1);  // branch from the middle node
  e.add_node({10, 10, 0});
  ASSERT_EQ(e.skeleton().segments.size(), 3u);
  EXPECT_EQ(e.skeleton().segments[2][0], 1);
  e.click_node(0);  // join back to the first node: a loop
  ASSERT_EQ(e.skeleton().segments.size(), 4u);
  e.click_node(3);  // already joined to 0: no duplicate
  EXPECT_EQ(e.skeleton().segments.size(), 4u);
  e.delete_node(1);  // its three segments go, later nodes renumber
  EXPECT_EQ(e.skeleton().nodes.size(), 3u);
  ASSERT_EQ(e.skeleton().segments.size(), 1u);
  EXPECT_EQ(e.skeleton().segments[0], (std::array<int, 2>{2, 0}));
  EXPECT_TRUE(e.undo());
  EXPECT_EQ(e.skeleton().nodes.size(), 4u);
  EXPECT_EQ(e.skeleton().segments.size(), 4u);
  while (e.undo()) {}
  EXPECT_TRUE(e.skeleton().nodes.empty());
  EXPECT_TRUE(e.redo());
  EXPECT_EQ(e.skeleton().nodes.size(), 1u);
}

TEST(Studio, ScriptDrawsASkeletonByClicksGeneratesAndMatchesTheReference) {
  const std::string dir = test::temp_dir(), script = dir + "/script.txt", skel = dir + "/skeleton.json", png = dir + "/studio.png";
  {
    std::ofstream s(script);
    s << "open " << test::source_path("assets/parts/conrod/conrod.stl") << " mm\n"
      << "gripper " << test::source_path("assets/grippers/parallel_jaw_50.json") << "\n"
      << "view top\nclick-world -24.3 3.2 0\nclick-world 0 40 0\nclick-world 0 100 0\nkey esc\n"
      << "save-skeleton " << skel << "\nset delta_d 6\ngenerate\nscreenshot " << png << "\n";
  }
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + script + " --size 1000x640", &out), 0) << out;
  // the clicks put the nodes on the shank's mid-plane (the con-rod is symmetric about z = 0), where clicked
  const core::Skeleton s = io::read_skeleton(skel);
  ASSERT_EQ(s.nodes.size(), 3u);
  ASSERT_EQ(s.segments.size(), 2u);
  // (where the first chord is not symmetric, at the pockets' ends, the middle rises and shifts along the ray)
  const double xs[] = {-24.3, 0, 0}, ys[] = {3.2, 40, 100};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.nodes[i].x(), xs[i], 0.2) << i;
    EXPECT_NEAR(s.nodes[i].y(), ys[i], 0.2) << i;
    EXPECT_NEAR(s.nodes[i].z(), 0.0, 1e-6) << i;
  }
  // the same skeleton and Δd through the command line give the same counts
  std::string cli;
  ASSERT_EQ(test::run(test::pinch_binary() + " generate " + test::source_path("assets/parts/conrod/conrod.stl") + " --units mm -s " +
                          skel + " -g " + test::source_path("assets/grippers/parallel_jaw_50.json") + " --delta-d 6 -o " + dir +
                          "/cli.h5 --json", &cli), 0) << cli;
  const auto j = nlohmann::json::parse(cli.substr(cli.find('{')));
  const std::string expected = "generated " + std::to_string(j["samples"].get<int>()) + " samples: " +
                               std::to_string(j["feasible"].get<int>()) + " feasible, " + std::to_string(j["stable_feasible"].get<int>()) +
                               " stable, " + std::to_string(j["robust"].get<int>()) + " robust";
  EXPECT_NE(out.find(expected), std::string::npos) << out << "\nexpected: " << expected;
  const render::Image actual = render::read_png(png);
  const std::string reference = test::source_path("screenshots/studio_scripted.png");
  if (std::getenv("PINCH_UPDATE_SCREENSHOTS")) {
    const char* ci = std::getenv("CI");
    ASSERT_FALSE(ci && std::string(ci) == "true") << "refusing to update reference screenshots under CI=true";
    render::write_png(reference, actual);
    GTEST_SKIP() << "updated " << reference;
  }
  const render::ImageDiff d = render::compare_images(actual, render::read_png(reference), 8);
  ASSERT_TRUE(d.same_size);
  if (d.differing_fraction > 0.005) render::write_png(dir + "/diff.png", d.difference);
  EXPECT_LE(d.differing_fraction, 0.005) << "PSNR " << d.psnr_db << " dB; actual " << png << ", diff " << dir << "/diff.png";
}

TEST(Studio, ScriptErrorsNameTheLineAndExitNonZero) {
  const std::string dir = test::temp_dir(), script = dir + "/bad.txt";
  std::ofstream(script) << "open /nonexistent/part.stl\n";
  std::string out;
  EXPECT_NE(test::run(test::studio_binary() + " --script " + script, &out), 0);
  EXPECT_NE(out.find("line 1"), std::string::npos) << out;
  std::ofstream(script) << "# fine\nfly away\n";
  EXPECT_NE(test::run(test::studio_binary() + " --script " + script, &out), 0);
  EXPECT_NE(out.find("line 2: unknown command fly"), std::string::npos) << out;
}

TEST(Studio, WindowOpensThePartUnderADisplay) {
  if (!test::has_display()) GTEST_SKIP() << "no DISPLAY";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + test::temp_dir() + " " + test::studio_binary() + " " + test::source_path("assets/parts/conrod/conrod.stl") +
                          " --units mm -s " + test::source_path("assets/parts/conrod/skeleton.json") + " --frames 10", &out), 0) << out;
  EXPECT_NE(out.find("skeleton"), std::string::npos) << out;
}

TEST(Studio, AutosavedSkeletonSurvivesAKillAndComesBackWithThePart) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string env = "PINCH_STATE_DIR=" + dir + "/state ";
  std::ofstream(dir + "/draw.txt") << "open " << part << " mm\nview top\nclick-world 0 40 0\nclick-world 0 100 0\n"
                                   << "click-world 13.16 -20.66 0\nkey del\nset delta_d 7\nframes 2\nkill\n";
  std::string out;
  EXPECT_NE(test::run(env + test::studio_binary() + " --script " + dir + "/draw.txt", &out), 0) << "killed";
  std::ofstream(dir + "/reopen.txt") << "open " << part << " mm\nsave-skeleton " << dir << "/recovered.json\n"
                                     << "save-session " << dir << "/session.json\n";
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/reopen.txt", &out), 0) << out;
  EXPECT_NE(out.find("recovered the autosaved skeleton"), std::string::npos) << out;
  const core::Skeleton s = io::read_skeleton(dir + "/recovered.json");
  // three clicks, then Delete took the third (active) node and its segment away
  ASSERT_EQ(s.nodes.size(), 2u);
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_NEAR(s.nodes[1].y(), 100.0, 0.2);
  // and the session's settings: the changed delta_d came back too
  EXPECT_NE(out.find("recovered the autosaved session"), std::string::npos) << out;
  EXPECT_EQ(nlohmann::json::parse(core::read_file(dir + "/session.json"))["params"]["delta_d"].get<double>(), 7.0);
}

TEST(Studio, InspectNominalAndPileAgreeWithTheCommandLine) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string gripper = test::source_path("assets/grippers/parallel_jaw_50.json");
  const std::string skel = dir + "/skeleton.json", nominal = dir + "/nominal.json";
  // a shank-and-big-end skeleton drawn by clicks, Δd 6, the best grasp made nominal, pile seed 1 rated
  std::ofstream(dir + "/s.txt") << "open " << part << " mm\ngripper " << gripper << "\nview top\nclick-world -24.3 3.2 0\n"
                                << "click-world 0 40 0\nclick-world 0 100 0\nkey esc\nsave-skeleton " << skel << "\nset delta_d 6\n"
                                << "generate\nmode inspect\ninspect-best\nadd-nominal\nsave-nominal " << nominal << "\npile 1\n"
                                << "screenshot " << dir << "/pile.png\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/s.txt --size 800x500", &out), 0) << out;
  // the same through the command line: generate, select the top 10 %, the same pile, evaluate {G} and {N}
  const std::string pinch = test::pinch_binary();
  std::string cli;
  ASSERT_EQ(test::run(pinch + " generate " + part + " --units mm -s " + skel + " -g " + gripper + " --delta-d 6 -o " + dir + "/g.h5", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " select " + dir + "/g.h5 --top 10% -o " + dir + "/top.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " pile " + part + " --units mm -s " + skel + " --seed 1 -o " + dir + "/pile.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " evaluate " + dir + "/pile.json --units mm --grasps " + dir + "/top.json --nominal " + nominal +
                          " --json", &cli), 0) << cli;
  const auto j = nlohmann::json::parse(cli.substr(cli.find('{')));
  const std::string expected = "pile 1: {G} " + std::to_string(j["generated"]["valid_options"].get<int>()) + " valid picking options (" +
                               std::to_string(j["generated"]["grasps"].get<int>()) + " grasps), {N} " +
                               std::to_string(j["nominal"]["valid_options"].get<int>()) + " (1 grasps)";
  EXPECT_NE(out.find(expected), std::string::npos) << out << "\nexpected: " << expected;
  // the render filter "top 10" of the database draws exactly what `pinch select --top 10%` wrote
  const std::string common = pinch + " render --part " + part + " --units mm --view top --size 400x300 --grasps ";
  ASSERT_EQ(test::run(common + dir + "/g.h5 --filter top --top 10 -o " + dir + "/a.png", &cli), 0) << cli;
  ASSERT_EQ(test::run(common + dir + "/top.json -o " + dir + "/b.png", &cli), 0) << cli;
  const render::ImageDiff same = render::compare_images(render::read_png(dir + "/a.png"), render::read_png(dir + "/b.png"), 0);
  EXPECT_EQ(same.max_channel_difference, 0);
  // the nominal grasp is the database's best sample by Q
  const core::GraspSet db = io::read_grasp_db(dir + "/g.h5");
  const auto best = std::max_element(db.scores.Q.begin(), db.scores.Q.end()) - db.scores.Q.begin();
  const auto n = io::read_nominal_grasps(nominal);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_NEAR((n[0].pose().matrix() - db.samples[best].pose.matrix()).norm(), 0.0, 1e-9);
}

TEST(Studio, SessionSavesAndRestoresTheWholeState) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string env = "PINCH_STATE_DIR=" + dir + "/state ";
  std::ofstream(dir + "/a.txt") << "open " << part << " mm\ngripper " << test::source_path("assets/grippers/parallel_jaw_50.json")
                                << "\nview top\nclick-world 0 40 0\nclick-world 0 100 0\nset delta_d 6\nset mu 0.4\ngenerate\n"
                                << "inspect-best\nadd-nominal\nsave-skeleton " << dir << "/a_skel.json\nsave-nominal " << dir
                                << "/a_nom.json\nsave-session " << dir << "/s.pinch.json\n";
  std::string out;
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/a.txt", &out), 0) << out;
  std::ofstream(dir + "/b.txt") << "load-session " << dir << "/s.pinch.json\nsave-skeleton " << dir << "/b_skel.json\nsave-nominal "
                                << dir << "/b_nom.json\n";
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/b.txt", &out), 0) << out;
  const core::Skeleton a = io::read_skeleton(dir + "/a_skel.json"), b = io::read_skeleton(dir + "/b_skel.json");
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.segments, b.segments);
  const auto na = io::read_nominal_grasps(dir + "/a_nom.json"), nb = io::read_nominal_grasps(dir + "/b_nom.json");
  ASSERT_EQ(na.size(), 1u);
  ASSERT_EQ(nb.size(), 1u);
  EXPECT_NEAR((na[0].pose().matrix() - nb[0].pose().matrix()).norm(), 0.0, 1e-12);
  const core::GraspSet db = io::read_grasp_db(dir + "/s.pinch.json.h5");
  EXPECT_EQ(db.scores.mu, 0.4) << "the session's parameters made its grasp set";
  // a broken session leaves a one-line error naming the file and field
  std::ofstream(dir + "/bad.json") << R"({"format": "pinch-session", "version": 1, "part": {"file": "x.stl"}})";
  std::ofstream(dir + "/c.txt") << "load-session " << dir << "/bad.json\n";
  EXPECT_NE(test::run(env + test::studio_binary() + " --script " + dir + "/c.txt", &out), 0);
  EXPECT_NE(out.find("bad.json"), std::string::npos) << out;
}

TEST(Studio, RecentPartsAreRememberedAcrossRuns) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string env = "PINCH_STATE_DIR=" + dir + "/state ";
  std::ofstream(dir + "/a.txt") << "open " << part << " mm\n";
  std::string out;
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/a.txt", &out), 0) << out;
  std::ofstream(dir + "/b.txt") << "open-recent 0\n";
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/b.txt", &out), 0) << out;
  EXPECT_NE(out.find("opened " + std::filesystem::path(part).lexically_normal().string()), std::string::npos) << out;
  std::ofstream(dir + "/c.txt") << "open-recent 3\n";
  EXPECT_NE(test::run(env + test::studio_binary() + " --script " + dir + "/c.txt", &out), 0);
}

TEST(Studio, ShiftDragMovesANodeInsideThePartInOneUndoStep) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  std::ofstream(dir + "/a.txt") << "open " << part << " mm\nview top\nclick-world 0 40 0\nclick-world 0 100 0\nkey esc\n"
                                << "drag-world 0 100 0 0 70 0\nsave-skeleton " << dir << "/moved.json\nkey z ctrl\nsave-skeleton " << dir
                                << "/undone.json\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/a.txt", &out), 0) << out;
  const core::Skeleton moved = io::read_skeleton(dir + "/moved.json"), undone = io::read_skeleton(dir + "/undone.json");
  ASSERT_EQ(moved.nodes.size(), 2u);
  EXPECT_NEAR(moved.nodes[1].y(), 70.0, 0.3);
  EXPECT_NEAR(moved.nodes[1].z(), 0.0, 1e-6) << "still at the chord middle";
  EXPECT_NEAR(moved.nodes[0].y(), 40.0, 0.3) << "the other node stays";
  EXPECT_NEAR(undone.nodes[1].y(), 100.0, 0.3) << "one Ctrl+Z undoes the whole drag";
}

TEST(Studio, GlyphsStreamFromTheGenerationJobAsSamplesAreEvaluated) {
  // the job's preview holds every sample with contacts while sampling, then the stable ones as they are
  // scored; at the end it is exactly the finished set's stable grasps, with their q
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  core::Params params;
  params.delta_d = 8.0;
  studio::Job<core::GraspSet> job;
  auto stream = std::make_shared<studio::GenerationPreview>();
  io::GraspSelection preview;
  std::size_t version = 0, updates = 0, largest = 0;
  job.start(studio::generation_work(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")),
                                    describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")), params, stream));
  while (!job.ready()) {
    if (stream->take(preview, version)) ++updates, largest = std::max(largest, preview.grasps.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto set = job.take();
  ASSERT_TRUE(set);
  ASSERT_TRUE(stream->take(preview, version) || updates > 0);
  EXPECT_GT(updates, 1u);
  EXPECT_FALSE(stream->take(preview, version));  // nothing new since
  const auto& sc = set->scores;
  ASSERT_EQ(preview.grasps.size(), sc.count(core::GraspScores::kStable));
  EXPECT_LE(largest, set->feasible());
  for (const auto& g : preview.grasps) {
    const std::size_t i = set->grid.flat(g.index);
    EXPECT_EQ(g.q, sc.q[i]);
    EXPECT_TRUE(g.pose.matrix() == set->samples[i].pose.matrix());
  }
}

TEST(Studio, SuggestedSkeletonReplacesTheDrawnOneInOneUndoStepAndGenerates) {
  // Ctrl+K on the CAD con-rod: the suggestion replaces the drawn segment, Ctrl+Z brings that back, Ctrl+Y the
  // suggestion again, and generation accepts it (every node inside the solid)
  const std::string dir = test::temp_dir(), script = dir + "/suggest.txt";
  std::ofstream(script) << "open " << test::source_path("assets/parts/conrod/conrod.stl") << " mm\n"
                        << "view top\nclick-world 0 40 0\nclick-world 0 100 0\nkey esc\n"
                        << "key K ctrl\nwait\nsave-skeleton " << dir << "/suggested.json\n"
                        << "key Z ctrl\nsave-skeleton " << dir << "/undone.json\n"
                        << "key Y ctrl\nsuggest\nset delta_d 12\ngenerate\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + script + " --size 800x600", &out), 0) << out;
  const core::Skeleton s = io::read_skeleton(dir + "/suggested.json");
  EXPECT_GE(s.segments.size(), 4u);
  EXPECT_GE(s.segments.size(), s.nodes.size());  // the big-end ring is a loop
  EXPECT_EQ(io::read_skeleton(dir + "/undone.json").segments.size(), 1u);
  EXPECT_NE(out.find("generated"), std::string::npos) << out;
}

TEST(Studio, WholeLoopOnARealPartWithKeysAndButtonsOnly) {
  // a new user's loop on a third-party scan-like part, no file edited: open (units guessed), Ctrl+K suggests a
  // skeleton, Ctrl+G generates, inspect the best grasp, add it to {N}, make a pile and rate it
  const std::string bolt = test::shared_path("parts/real/bolt_m12_factory.obj");
  if (!std::filesystem::exists(bolt)) GTEST_SKIP() << "../shared/parts/real/ not present";
  const std::string dir = test::temp_dir(), script = dir + "/loop.txt";
  std::ofstream(script) << "open " << bolt << "\nkey K ctrl\nwait\nkey G ctrl\nwait\nmode inspect\ninspect-best\nadd-nominal\n"
                        << "pile 1\nsave-session " << dir << "/bolt.pinch.json\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + script + " --size 800x600", &out), 0) << out;
  EXPECT_NE(out.find("suggested 1 segments"), std::string::npos) << out;  // a bolt's skeleton is its axis
  EXPECT_NE(out.find("valid picking options"), std::string::npos) << out;
  const auto j = nlohmann::json::parse(core::read_file(dir + "/bolt.pinch.json"));
  EXPECT_EQ(j["nominal"].size(), 1u);
  EXPECT_GT(io::read_grasp_db(dir + "/bolt.pinch.json.h5").scores.count(core::GraspScores::kRobust), 100u);
}
