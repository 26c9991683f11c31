// Panels, menus and viewport interaction of pinch-studio.
#include "studio_app.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/error.h"
#include "pinch/grasp/generate.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"

namespace pinch::studio {


StudioApp::StudioApp(render::GlContext& context, int width, int height)
    : context_(context), renderer_(context), width_(width), height_(height) {
  scene.part_alpha = 0.35;
  scene.legend = true;
  std::ifstream in(std::filesystem::path(state_dir()) / "recent.txt");
  for (std::string line; std::getline(in, line) && recent.size() < 8;)
    if (!line.empty()) recent.push_back(line);
}

StudioApp::~StudioApp() = default;

bool StudioApp::open_part(const std::string& path, const std::string& units) {
  try {
    data.part = geom::load_part(path, io::parse_units(units));
    scene.part = path;
    scene.units = units;
    data.database.reset();
    editor.reset(core::Skeleton{});
    fit_view({Eigen::Isometry3d::Identity()});
    remember(path);
    status = "opened " + path + " (" + std::to_string(data.part->mesh.triangles.size()) + " triangles)";
    dirty_ = true;
    const std::string autosave = autosave_path();
    if (std::filesystem::exists(autosave)) {
      try {
        editor.reset(io::read_skeleton(autosave));
        status += "; recovered the autosaved skeleton " + autosave;
      } catch (const std::exception& e) {
        status += std::string("; the autosaved skeleton is unreadable: ") + e.what();
      }
    }
    // the rest of the last session on this part (gripper, parameters, nominal grasps, view), as autosaved
    if (const std::string s = session_autosave_path(); std::filesystem::exists(s)) {
      try {
        const SessionFile session = parse_session(io::read_file(s), s);
        gripper = session.gripper, params = session.params, nominal = session.nominal;
        if (session.view) apply_session_view(*session.view);
        status += "; recovered the autosaved session " + s;
      } catch (const std::exception& e) {
        status += std::string("; the autosaved session is unreadable: ") + e.what();
      }
    }
    autosaved_revision_ = editor.revision();
    autosaved_session_ = data.part ? session_json().dump() : "";
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

std::string StudioApp::state_dir() const {
  if (const char* d = std::getenv("PINCH_STATE_DIR")) return d;
  if (const char* home = std::getenv("HOME")) return (std::filesystem::path(home) / ".local/state/pinch").string();
  return (std::filesystem::temp_directory_path() / "pinch").string();
}

std::string StudioApp::autosave_path() const {
  if (!data.part) return "";
  return (std::filesystem::path(state_dir()) / ("skeleton-" + data.part->sha256.substr(0, 16) + ".json")).string();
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
    io::write_file_atomically((std::filesystem::path(state_dir()) / "recent.txt").string(), text);
  } catch (const std::exception&) {
    // a read-only home loses the list, nothing else
  }
}

void StudioApp::ui_file_browser() {
  if (!browser_open_) return;
  ImGui::SetNextWindowSize(ImVec2(460, 360), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Open part", &browser_open_)) return ImGui::End();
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
  if (!data.part) return "";
  return (std::filesystem::path(state_dir()) / ("session-" + data.part->sha256.substr(0, 16) + ".json")).string();
}

nlohmann::json StudioApp::session_json() const {
  nlohmann::json j{{"format", "pinch-session"}, {"version", 1}, {"units", "mm"}, {"frame", "part"},
                     {"part", {{"file", std::filesystem::absolute(scene.part).string()}, {"units", scene.units},
                               {"sha256", data.part->sha256}}},
                     {"skeleton", nlohmann::json::parse(io::skeleton_to_json(editor.skeleton()))},
                     {"gripper", nlohmann::json::parse(io::gripper_to_json(gripper))},
                     {"params", nlohmann::json::parse(io::params_to_json(params))},
                     {"view", {{"filter", scene.filter}, {"colour_by", scene.colour_by}, {"part_alpha", scene.part_alpha},
                               {"wireframe", scene.wireframe}, {"top_percent", scene.top_percent}}}};
    j["nominal"] = nlohmann::json::array();
    for (const auto& n : nominal)
      j["nominal"].push_back({{"name", n.name}, {"point", {n.point.x(), n.point.y(), n.point.z()}},
                              {"approach", {n.approach.x(), n.approach.y(), n.approach.z()}},
                              {"pinch", {n.pinch.x(), n.pinch.y(), n.pinch.z()}}});
  return j;
}

bool StudioApp::save_session(const std::string& path) {
  try {
    if (!data.part) throw std::runtime_error("no part to save a session of");
    nlohmann::json j = session_json();
    if (data.database) {
      io::write_grasp_db(path + ".h5", *data.database);
      j["database"] = std::filesystem::path(path + ".h5").filename().string();
    }
    io::write_file_atomically(path, j.dump(1) + "\n");
    saved_revision_ = editor.revision();
    status = "saved session " + path;
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

bool StudioApp::load_session(const std::string& path) {
  try {
    // everything is checked before anything of the open session is replaced
    const SessionFile session = parse_session(io::read_file(path), path);
    std::optional<core::GraspSet> db;
    if (!session.database.empty())
      db = io::read_grasp_db((std::filesystem::path(path).parent_path() / session.database).string());
    if (!open_part(session.part_file, session.part_units)) return false;
    editor.reset(session.skeleton);
    gripper = session.gripper;
    params = session.params;
    nominal = session.nominal;
    data.database = std::move(db);
    if (session.view) apply_session_view(*session.view);
    saved_revision_ = editor.revision();
    status = "session " + path;
    dirty_ = true;
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

void StudioApp::request_quit() {
  if (unsaved()) quit_prompt_ = true;
  else quit = true;
}

bool StudioApp::open_skeleton(const std::string& path) {
  try {
    editor.reset(io::read_skeleton(path));
    skeleton_path = path;
    saved_revision_ = editor.revision();
    status = "skeleton " + path;
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

bool StudioApp::save_skeleton(const std::string& path) {
  try {
    core::Skeleton s = editor.skeleton();
    if (data.part) s.part_file = data.part->file, s.part_sha256 = data.part->sha256;
    io::write_skeleton(path, s);
    skeleton_path = path;
    saved_revision_ = editor.revision();
    status = "saved " + path;
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

void StudioApp::generate() {
  if (!data.part) return void(status = "error: no part");
  try {
    grasp::check_skeleton(*data.part, editor.skeleton(), params, "skeleton");
    if (editor.skeleton().segments.empty()) throw std::runtime_error("the skeleton has no segment: click on the part to add nodes");
    worker_.start(*data.part, editor.skeleton(), gripper, params);
    // the old set steps aside while the new one streams in as preview glyphs; a cancelled run brings it back
    if (data.database) previous_database_ = std::move(data.database);
    data.database.reset();
    scene.inspect = -1;
    preview_version_ = 0;
    status = "generating";
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
  }
}

void StudioApp::fit_view(const std::vector<Eigen::Isometry3d>& poses) {
  if (!data.part) return;
  // at most about 4,000 points of the part's surface at each pose
  const auto& v = data.part->mesh.vertices;
  const std::size_t stride = std::max<std::size_t>(1, v.size() * poses.size() / 4000);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < v.size() * poses.size(); i += stride) points.push_back(poses[i / v.size()] * v[i % v.size()]);
  camera.fit_into(points, width_, height_, free_viewport());
}

Eigen::AlignedBox2d StudioApp::free_viewport() const {
  // the area the default panels leave: the parameter and skeleton panels on the left, the inspector on the right,
  // the menu bar and the status line; a window too narrow for that uses its whole width
  Eigen::AlignedBox2d free(Eigen::Vector2d(kLeftPanelsRight, kMenuHeight),
                           Eigen::Vector2d(width_ - kRightPanelWidth - 16, height_ - kStatusHeight));
  if (free.sizes().x() < 0.4 * width_) free = Eigen::AlignedBox2d(Eigen::Vector2d(0, kMenuHeight), Eigen::Vector2d(width_, height_ - kStatusHeight));
  return free;
}

void StudioApp::set_view(const char* view) {
  camera.standard(view);
  if (data.part) {
    fit_view({Eigen::Isometry3d::Identity()});
  }
}

Eigen::Vector2d StudioApp::project(const Eigen::Vector3d& world) const {
  render::DrawList l;
  l.camera = camera.camera();
  return render::Renderer::project(l, world, width_, height_);
}

int StudioApp::node_under(double x, double y) const {
  const auto& nodes = editor.skeleton().nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector2d p = render::Renderer::project(list_, nodes[i], width_, height_);
    if ((p - Eigen::Vector2d(x, y)).norm() < 8.0) return static_cast<int>(i);
  }
  return -1;
}

void StudioApp::inspect_at(double x, double y) {
  if (!data.database) return;
  const auto& db = *data.database;
  const auto& sc = db.scores;
  long best = -1;
  double bd = 10.0;
  std::vector<bool> top;  // filter "top": the rule the scene draws by (`pinch select --top P%`)
  if (scene.filter == "top" && sc.present()) {
    top.assign(db.samples.size(), false);
    for (std::size_t i : grasp::top_by_quality(db, scene.top_percent)) top[i] = true;
  }
  for (std::size_t i = 0; i < db.samples.size(); ++i) {
    const bool feasible = db.samples[i].status == core::GraspStatus::kContacts;
    const std::uint8_t f = sc.present() ? sc.flags[i] : 0;
    const bool shown = scene.filter == "all" || (scene.filter == "feasible" && feasible) ||
                       (scene.filter == "stable" && (f & core::GraspScores::kStable)) ||
                       (scene.filter == "robust" && (f & core::GraspScores::kRobust)) ||
                       (scene.filter == "top" && !top.empty() && top[i]);
    if (!shown) continue;
    const double d = (project(db.samples[i].pose.translation()) - Eigen::Vector2d(x, y)).norm();
    if (d < bd) bd = d, best = static_cast<long>(i);
  }
  scene.inspect = best;
  dirty_ = true;
}

void StudioApp::inspect_best() {
  if (!data.database || !data.database->scores.present()) return;
  // by Q; when nothing is robust (Q = 0 everywhere), by stability q
  const auto& sc = data.database->scores;
  const auto& v = *std::max_element(sc.Q.begin(), sc.Q.end()) > 0 ? sc.Q : sc.q;
  scene.inspect = static_cast<long>(std::max_element(v.begin(), v.end()) - v.begin());
  dirty_ = true;
}

bool StudioApp::add_nominal() {
  if (!data.database || scene.inspect < 0) return status = "error: inspect a grasp first", false;
  const Eigen::Isometry3d& T = data.database->samples[scene.inspect].pose;
  nominal.push_back({"N" + std::to_string(nominal.size() + 1), T.translation(), T.linear().col(2), T.linear().col(0)});
  status = "nominal grasp " + nominal.back().name + " = sample " + std::to_string(scene.inspect);
  return true;
}

bool StudioApp::save_nominal(const std::string& path) {
  try {
    io::write_nominal_grasps(path, nominal, data.part ? data.part->file : "");
    status = "saved " + path;
    return true;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
    return false;
  }
}

void StudioApp::make_pile(unsigned seed) {
  if (!data.part || !data.database || !data.database->scores.present())
    return void(status = "error: a pile needs a part and a generated grasp set");
  if (editor.skeleton().segments.empty()) return void(status = "error: a pile needs the skeleton (its convex pieces)");
  pile_seed = seed;
  io::GraspSelection top;
  for (std::size_t i : grasp::top_by_quality(*data.database, 10.0)) {
    const auto& g = data.database->samples[i];
    const auto& sc = data.database->scores;
    top.grasps.push_back({g.index, g.pose, sc.q[i], sc.r[i], sc.Q[i]});
  }
  top.gripper_json = data.database->gripper_json;
  top.rule = "top 10% by Q";
  status = "simulating pile " + std::to_string(seed);
  pile_job_ = std::async(std::launch::async, [part = *data.part, skel = editor.skeleton(), gripper = gripper, nominal = nominal,
                                              top = std::move(top), seed, candidates = scene.candidates] {
    core::PileSpec spec;
    spec.seed = seed;
    PileResult r;
    r.pile = bin_picking::simulate_pile(part.solid(), skel, part.report.centre_of_mass, spec);
    r.pile.part_file = part.file;
    const collide::SceneCollider scene(part.mesh, r.pile.poses, gripper, r.pile.spec.walls);
    std::vector<Eigen::Isometry3d> g, n;
    for (const auto& x : top.grasps) g.push_back(x.pose);
    for (const auto& x : nominal) n.push_back(x.pose());
    r.valid_g = bin_picking::evaluate_pile(scene, r.pile, g).valid_options();
    r.valid_n = n.empty() ? 0 : bin_picking::evaluate_pile(scene, r.pile, n).valid_options();
    r.g = g.size();
    r.n = n.size();
    r.shown = bin_picking::rate_for_display(part.mesh, r.pile, gripper, g, candidates);
    r.top = std::move(top);
    return r;
  });
}

void StudioApp::suggest_skeleton() {
  if (!data.part) return void(status = "error: no part");
  if (suggest_job_.valid()) return;  // one at a time
  status = "suggesting a skeleton (mean-curvature flow)";
  suggest_job_ = std::async(std::launch::async, [part = *data.part] { return geom::suggest_skeleton(part); });
}

void StudioApp::wait_for_suggestion() {
  if (suggest_job_.valid()) suggest_job_.wait();
  poll_suggestion();
}

void StudioApp::poll_suggestion() {
  if (!suggest_job_.valid() || suggest_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    const geom::SkeletonSuggestion s = suggest_job_.get();
    editor.replace(s.skeleton);
    status = "suggested " + std::to_string(s.skeleton.segments.size()) + " segments (Ctrl+Z undoes)";
    for (const auto& w : s.warnings) status += "; " + w;
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
  }
}

void StudioApp::wait_for_pile() {
  if (pile_job_.valid()) pile_job_.wait();
  poll_pile();
}

void StudioApp::poll_pile() {
  if (!pile_job_.valid() || pile_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    pile_ = pile_job_.get();
    camera.standard("iso");
    fit_view(pile_->pile.poses);  // frame the whole pile
    status = "pile " + std::to_string(pile_seed) + ": {G} " + std::to_string(pile_->valid_g) + " valid picking options (" +
             std::to_string(pile_->g) + " grasps), {N} " + std::to_string(pile_->valid_n) + " (" + std::to_string(pile_->n) + " grasps)";
    show_pile = true;
  } catch (const std::exception& e) {
    status = std::string("error: pile: ") + e.what();
  }
  dirty_ = true;
}

void StudioApp::click_viewport(double x, double y) {
  if (!data.part) return;
  if (mode == Mode::kInspect) return inspect_at(x, y);
  const int node = node_under(x, y);
  if (node >= 0) return editor.click_node(node);
  const auto [o, d] = camera.ray(x, y, width_, height_);
  if (const auto p = chord_midpoint(data.part->mesh, o, d)) editor.add_node(*p);
  else editor.end_chain();  // a click beside the part ends the chain
}

void StudioApp::poll_worker() {
  // streamed glyphs: at most ten rebuilds a second, so drawing them never slows the UI down
  const auto now = std::chrono::steady_clock::now();
  if (worker_.running() && now - preview_shown_ > std::chrono::milliseconds(100) &&
      worker_.take_preview(preview_, preview_version_)) {
    preview_shown_ = now;
    data.selection = preview_;
    dirty_ = true;
  }
  if (auto r = worker_.take_result()) {
    data.selection.reset();
    previous_database_.reset();
    data.database = std::move(*r);
    const auto& sc = data.database->scores;
    status = "generated " + std::to_string(data.database->samples.size()) + " samples: " +
             std::to_string(data.database->feasible()) + " feasible, " + std::to_string(sc.count(core::GraspScores::kStable)) +
             " stable, " + std::to_string(sc.count(core::GraspScores::kRobust)) + " robust";
    dirty_ = true;
  }
  if (std::string e = worker_.take_error(); !e.empty()) {
    status = "error: " + e;
    data.selection.reset();
    if (previous_database_) data.database = std::move(previous_database_);
    previous_database_.reset();
    dirty_ = true;
  }
}

void StudioApp::rebuild() {
  data.skeleton = editor.skeleton();
  try {
    if (show_pile && pile_) {
      // the pile view: the same scene layers `pinch render --pile --pile-grasps` draws
      render::SceneData pd;
      pd.part = data.part;
      pd.pile = pile_->pile;
      pd.pile_selection = pile_->top;
      pd.pile_options = pile_->shown;
      pd.gripper = gripper;
      render::Scene ps = scene;
      ps.inspect = -1;
      list_ = render::build_draw_list(ps, pd);
    } else {
      list_ = render::build_draw_list(scene, data);
    }
  } catch (const std::exception& e) {
    status = std::string("error: ") + e.what();
  }
  moving_list_.reset();
  built_revision_ = editor.revision();
  dirty_ = false;
}

void StudioApp::ui_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open part...", "Ctrl+O")) browser_open_ = true;
    ImGui::InputText("part", open_path_, sizeof open_path_);
    if (ImGui::MenuItem("Open the part at this path")) open_part(open_path_);
    if (ImGui::BeginMenu("Recent parts", !recent.empty())) {
      for (const auto& r : recent)
        if (ImGui::MenuItem(r.c_str())) {
          open_part(r);
          break;
        }
      ImGui::EndMenu();
    }
    ImGui::InputText("skeleton", save_path_, sizeof save_path_);
    if (ImGui::MenuItem("Load skeleton")) open_skeleton(save_path_);
    if (ImGui::MenuItem("Save skeleton", "Ctrl+S")) save_skeleton(save_path_);
    ImGui::InputText("session", session_path_, sizeof session_path_);
    if (ImGui::MenuItem("Save session")) save_session(session_path_);
    if (ImGui::MenuItem("Load session")) load_session(session_path_);
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, editor.can_undo())) editor.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, editor.can_redo())) editor.redo();
    if (ImGui::MenuItem("End chain", "Esc")) editor.end_chain();
    if (ImGui::MenuItem("Delete node", "Del", false, editor.active() >= 0)) editor.delete_node(editor.active());
    if (ImGui::MenuItem("Suggest a skeleton", "Ctrl+K", false, data.part && !suggest_job_.valid())) suggest_skeleton();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit to part", "F")) set_view("keep");
    if (ImGui::MenuItem("Iso", "1")) set_view("iso");
    if (ImGui::MenuItem("Top", "2")) set_view("top");
    if (ImGui::MenuItem("Front", "3")) set_view("front");
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void StudioApp::ui_inspector() {
  ImGui::SetNextWindowPos(ImVec2(float(width_ - kRightPanelWidth - 10), kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightPanelWidth, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Inspect and piles");
  int m = mode == Mode::kSkeleton ? 0 : 1;
  ImGui::RadioButton("click adds nodes", &m, 0);
  ImGui::SameLine();
  ImGui::RadioButton("click inspects", &m, 1);
  mode = m == 0 ? Mode::kSkeleton : Mode::kInspect;
  // the pile's controls come first and are always drawn (disabled when they cannot act), so they stay where they
  // are while the inspected grasp and {N} below them grow
  int seed = static_cast<int>(pile_seed);
  ImGui::InputInt("pile seed", &seed);
  pile_seed = static_cast<unsigned>(std::max(1, seed));
  const bool busy = pile_job_.valid();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Make pile and rate {G}, {N}")) make_pile(pile_seed);
  ImGui::SameLine();
  ImGui::BeginDisabled(!pile_);
  if (ImGui::Button("next")) make_pile(pile_seed + 1);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!pile_);
  if (ImGui::Checkbox("show the pile", &show_pile)) dirty_ = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextUnformatted(busy ? "simulating ..." : "");
  ImGui::Separator();
  if (data.database && scene.inspect >= 0 && scene.inspect < static_cast<long>(data.database->samples.size())) {
    const auto& g = data.database->samples[scene.inspect];
    const auto& sc = data.database->scores;
    static const char* names[] = {"contacts", "collision", "too wide", "empty", "one-sided"};
    ImGui::Text("sample %ld: segment %d, d %d, theta %d, phi %d", scene.inspect, g.index.segment, g.index.i_d, g.index.i_theta,
                g.index.i_phi);
    ImGui::Text("status %s, %u contacts", names[static_cast<int>(g.status)], g.contact_count);
    if (sc.present()) ImGui::Text("q %.4g  r %.4g  Q %.4g", sc.q[scene.inspect], sc.r[scene.inspect], sc.Q[scene.inspect]);
    if (ImGui::Button("Add as nominal grasp")) add_nominal();
  }
  if (data.database && ImGui::Button("Inspect the best grasp")) inspect_best();
  ImGui::Separator();
  ImGui::Text("nominal grasps {N}: %zu", nominal.size());
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("%s at (%.1f, %.1f, %.1f)", nominal[i].name.c_str(), nominal[i].point.x(), nominal[i].point.y(), nominal[i].point.z());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      nominal.erase(nominal.begin() + static_cast<long>(i));
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
  ImGui::InputText("##nominal", nominal_path_, sizeof nominal_path_);
  ImGui::SameLine();
  if (ImGui::Button("Save {N}")) save_nominal(nominal_path_);
  ImGui::End();
}

void StudioApp::ui_panels() {
  ui_inspector();
  ImGui::SetNextWindowPos(ImVec2(8, kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Parameters");
  ui_part_line();
  // Generate (or Cancel) and its progress first, each always one row, so neither moves as the panel grows
  if (worker_.running()) {
    if (ImGui::Button("Cancel", ImVec2(-1, 0))) worker_.cancel();
    char rate[64] = "";
    if (worker_.samples_per_second() > 0) std::snprintf(rate, sizeof rate, "%s, %.0f samples/s", worker_.stage(), worker_.samples_per_second());
    ImGui::ProgressBar(float(worker_.progress()), ImVec2(-1, 0), rate[0] ? rate : worker_.stage());
  } else {
    ImGui::BeginDisabled(!data.part || editor.skeleton().segments.empty());
    if (ImGui::Button("Generate (Ctrl+G)", ImVec2(-1, 0))) generate();
    ImGui::EndDisabled();
    ImGui::ProgressBar(0.0f, ImVec2(-1, 0), data.database ? "done" : "not generated");
  }
  bool changed = false;
  float dd = float(params.delta_d), eps = float(params.epsilon), alpha = float(params.alpha), mu = float(params.mu);
  changed |= ImGui::SliderFloat("delta d (mm)", &dd, 0.5f, 20.0f, "%.2f");
  changed |= ImGui::SliderFloat("epsilon (mm)", &eps, 0.1f, 10.0f, "%.2f");
  changed |= ImGui::SliderFloat("alpha", &alpha, 0.0f, 5.0f, "%.2f");
  changed |= ImGui::SliderFloat("mu", &mu, 0.05f, 1.5f, "%.2f");
  if (changed) params.delta_d = dd, params.epsilon = eps, params.alpha = alpha, params.mu = mu;
  int rho[3] = {params.rho[0], params.rho[1], params.rho[2]};
  if (ImGui::InputInt3("rho (d, theta, phi)", rho))
    for (int k = 0; k < 3; ++k) params.rho[k] = std::clamp(rho[k] | 1, 1, 9);  // odd sizes: a centred neighbourhood
  if (ImGui::TreeNode("Gripper (mm)")) {
    float g[5] = {float(gripper.max_opening), float(gripper.finger_length), float(gripper.finger_width),
                  float(gripper.finger_thickness), float(gripper.insertion_depth)};
    const char* names[5] = {"opening", "finger length", "finger width", "finger thickness", "insertion depth"};
    for (int k = 0; k < 5; ++k) ImGui::SliderFloat(names[k], &g[k], k == 4 ? 0.0f : 1.0f, k == 1 ? 300.0f : 150.0f, "%.1f");
    gripper.max_opening = g[0], gripper.finger_length = g[1], gripper.finger_width = g[2], gripper.finger_thickness = g[3];
    gripper.insertion_depth = std::min<double>(g[4], gripper.pad_length);
    ImGui::TreePop();
  }
  if (data.part && !editor.skeleton().segments.empty()) {
    try {
      const core::GridShape g = grasp::plan_grid(*data.part, editor.skeleton(), params);
      ImGui::Text("R %.2f mm, dtheta = dphi = %.3f rad", g.average_radius, g.delta_theta);
      ImGui::Text("%zu samples (%d x %d per position)", g.total, g.n_theta, g.n_phi);
    } catch (const std::exception& e) {
      ImGui::TextWrapped("%s", e.what());
    }
  }
  const char* filters[] = {"all", "feasible", "stable", "robust", "top"};
  int f = 3;
  for (int k = 0; k < 5; ++k) f = scene.filter == filters[k] ? k : f;
  if (ImGui::Combo("show", &f, filters, 5)) scene.filter = filters[f], dirty_ = true;
  if (scene.filter == "top") {
    float t = float(scene.top_percent);
    if (ImGui::SliderFloat("top %", &t, 1.0f, 100.0f, "%.0f %%")) scene.top_percent = t, dirty_ = true;
  }
  const char* colours[] = {"q", "r", "Q"};
  int c = 2;
  for (int k = 0; k < 3; ++k) c = scene.colour_by == colours[k] ? k : c;
  if (ImGui::Combo("colour by", &c, colours, 3)) scene.colour_by = colours[c], dirty_ = true;
  if (data.database) {
    const auto& db = *data.database;
    const auto& sc = db.scores;
    const double n = double(db.samples.size());
    if (ImGui::BeginTable("table2", 3, ImGuiTableFlags_Borders)) {
      auto row = [&](const char* name, std::size_t k) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        ImGui::TableNextColumn();
        ImGui::Text("%zu", k);
        ImGui::TableNextColumn();
        ImGui::Text("%.1f %%", 100.0 * double(k) / std::max(1.0, n));
      };
      row("samples", db.samples.size());
      row("feasible", db.feasible());
      row("stable", sc.count(core::GraspScores::kStable));
      row("robust", sc.count(core::GraspScores::kRobust));
      ImGui::EndTable();
    }
    std::vector<float> hist(20, 0.0f);
    double qmax = 0;
    for (std::size_t i = 0; i < sc.Q.size(); ++i) qmax = std::max(qmax, sc.Q[i]);
    for (std::size_t i = 0; i < sc.Q.size(); ++i)
      if (sc.flags[i] & core::GraspScores::kRobust) hist[std::min<std::size_t>(19, std::size_t(sc.Q[i] / std::max(qmax, 1e-300) * 20))] += 1;
    ImGui::PlotHistogram("Q of robust", hist.data(), 20, 0, nullptr, 0.0f, FLT_MAX, ImVec2(0, 50));
  }
  float a = float(scene.part_alpha);
  if (ImGui::SliderFloat("part opacity", &a, 0.05f, 1.0f)) scene.part_alpha = a, dirty_ = true;
  if (ImGui::Checkbox("wireframe", &scene.wireframe)) dirty_ = true;
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(8, 366), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 200), ImGuiCond_FirstUseEver);
  ImGui::Begin("Skeleton");
  const auto& sk = editor.skeleton();
  ImGui::Text("%zu nodes, %zu segments, %.1f mm", sk.nodes.size(), sk.segments.size(), sk.total_length());
  ImGui::BeginDisabled(!data.part || suggest_job_.valid());
  if (ImGui::Button("Suggest a skeleton (Ctrl+K)")) suggest_skeleton();
  ImGui::EndDisabled();
  if (editor.active() >= 0) {
    Eigen::Vector3f p = sk.nodes[editor.active()].cast<float>();
    ImGui::Text("node %d (mm, part frame)", editor.active());
    if (ImGui::InputFloat3("##node", p.data(), "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
      editor.move_node(editor.active(), p.cast<double>(), true);
    if (ImGui::Button("Delete node (Del)")) editor.delete_node(editor.active());
  }
  for (std::size_t i = 0; i < sk.segments.size(); ++i) {
    const int n = static_cast<int>(std::floor(sk.length(static_cast<int>(i)) / params.delta_d)) + 1;
    ImGui::Text("s%zu: %d-%d  %.1f mm  %d positions", i, sk.segments[i][0], sk.segments[i][1], sk.length(static_cast<int>(i)), n);
  }
  ImGui::End();

  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - 24));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, 24));
  ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(status.c_str());
  ImGui::End();
}

void StudioApp::frame() {
  poll_worker();
  poll_pile();
  poll_suggestion();
  if (data.part && editor.revision() != autosaved_revision_) {
    try {
      std::filesystem::create_directories(std::filesystem::path(autosave_path()).parent_path());
      core::Skeleton s = editor.skeleton();
      s.part_file = data.part->file, s.part_sha256 = data.part->sha256;
      io::write_skeleton(autosave_path(), s);  // written to a temporary file, then renamed
    } catch (const std::exception& e) {
      status = std::string("error: autosave: ") + e.what();
    }
    autosaved_revision_ = editor.revision();
  }
  // the session's settings whenever they changed (a few kB of JSON compared each frame; the grasp set is not
  // autosaved: it is regenerated from them)
  if (data.part) {
    std::string now = session_json().dump();
    if (now != autosaved_session_) {
      try {
        io::write_file_atomically(session_autosave_path(), now + "\n");
        autosaved_session_ = std::move(now);
      } catch (const std::exception& e) {
        status = std::string("error: autosave: ") + e.what();
      }
    }
  }
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    // Shift + left-drag on a node moves it, kept inside the part at the chord middle under the cursor
    if (io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      drag_node_ = node_under(io.MousePos.x, io.MousePos.y);
      drag_started_ = false;
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      click_viewport(io.MousePos.x, io.MousePos.y);
    }
    if (drag_node_ >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && data.part) {
      const auto [o, d] = camera.ray(io.MousePos.x, io.MousePos.y, width_, height_);
      if (const auto p = chord_midpoint(data.part->mesh, o, d)) {
        editor.move_node(drag_node_, *p, !drag_started_);
        drag_started_ = true;
      }
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag_node_ = -1;
    // inspect mode: hovering over a glyph inspects it
    if (mode == Mode::kInspect && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && data.database) {
      const long before = scene.inspect;
      inspect_at(io.MousePos.x, io.MousePos.y);
      if (scene.inspect < 0) scene.inspect = before;
      dirty_ = scene.inspect != before || dirty_;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) camera.pan(io.MouseDelta.x, io.MouseDelta.y, height_);
    if (io.MouseWheel != 0) camera.zoom(io.MouseWheel);
  }
  if (!io.WantCaptureKeyboard) {
    // ImGui 1.86 indexes keys by the platform's codes; GLFW's letters and digits are their ASCII capitals
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key); };
    if (io.KeyCtrl && pressed(ImGui::GetKeyIndex(ImGuiKey_Z))) editor.undo();
    if (io.KeyCtrl && pressed(ImGui::GetKeyIndex(ImGuiKey_Y))) editor.redo();
    if (io.KeyCtrl && pressed('S')) save_skeleton(save_path_);
    if (io.KeyCtrl && pressed('Q')) request_quit();
    if (io.KeyCtrl && pressed('O')) browser_open_ = true;
    if (io.KeyCtrl && pressed('G')) generate();
    if (io.KeyCtrl && pressed('K')) suggest_skeleton();
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) editor.end_chain();
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) && editor.active() >= 0) editor.delete_node(editor.active());
    if (!io.KeyCtrl && pressed('F')) set_view("keep");
    if (pressed('1')) set_view("iso");
    if (pressed('2')) set_view("top");
    if (pressed('3')) set_view("front");
  }
  ui_menu();
  ui_panels();
  ui_empty_view();
  ui_file_browser();
  if (quit_prompt_) {
    ImGui::OpenPopup("Unsaved changes");
    quit_prompt_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The skeleton has changes that are not saved (the autosave keeps them).");
    if (ImGui::Button("Save skeleton and quit")) { if (save_skeleton(save_path_)) quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Quit")) { quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  const bool rebuilt = dirty_ || built_revision_ != editor.revision();
  if (rebuilt) rebuild();
  const render::Camera view = camera.camera();
  const bool moving = last_camera_ && (view.eye != last_camera_->eye || view.target != last_camera_->target ||
                                       view.up != last_camera_->up || view.fov_deg != last_camera_->fov_deg);
  last_camera_ = view;
  list_.camera = view;  // node picking projects through it
  render::DrawList* shown = &list_;
  if (moving && list_.glyph_lines.points.size() / 4 > render::kGlyphsWhileMoving) {
    if (!moving_list_) moving_list_ = render::thin_glyphs(list_, render::kGlyphsWhileMoving);
    shown = &*moving_list_;
  }
  shown->camera = view;
  // the scene is drawn again only when it changed: a resting view keeps its image and only the UI is redrawn
  const bool redraw = rebuilt || moving || shown != last_shown_ || !last_shown_;
  last_shown_ = shown;
  drawn_glyphs_ = shown->glyph_lines.points.size() / 4;
  renderer_.draw_kept(*shown, redraw);
}

void headless_frame(StudioApp& app, int w, int h) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(w), float(h));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app.frame();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace pinch::studio
