// The session's files: opening parts and skeletons, the session file and its autosave, recent files.
#include "session.h"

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
#include "session_file.h"

namespace pinch::studio {

Session::Session() {
  scene.part_alpha = 0.35;
  scene.legend = true;
  std::ifstream in(std::filesystem::path(state_dir()) / "recent.txt");
  for (std::string line; std::getline(in, line) && recent.size() < 8;)
    if (!line.empty()) recent.push_back(line);
}

void Session::fit(std::optional<render::ViewDirection> direction, std::vector<Eigen::Isometry3d> poses) {
  if (on_fit && doc.data.part) on_fit({direction, std::move(poses)});
}

bool Session::open_part(const std::string& path, const std::string& units) {
  return reporting_errors([&] {
    doc.data.part = geom::load_part(path, io::parse_units(units));
    scene.part = path;
    scene.units = units;
    doc.data.database.reset();
    doc.editor.reset(core::Skeleton{});
    fit({}, {Eigen::Isometry3d::Identity()});
    remember(path);
    status.info("opened " + path + " (" + std::to_string(doc.data.part->mesh.triangles.size()) + " triangles)");
    touch();
    recover_autosaves();
    doc.reset_history();
    autosaved_revision_ = doc.editor.revision();
    autosaved_session_ = doc.data.part ? doc.session_json(scene).dump() : "";
    return true;
  });
}

// what the last session on this part left (skeleton; gripper, parameters, nominal grasps, view), as autosaved
void Session::recover_autosaves() {
  const std::string autosave = autosave_path();
  if (std::filesystem::exists(autosave)) {
    try {
      doc.editor.reset(io::read_skeleton(autosave));
      status.text += "; recovered the autosaved skeleton " + autosave;
    } catch (const std::exception& e) {
      status.text += std::string("; the autosaved skeleton is unreadable: ") + e.what();
    }
  }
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
}

std::string Session::state_dir() const {
  if (const char* d = std::getenv("PINCH_STATE_DIR")) return d;
  if (const char* home = std::getenv("HOME")) return (std::filesystem::path(home) / ".local/state/pinch").string();
  return (std::filesystem::temp_directory_path() / "pinch").string();
}

std::string Session::state_file(const char* kind) const {
  if (!doc.data.part) return "";
  return (std::filesystem::path(state_dir()) / (std::string(kind) + "-" + doc.data.part->sha256.substr(0, 16) + ".json")).string();
}

std::string Session::autosave_path() const { return state_file("skeleton"); }

void Session::remember(const std::string& part) {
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

void Session::apply_session_view(const render::Scene& v) {
  scene.filter = v.filter;
  scene.colour_by = v.colour_by;
  scene.part_alpha = v.part_alpha;
  scene.wireframe = v.wireframe;
  scene.top_percent = v.top_percent;
}

std::string Session::session_autosave_path() const { return state_file("session"); }

bool Session::save_session(const std::string& path) {
  return reporting_errors([&] {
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
  });
}

bool Session::load_session(const std::string& path) {
  return reporting_errors([&] {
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
    touch();
    return true;
  });
}

bool Session::open_skeleton(const std::string& path) {
  return reporting_errors([&] {
    doc.editor.reset(io::read_skeleton(path));
    doc.reset_history();
    skeleton_path = path;
    saved_revision_ = doc.editor.revision();
    status.info("skeleton " + path);
    return true;
  });
}

bool Session::open_gripper(const std::string& path) {
  return reporting_errors([&] {
    const core::GripperSpec g = describe::read_gripper_file(path);
    doc.edit([&] { doc.gripper = g; });
    touch();
    if (std::find(gripper_files.begin(), gripper_files.end(), path) == gripper_files.end()) gripper_files.push_back(path);
    status.info("gripper " + g.name + (g.meshes ? " (described)" : "") + ": generate again to use it");
    return true;
  });
}

void Session::use_box_gripper() {
  doc.edit([&] { doc.gripper = core::GripperSpec{}; });
  touch();
  status.info("box gripper: generate again to use it");
}

bool Session::save_skeleton(const std::string& path) {
  return reporting_errors([&] {
    core::Skeleton s = doc.editor.skeleton();
    if (doc.data.part) s.part_file = doc.data.part->file, s.part_sha256 = doc.data.part->sha256;
    io::write_skeleton(path, s);
    skeleton_path = path;
    saved_revision_ = doc.editor.revision();
    status.info("saved " + path);
    return true;
  });
}

bool Session::save_nominal(const std::string& path) {
  return reporting_errors([&] {
    io::write_nominal_grasps(path, doc.nominal, doc.data.part ? doc.data.part->file : "");
    status.info("saved " + path);
    return true;
  });
}

// the skeleton and the session's settings, each written when it changed since the last autosave
void Session::autosave() {
  if (doc.data.part && doc.editor.revision() != autosaved_revision_) {
    try {
      std::filesystem::create_directories(std::filesystem::path(autosave_path()).parent_path());
      core::Skeleton s = doc.editor.skeleton();
      s.part_file = doc.data.part->file, s.part_sha256 = doc.data.part->sha256;
      io::write_skeleton(autosave_path(), s);  // written to a temporary file, then renamed
    } catch (const std::exception& e) {
      status.error(std::string("autosave: ") + e.what());
    }
    autosaved_revision_ = doc.editor.revision();
  }
  // the session's settings whenever they changed (a few kB of JSON compared each frame; the grasp set is not
  // autosaved: it is regenerated from them)
  if (doc.data.part) {
    std::string now = doc.session_json(scene).dump();
    if (now != autosaved_session_) {
      try {
        core::write_file_atomically(session_autosave_path(), now + "\n");
        autosaved_session_ = std::move(now);
      } catch (const std::exception& e) {
        status.error(std::string("autosave: ") + e.what());
      }
    }
  }
}

}  // namespace pinch::studio
