// pinch-studio's files: opening parts and skeletons, the session file and its autosave, recent files, the file browser.
#include "studio_app.h"

#include <imgui.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"

namespace pinch::studio {

bool StudioApp::open_part(const std::string& path, const std::string& units) {
  try {
    doc.data.part = geom::load_part(path, io::parse_units(units));
    scene.part = path;
    scene.units = units;
    doc.data.database.reset();
    doc.editor.reset(core::Skeleton{});
    fit_view({Eigen::Isometry3d::Identity()});
    remember(path);
    status.info("opened " + path + " (" + std::to_string(doc.data.part->mesh.triangles.size()) + " triangles)");
    dirty_ = true;
    const std::string autosave = autosave_path();
    if (std::filesystem::exists(autosave)) {
      try {
        doc.editor.reset(io::read_skeleton(autosave));
        status.text += "; recovered the autosaved skeleton " + autosave;
      } catch (const std::exception& e) {
        status.text += std::string("; the autosaved skeleton is unreadable: ") + e.what();
      }
    }
    // the rest of the last session on this part (gripper, parameters, nominal grasps, view), as autosaved
    if (const std::string s = session_autosave_path(); std::filesystem::exists(s)) {
      try {
        const SessionFile session = parse_session(core::read_file(s), s);
        doc.gripper = session.gripper, doc.params = session.params, doc.nominal = session.nominal;
        if (session.view) apply_session_view(*session.view);
        status.text += "; recovered the autosaved session " + s;
      } catch (const std::exception& e) {
        status.text += std::string("; the autosaved session is unreadable: ") + e.what();
      }
    }
    doc.reset_history();
    autosaved_revision_ = doc.editor.revision();
    autosaved_session_ = doc.data.part ? doc.session_json(scene).dump() : "";
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

std::string StudioApp::state_dir() const {
  if (const char* d = std::getenv("PINCH_STATE_DIR")) return d;
  if (const char* home = std::getenv("HOME")) return (std::filesystem::path(home) / ".local/state/pinch").string();
  return (std::filesystem::temp_directory_path() / "pinch").string();
}

std::string StudioApp::autosave_path() const {
  if (!doc.data.part) return "";
  return (std::filesystem::path(state_dir()) / ("skeleton-" + doc.data.part->sha256.substr(0, 16) + ".json")).string();
}

void StudioApp::remember(const std::string& part) {
  const std::string abs = std::filesystem::absolute(part).lexically_normal().string();
  recent.erase(std::remove(recent.begin(), recent.end(), abs), recent.end());
  recent.insert(recent.begin(), abs);
  if (recent.size() > 8) recent.resize(8);
  try {
    std::filesystem::create_directories(state_dir());
    std::string text;
    for (const auto& r : recent) text += r + "\n";
    core::write_file_atomically((std::filesystem::path(state_dir()) / "recent.txt").string(), text);
  } catch (const std::exception&) {
    // a read-only home loses the list, nothing else
  }
}

void StudioApp::ui_file_browser() {
  if (!browser_open_) return;
  ImGui::SetNextWindowSize(ImVec2(460, 360), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(browser_grippers_ ? "Open gripper###browser" : "Open part###browser", &browser_open_)) return ImGui::End();
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::absolute(browser_dir_, ec).lexically_normal();
  ImGui::TextWrapped("%s", here.string().c_str());
  if (ImGui::Selectable("..")) browser_dir_ = here.parent_path().string();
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
      if (ImGui::Selectable((name + "/").c_str())) browser_dir_ = e.path().string();
    } else if (browser_grippers_) {
      if (ext == ".json" && ImGui::Selectable(name.c_str()) && open_gripper(e.path().string())) browser_open_ = false;
    } else if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".dae") {
      if (ImGui::Selectable(name.c_str()) && open_part(e.path().string())) browser_open_ = false;
    }
  }
  ImGui::End();
}

void StudioApp::apply_session_view(const render::Scene& v) {
  scene.filter = v.filter;
  scene.colour_by = v.colour_by;
  scene.part_alpha = v.part_alpha;
  scene.wireframe = v.wireframe;
  scene.top_percent = v.top_percent;
}

std::string StudioApp::session_autosave_path() const {
  if (!doc.data.part) return "";
  return (std::filesystem::path(state_dir()) / ("session-" + doc.data.part->sha256.substr(0, 16) + ".json")).string();
}

bool StudioApp::save_session(const std::string& path) {
  try {
    if (!doc.data.part) throw std::runtime_error("no part to save a session of");
    nlohmann::json j = doc.session_json(scene);
    if (doc.data.database) {
      io::write_grasp_db(path + ".h5", *doc.data.database);
      j["database"] = std::filesystem::path(path + ".h5").filename().string();
    }
    core::write_file_atomically(path, j.dump(1) + "\n");
    saved_revision_ = doc.editor.revision();
    status.info("saved session " + path);
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

bool StudioApp::load_session(const std::string& path) {
  try {
    // everything is checked before anything of the open session is replaced
    const SessionFile session = parse_session(core::read_file(path), path);
    std::optional<core::GraspSet> db;
    if (!session.database.empty())
      db = io::read_grasp_db((std::filesystem::path(path).parent_path() / session.database).string());
    if (!open_part(session.part_file, session.part_units)) return false;
    doc.editor.reset(session.skeleton);
    doc.gripper = session.gripper;
    doc.params = session.params;
    doc.nominal = session.nominal;
    doc.reset_history();
    doc.data.database = std::move(db);
    if (session.view) apply_session_view(*session.view);
    saved_revision_ = doc.editor.revision();
    status.info("session " + path);
    dirty_ = true;
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

void StudioApp::request_quit() {
  if (unsaved()) quit_prompt_ = true;
  else quit = true;
}

bool StudioApp::open_skeleton(const std::string& path) {
  try {
    doc.editor.reset(io::read_skeleton(path));
    doc.reset_history();
    skeleton_path = path;
    saved_revision_ = doc.editor.revision();
    status.info("skeleton " + path);
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

bool StudioApp::open_gripper(const std::string& path) {
  try {
    const core::GripperSpec g = describe::read_gripper_file(path);
    doc.edit([&] { doc.gripper = g; });
    dirty_ = true;
    if (std::find(gripper_files_.begin(), gripper_files_.end(), path) == gripper_files_.end()) gripper_files_.push_back(path);
    status.info("gripper " + g.name + (g.meshes ? " (described)" : "") + ": generate again to use it");
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

void StudioApp::use_box_gripper() {
  doc.edit([&] { doc.gripper = core::GripperSpec{}; });
  dirty_ = true;
  status.info("box gripper: generate again to use it");
}

bool StudioApp::save_skeleton(const std::string& path) {
  try {
    core::Skeleton s = doc.editor.skeleton();
    if (doc.data.part) s.part_file = doc.data.part->file, s.part_sha256 = doc.data.part->sha256;
    io::write_skeleton(path, s);
    skeleton_path = path;
    saved_revision_ = doc.editor.revision();
    status.info("saved " + path);
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

bool StudioApp::save_nominal(const std::string& path) {
  try {
    io::write_nominal_grasps(path, doc.nominal, doc.data.part ? doc.data.part->file : "");
    status.info("saved " + path);
    return true;
  } catch (const std::exception& e) {
    status.error(e.what());
    return false;
  }
}

}  // namespace pinch::studio
