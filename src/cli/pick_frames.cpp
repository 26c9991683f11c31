// PNG frames of a simulated pick (pick_frames.h).
#include "pick_frames.h"

#include <cstdio>
#include <filesystem>

#include "pinch/render/colour_map.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/image.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"

namespace pinch::cli {

int write_pick_frames(const std::string& dir, const std::string& prefix, const geom::Part& part, const core::Pile& pile,
                      int picked, const core::GripperSpec& gripper, const bin_picking::PickResult& pick, int w, int h) {
  if (pick.frames.empty()) return 0;
  std::filesystem::create_directories(dir);
  render::Scene scene;
  scene.width = w, scene.height = h;
  scene.legend = false;
  render::SceneData data;
  data.part = part;
  data.gripper = gripper;
  data.pile = pile;
  core::PileOptions options;
  options.rank.assign(pile.poses.size(), 0);
  options.rank[picked] = 1;
  data.pile_options = options;
  // one camera for the sequence: framing the pile where it lay and the part where the pick left it
  data.pile->poses = pick.frames.front().parts;
  data.pile->poses.push_back(pick.frames.back().parts[picked]);
  data.pile_options->rank.push_back(0);
  scene.camera = render::build_draw_list(scene, data).camera;
  scene.view = render::ViewDirection::kCamera;
  data.pile_options->rank.pop_back();
  auto ctx = render::make_osmesa_context(w, h);
  render::Renderer renderer(*ctx);
  int written = 0;
  for (std::size_t k = 0; k < pick.frames.size(); ++k) {
    const bin_picking::PickFrame& f = pick.frames[k];
    data.pile->poses = f.parts;
    data.gripper_solids = f.gripper;
    render::DrawList list = render::build_draw_list(scene, data);
    char text[96];
    std::snprintf(text, sizeof text, "t = %.2f s%s", f.time,
                  k + 1 == pick.frames.size() ? ("  " + std::string(bin_picking::name(pick.outcome))).c_str() : "");
    list.overlay.text(16, 16, text, render::colours::kInk, 2.0f);
    renderer.draw(list);
    char name[64];
    std::snprintf(name, sizeof name, "%s_%03zu.png", prefix.c_str(), k);
    render::write_png((std::filesystem::path(dir) / name).string(), renderer.read_pixels());
    ++written;
  }
  return written;
}

}  // namespace pinch::cli
