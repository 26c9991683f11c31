// The studio's main menu bar (File with its path fields, Edit, View) and its file browser for parts and grippers.
#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "commands.h"
#include "studio_app.h"

namespace pinch::studio {

void MenuBar::draw(StudioApp& app) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    menu_item(app, "open");
    ImGui::InputText("part", part_path, sizeof part_path);
    if (ImGui::MenuItem("Open the part at this path")) app.session.open_part(part_path);
    if (ImGui::BeginMenu("Recent parts", !app.session.recent.empty())) {
      for (const auto& r : app.session.recent)
        if (ImGui::MenuItem(r.c_str())) {
          app.session.open_part(std::string(r));  // a copy: opening it reorders the list
          break;
        }
      ImGui::EndMenu();
    }
    ImGui::InputText("skeleton", skeleton_path, sizeof skeleton_path);
    menu_item(app, "load-skeleton");
    menu_item(app, "save-skeleton");
    ImGui::InputText("session", session_path, sizeof session_path);
    menu_item(app, "save-session");
    menu_item(app, "load-session");
    menu_item(app, "quit");
    ImGui::EndMenu();
  }
  for (const char* menu : {"Edit", "View"})
    if (ImGui::BeginMenu(menu)) {
      menu_items(app, menu);
      ImGui::EndMenu();
    }
  ImGui::EndMainMenuBar();
}

void FileBrowser::draw(StudioApp& app) {
  if (!open) return;
  ImGui::SetNextWindowSize(ImVec2(460, 360), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(grippers ? "Open gripper###browser" : "Open part###browser", &open)) return ImGui::End();
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::absolute(dir, ec).lexically_normal();
  ImGui::TextWrapped("%s", here.string().c_str());
  if (ImGui::Selectable("..")) dir = here.parent_path().string();
  std::vector<std::filesystem::directory_entry> entries;
  for (const auto& e : std::filesystem::directory_iterator(here, std::filesystem::directory_options::skip_permission_denied, ec))
    entries.push_back(e);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return std::make_pair(!a.is_directory(), a.path().filename()) < std::make_pair(!b.is_directory(), b.path().filename());
  });
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (e.is_directory()) {
      if (ImGui::Selectable((name + "/").c_str())) dir = e.path().string();
    } else if (grippers) {
      if (ext == ".json" && ImGui::Selectable(name.c_str()) && app.session.open_gripper(e.path().string())) open = false;
    } else if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".dae") {
      if (ImGui::Selectable(name.c_str()) && app.session.open_part(e.path().string())) open = false;
    }
  }
  ImGui::End();
}

}  // namespace pinch::studio
