// The studio's commands with their menu, label and shortcut: one table that the menus, the key handler, the buttons
// and the script's `run` read, so that a shortcut is written once.
#pragma once
#include <span>
#include <string>
#include <string_view>

namespace pinch::studio {

class StudioApp;

/// A key: an ASCII capital or digit, or one of the named keys below; with or without Ctrl.
struct Shortcut {
  static constexpr int kNone = 0, kEscape = -1, kDelete = -2;
  int key = kNone;
  bool ctrl = false;
};

struct Command {
  const char* id;     ///< the script's name for it ("undo")
  const char* menu;   ///< "File", "Edit" or "View"
  const char* label;  ///< the menu item
  Shortcut shortcut;
  bool (*enabled)(const StudioApp&);
  void (*run)(StudioApp&);
};

std::span<const Command> commands();
/// The command named `id`, or nullptr.
const Command* find_command(std::string_view id);
/// "Ctrl+Z", "Esc", "F", or "" for none: what the menus show.
std::string shortcut_text(const Shortcut& s);
/// A button's label with its shortcut: "Generate (Ctrl+G)".
std::string with_shortcut(const char* id);

/// Runs every command whose shortcut was pressed this frame (ImGui's keyboard state) and is enabled.
void run_pressed_shortcuts(StudioApp& app);
/// The menu items of one menu, in table order.
void menu_items(StudioApp& app, const char* menu);
/// One command's menu item (for menus that mix commands with other widgets).
void menu_item(StudioApp& app, const char* id);

}  // namespace pinch::studio
