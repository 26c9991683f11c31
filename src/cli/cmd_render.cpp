// `pinch render`: a scene file, or the common views given directly, drawn headless (OSMesa) to a PNG.
#include <chrono>
#include <cstdio>
#include <regex>

#include "pinch/grasp/measures.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/core/error.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
struct Opts {
  std::string scene_file, output, size, save_scene, inspect;
  std::string filter = render::name(render::Scene{}.filter), colour_by = render::name(render::Scene{}.colour_by),
              view = render::name(render::Scene{}.view);
  render::Scene scene;
};

// --filter, --colour-by, --view and --inspect into the flags' scene
void parse_view_flags(Opts& o) {
  const auto filter = render::parse_glyph_filter(o.filter);
  if (!filter) throw core::InputError("", "--filter", render::expected_glyph_filters());
  o.scene.filter = *filter;
  const auto colour_by = render::parse_colour_by(o.colour_by);
  if (!colour_by || !grasp::find_measure(*colour_by))
    throw core::InputError("", "--colour-by", "expected a measure: " + grasp::measure_names());
  o.scene.colour_by = *colour_by;
  const auto view = render::parse_view_direction(o.view);
  if (!view || *view == render::ViewDirection::kCamera)  // a camera comes from a scene file, not from this flag
    throw core::InputError("", "--view", "expected iso, top or front");
  o.scene.view = *view;
  if (!o.inspect.empty()) {
    if (o.inspect == "best") o.scene.inspect = render::kInspectBest;
    else if (std::regex_match(o.inspect, std::regex(R"(\d{1,9})"))) o.scene.inspect = std::stol(o.inspect);
    else throw core::InputError("", "--inspect", "expected a sample index or \"best\"");
  }
}

// the scene file, if given, with the options given explicitly winning over it; then --size
render::Scene resolved_scene(const Opts& o, const CLI::App* sub) {
  render::Scene s = o.scene;
  if (!o.scene_file.empty()) {
    s = scene::read_scene(o.scene_file);
    if (!grasp::find_measure(s.colour_by))
      throw core::InputError(o.scene_file, "colour_by", "expected a measure: " + grasp::measure_names());
    // command-line options given explicitly win over the file
    for (const char* name : {"--part", "--skeleton", "--grasps", "--pile", "--pile-grasps", "--view", "--inspect", "--filter"})
      if (sub->count(name)) {
        const std::string n(name);
        if (n == "--part") s.part = o.scene.part;
        else if (n == "--skeleton") s.skeleton = o.scene.skeleton;
        else if (n == "--grasps") s.grasps = o.scene.grasps;
        else if (n == "--pile") s.pile = o.scene.pile;
        else if (n == "--pile-grasps") s.pile_grasps = o.scene.pile_grasps;
        else if (n == "--view") s.view = o.scene.view;
        else if (n == "--inspect") s.inspect = o.scene.inspect;
        else s.filter = o.scene.filter;
      }
  }
  if (!o.size.empty()) {
    std::smatch m;
    if (!std::regex_match(o.size, m, std::regex(R"((\d{1,5})x(\d{1,5}))")))
      throw core::InputError("", "--size", "expected WIDTHxHEIGHT, e.g. 1280x720");
    s.width = std::stoi(m[1]);
    s.height = std::stoi(m[2]);
  }
  if (s.part.empty() && s.pile.empty() && s.grasps.empty() && s.skeleton.empty())
    throw core::InputError("", "scene", "nothing to draw: give a scene file, --part, --pile, --grasps or --skeleton");
  return s;
}

void run_render(Opts& o, const CLI::App* sub) {
  parse_view_flags(o);
  const render::Scene s = resolved_scene(o, sub);
  const auto t0 = std::chrono::steady_clock::now();
  render::SceneData data = scene::load_scene_data(s);
  if (data.pile && data.pile_selection) {
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& g : data.pile_selection->grasps) poses.push_back(g.pose);
    data.pile_options = bin_picking::rate_for_display(data.part->mesh, *data.pile,
                                                      data.gripper ? *data.gripper : core::GripperSpec{}, poses, s.candidates);
  }
  const render::DrawList list = render::build_draw_list(s, data);
  auto ctx = render::make_osmesa_context(s.width, s.height);
  render::Renderer renderer(*ctx);
  renderer.draw(list);
  render::write_png(o.output, renderer.read_pixels());
  if (!o.save_scene.empty()) scene::write_scene(o.save_scene, s);
  std::printf("rendered    %dx%d in %.2f s (%s)\nwrote       %s\n", s.width, s.height,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), ctx->name(), o.output.c_str());
}
}  // namespace

void add_render(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("render", "Draw a scene headless (OSMesa, OpenGL 3.3 core) to a PNG");
  sub->add_option("scene", o->scene_file, "scene JSON (pinch-scene); the options below override or replace it");
  sub->add_option("--output,-o", o->output, "PNG to write")->required();
  sub->add_option("--size", o->size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  sub->add_option("--part", o->scene.part, "part mesh");
  sub->add_option("--units", o->scene.units, "units of the part file")->capture_default_str();
  sub->add_option("--skeleton,-s", o->scene.skeleton, "skeleton JSON");
  sub->add_option("--grasps", o->scene.grasps, "grasp database (.h5) or grasp set (.json), drawn as T glyphs");
  sub->add_option("--filter", o->filter, "all | feasible | stable | robust | top (database)")->capture_default_str();
  sub->add_option("--top", o->scene.top_percent, "filter top: this share (%) of the robust grasps by Q")->capture_default_str();
  sub->add_option("--colour-by", o->colour_by, "a measure: q | r | Q | lambda | p_hold")->capture_default_str();
  sub->add_option("--inspect", o->inspect, "sample or grasp index, or \"best\": the gripper there, its cross-section and contacts");
  sub->add_option("--pile", o->scene.pile, "pile JSON");
  sub->add_option("--pile-grasps", o->scene.pile_grasps, "grasp set to rate the pile with; options numbered by rating");
  sub->add_option("--view", o->view, "iso | top | front")->capture_default_str();
  sub->add_option("--alpha", o->scene.part_alpha, "part opacity, 0 to 1")->capture_default_str();
  sub->add_flag("--wireframe", o->scene.wireframe, "draw the part's triangle edges");
  sub->add_option("--save-scene", o->save_scene, "also write the scene as JSON, to render again or open in the studio");
  sub->callback([o, sub] { run_render(*o, sub); });
}

}  // namespace pinch::cli
