// The table of the studio's commands (commands.h) and the ImGui code that reads it for menus and shortcuts.
#include "commands.h"

#include <imgui.h>

#include <array>
#include <cstring>

#include "studio_app.h"

namespace pinch::studio {

namespace {
using render::ViewDirection;
bool always(const StudioApp&) { return true; }
bool has_part(const StudioApp& a) { return bool(a.session.doc.data.part); }

constexpr std::array kCommands{
    Command{"open", "File", "Open part...", {'O', true}, always, [](StudioApp& a) { a.browser.show(false); }},
    Command{"open-gripper", "File", "Open gripper...", {}, always, [](StudioApp& a) { a.browser.show(true); }},
    Command{"load-skeleton", "File", "Load skeleton", {}, always, [](StudioApp& a) { a.session.open_skeleton(a.menu.skeleton_path); }},
    Command{"save-skeleton", "File", "Save skeleton", {'S', true}, always, [](StudioApp& a) { a.session.save_skeleton(a.menu.skeleton_path); }},
    Command{"save-session", "File", "Save session", {}, has_part, [](StudioApp& a) { a.session.save_session(a.menu.session_path); }},
    Command{"load-session", "File", "Load session", {}, always, [](StudioApp& a) { a.session.load_session(a.menu.session_path); }},
    Command{"quit", "File", "Quit", {'Q', true}, always, [](StudioApp& a) { a.request_quit(); }},
    Command{"undo", "Edit", "Undo", {'Z', true}, [](const StudioApp& a) { return a.session.doc.can_undo(); },
            [](StudioApp& a) { a.session.doc.undo(); }},
    Command{"redo", "Edit", "Redo", {'Y', true}, [](const StudioApp& a) { return a.session.doc.can_redo(); },
            [](StudioApp& a) { a.session.doc.redo(); }},
    Command{"end-chain", "Edit", "End chain", {Shortcut::kEscape}, always, [](StudioApp& a) { a.session.doc.editor.end_chain(); }},
    Command{"delete-node", "Edit", "Delete node", {Shortcut::kDelete},
            [](const StudioApp& a) { return a.session.doc.editor.active() >= 0; },
            [](StudioApp& a) { a.session.doc.editor.delete_node(a.session.doc.editor.active()); }},
    Command{"suggest", "Edit", "Suggest a skeleton", {'K', true},
            [](const StudioApp& a) { return has_part(a) && !a.session.suggesting(); }, [](StudioApp& a) { a.session.suggest_skeleton(); }},
    Command{"generate", "Edit", "Generate", {'G', true},
            [](const StudioApp& a) { return has_part(a) && !a.session.doc.editor.skeleton().segments.empty() && !a.session.generating(); },
            [](StudioApp& a) { a.session.generate(); }},
    Command{"fit", "View", "Fit to part", {'F'}, always, [](StudioApp& a) { a.set_view(ViewDirection::kCamera); }},
    Command{"iso", "View", "Iso", {'1'}, always, [](StudioApp& a) { a.set_view(ViewDirection::kIso); }},
    Command{"top", "View", "Top", {'2'}, always, [](StudioApp& a) { a.set_view(ViewDirection::kTop); }},
    Command{"front", "View", "Front", {'3'}, always, [](StudioApp& a) { a.set_view(ViewDirection::kFront); }},
};

int key_index(int key) {
  // ImGui 1.86 indexes keys by the platform's codes; GLFW's letters and digits are their ASCII capitals
  if (key == Shortcut::kEscape) return ImGui::GetKeyIndex(ImGuiKey_Escape);
  if (key == Shortcut::kDelete) return ImGui::GetKeyIndex(ImGuiKey_Delete);
  return key;
}
}  // namespace

std::span<const Command> commands() { return kCommands; }

const Command* find_command(std::string_view id) {
  for (const Command& c : kCommands)
    if (id == c.id) return &c;
  return nullptr;
}

std::string shortcut_text(const Shortcut& s) {
  if (s.key == Shortcut::kNone) return "";
  const std::string key = s.key == Shortcut::kEscape ? "Esc" : s.key == Shortcut::kDelete ? "Del" : std::string(1, char(s.key));
  return s.ctrl ? "Ctrl+" + key : key;
}

std::string with_shortcut(const char* id) {
  const Command* c = find_command(id);
  const std::string keys = shortcut_text(c->shortcut);
  return keys.empty() ? c->label : std::string(c->label) + " (" + keys + ")";
}

void run_pressed_shortcuts(StudioApp& app) {
  const ImGuiIO& io = ImGui::GetIO();
  for (const Command& c : kCommands)
    if (c.shortcut.key != Shortcut::kNone && c.shortcut.ctrl == io.KeyCtrl &&
        ImGui::IsKeyPressed(key_index(c.shortcut.key)) && c.enabled(app))
      c.run(app);
}

void menu_item(StudioApp& app, const char* id) {
  const Command& c = *find_command(id);
  if (ImGui::MenuItem(c.label, shortcut_text(c.shortcut).c_str(), false, c.enabled(app))) c.run(app);
}

void menu_items(StudioApp& app, const char* menu) {
  for (const Command& c : kCommands)
    if (!std::strcmp(c.menu, menu)) menu_item(app, c.id);
}

}  // namespace pinch::studio
