// The studio document's one undo history over the skeleton and the settings, and the command table's shortcuts.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "commands.h"
#include "document.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(StudioDocument, SkeletonAndSettingsStepsUndoInTheOrderTheyWereMade) {
  studio::Document doc;
  doc.editor.add_node({0, 0, 0});                     // step 1: skeleton
  doc.edit([&] { doc.params.mu = 0.8; });              // step 2: settings
  doc.editor.add_node({0, 40, 0});                    // step 3: skeleton
  doc.edit([&] { doc.gripper.max_opening = 42.0; });  // step 4: settings
  ASSERT_EQ(doc.editor.skeleton().nodes.size(), 2u);
  ASSERT_TRUE(doc.undo());  // 4
  EXPECT_EQ(doc.gripper.max_opening, core::GripperSpec{}.max_opening);
  EXPECT_EQ(doc.editor.skeleton().nodes.size(), 2u);
  ASSERT_TRUE(doc.undo());  // 3
  EXPECT_EQ(doc.editor.skeleton().nodes.size(), 1u);
  EXPECT_EQ(doc.params.mu, 0.8);
  ASSERT_TRUE(doc.undo());  // 2
  EXPECT_EQ(doc.params.mu, core::Params{}.mu);
  EXPECT_EQ(doc.editor.skeleton().nodes.size(), 1u);
  ASSERT_TRUE(doc.undo());  // 1
  EXPECT_TRUE(doc.editor.skeleton().nodes.empty());
  EXPECT_FALSE(doc.undo());
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(doc.redo());
  EXPECT_FALSE(doc.redo());
  EXPECT_EQ(doc.editor.skeleton().nodes.size(), 2u);
  EXPECT_EQ(doc.params.mu, 0.8);
  EXPECT_EQ(doc.gripper.max_opening, 42.0);
}

TEST(StudioDocument, AnEditThatChangesNothingIsNoStepAndANewStepForgetsTheRedo) {
  studio::Document doc;
  doc.begin_edit();
  doc.end_edit();  // a slider grabbed and let go where it was
  EXPECT_FALSE(doc.can_undo());
  doc.edit([&] { doc.params.alpha = 3.0; });
  doc.edit([&] { doc.nominal.push_back({"N1", {1, 2, 3}, {0, 0, 1}, {1, 0, 0}}); });
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.nominal.empty());
  EXPECT_TRUE(doc.can_redo());
  doc.editor.add_node({0, 0, 0});  // a skeleton step after an undo
  EXPECT_FALSE(doc.can_redo());
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.editor.skeleton().nodes.empty());
  EXPECT_EQ(doc.params.alpha, 3.0);
  doc.reset_history();  // a new part or session
  EXPECT_FALSE(doc.can_undo());
}

TEST(StudioCommands, EveryShortcutIsOneCommandsAndEveryCommandHasAMenu) {
  std::set<std::pair<int, bool>> keys;
  std::set<std::string> ids;
  for (const studio::Command& c : studio::commands()) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_TRUE(std::string(c.menu) == "File" || std::string(c.menu) == "Edit" || std::string(c.menu) == "View") << c.id;
    if (c.shortcut.key != studio::Shortcut::kNone)
      EXPECT_TRUE(keys.insert({c.shortcut.key, c.shortcut.ctrl}).second) << c.id << " shares " << studio::shortcut_text(c.shortcut);
  }
  EXPECT_EQ(studio::with_shortcut("generate"), "Generate (Ctrl+G)");
  EXPECT_EQ(studio::with_shortcut("delete-node"), "Delete node (Del)");
  EXPECT_EQ(studio::find_command("nonsense"), nullptr);
}

TEST(StudioCommands, ASettingChangedInAScriptIsUndoneByTheUndoShortcut) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  std::ofstream(dir + "/a.txt") << "open " << part << " mm\nset mu 0.8\nsave-session " << dir << "/one.json\nkey z ctrl\n"
                                << "save-session " << dir << "/undone.json\nrun redo\nsave-session " << dir << "/redone.json\n"
                                << "key 2\nset mu 11\n";
  std::string out;
  EXPECT_NE(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/a.txt", &out), 0);
  EXPECT_NE(out.find("a.txt: line 9: mu: must be a number from 0 to 10"), std::string::npos) << out;
  auto mu = [&](const std::string& f) {
    return nlohmann::json::parse(std::ifstream(dir + "/" + f))["params"]["mu"].get<double>();
  };
  EXPECT_EQ(mu("one.json"), 0.8);
  EXPECT_EQ(mu("undone.json"), core::Params{}.mu);
  EXPECT_EQ(mu("redone.json"), 0.8);
}
