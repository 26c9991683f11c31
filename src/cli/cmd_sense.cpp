// pinch sense: what a depth camera over a pile sees: its depth image and cloud, the pose estimates, and how they
// compare with the true pile.
#include <cstdio>
#include <iostream>

#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/pile_file.h"
#include "pinch/sensing/sensed_figures.h"
#include "pinch/sensing/sensed_files.h"
#include "part_args.h"
#include "sensing_args.h"
#include "verbs.h"

namespace pinch::cli {

void add_sense(CLI::App& app) {
  struct Opts {
    std::string pile, out, depth_png, cloud_ply, overlay_png, cloud_png, size = "1280x720";
    PartArgs part_args;
    SensingArgs sensing;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("sense", "Render a pile through a depth camera, add noise and estimate the parts' poses");
  sub->add_option("pile", o->pile, "pile JSON")->required();
  add_sensing_args(sub, o->sensing, true);
  sub->add_option("-o,--output", o->out, "write the estimates (pinch-sensed-pile JSON)");
  sub->add_option("--depth-png", o->depth_png, "write the noisy depth image as a PNG");
  sub->add_option("--cloud-ply", o->cloud_ply, "write the noisy cloud (world frame, mm) as a binary PLY");
  sub->add_option("--overlay-png", o->overlay_png, "render the estimates over the true parts (green: within 2 mm and 2 deg)");
  sub->add_option("--cloud-png", o->cloud_png, "render the cloud, coloured by height");
  sub->add_option("--size", o->size, "WIDTHxHEIGHT of the rendered figures")->capture_default_str();
  add_part_args(sub, o->part_args);
  sub->add_flag("--json", o->json, "print the estimates as JSON");
  sub->callback([o] {
    const core::Pile pile = io::read_pile(o->pile);
    const geom::Part part = o->part_args.load_recorded(pile.part_file, pile.part_sha256, o->pile, "part.sha256", "pile");
    const sensing::DepthCamera camera = o->sensing.read_camera(pile);
    const sensing::SensingOptions options = o->sensing.options();
    sensing::Sensor sensor(camera, part.mesh);
    const sensing::SensedPile s = sensor.sense(pile, options);
    const nlohmann::json j = sensed_json(s, o->sensing, camera);
    if (!o->depth_png.empty()) sensing::write_depth_png(o->depth_png, s.frame);
    if (!o->cloud_ply.empty()) sensing::write_cloud_ply(o->cloud_ply, sensing::point_cloud(s.frame, camera));
    if (!o->overlay_png.empty() || !o->cloud_png.empty()) {
      int w = 0, h = 0;
      if (std::sscanf(o->size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw core::InputError("--size", "", "expected WIDTHxHEIGHT, each 16 to 8192");
      if (!o->overlay_png.empty()) sensing::render_png(sensing::overlay_draw_list(part.mesh, pile, s), w, h, o->overlay_png);
      if (!o->cloud_png.empty())
        sensing::render_png(sensing::cloud_draw_list(sensing::point_cloud(s.frame, camera), sensing::pile_view(part.mesh, pile), 4.0), w, h,
                            o->cloud_png);
    }
    if (!o->out.empty()) core::write_file_atomically(o->out, j.dump(1) + "\n");
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    if (const std::string none = no_part_visible(s); !none.empty()) std::printf("%s\n", none.c_str());
    std::printf("%s: %d of %zu parts visible, %zu estimates accepted, %d visible parts found (recall %.2f); %.2f s\n",
                o->pile.c_str(), s.visible(), pile.poses.size(), s.estimated.poses.size(), s.found(), s.recall(),
                s.seconds_render + s.seconds_estimate);
    for (std::size_t t = 0; t < s.truth.size(); ++t)
      if (s.truth[t].estimate >= 0)
        std::printf("  part %2zu: %.2f mm, %.2f deg\n", t, s.truth[t].error.translation_mm, s.truth[t].error.rotation_deg);
  });
}

}  // namespace pinch::cli
