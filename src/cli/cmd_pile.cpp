// pinch pile: drops a seeded random pile of the part in Bullet and writes its poses.
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/core/error.h"
#include "pinch/core/pile_params.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/single_grasp.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "grasp_sets.h"
#include "part_args.h"
#include "progress.h"
#include "verbs.h"

namespace pinch::cli {

void add_pile(CLI::App& app) {
  struct Opts { std::string part, skeleton, output; PartArgs part_args; core::PileSpec spec; bool json = false; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("pile", "Simulate a random pile with Bullet (parts dropped one at a time) and write it");
  sub->add_option("part", o->part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "skeleton JSON (also splits the part into convex pieces)")->required();
  sub->add_option("--count,-n", o->spec.count, core::kPileCount.help)->check(CLI::Range(core::kPileCount.lo, core::kPileCount.hi))->capture_default_str();
  sub->add_option("--seed", o->spec.seed, "random seed")->capture_default_str();
  sub->add_flag("--bin", o->spec.walls.present, "drop into a bin with walls (half width and height below)");
  for (const auto& r : core::kBinParams)
    sub->add_option(r.flag, o->spec.walls.*r.field, core::help_with_default(r))->check(CLI::Range(r.lo, r.hi));
  add_part_args(sub, o->part_args);
  sub->add_option("--output,-o", o->output, "pile JSON to write")->required();
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] {
    const geom::Part part = o->part_args.load_online(o->part);
    const core::Skeleton skel = io::read_skeleton(o->skeleton);
    const auto t0 = std::chrono::steady_clock::now();
    const bin_picking::PileModel model(part.solid(), skel, part.report.centre_of_mass);
    core::Pile pile = bin_picking::simulate_pile(model, o->spec, true);  // with its interpenetration
    const double sim = seconds_since(t0);
    pile.part_file = part.file;
    pile.part_sha256 = part.sha256;
    io::write_pile(o->output, pile);
    if (o->json) {
      std::cout << nlohmann::json{{"parts", pile.poses.size()}, {"seed", o->spec.seed}, {"simulation_seconds", sim},
                                  {"max_penetration_mm", pile.max_penetration}, {"touching_pairs", pile.touching_pairs}, {"redrops", pile.redrops},
                                  {"output", o->output}}.dump(2) << "\n";
      return;
    }
    std::printf("pile        %zu parts, seed %u, simulated in %.2f s\n", pile.poses.size(), o->spec.seed, sim);
    std::printf("contact     %d touching pairs; deepest interpenetration %.2f mm (true meshes); %d drops redone\n",
                pile.touching_pairs, pile.max_penetration, pile.redrops);
    std::printf("wrote       %s\n", o->output.c_str());
  });
}

}  // namespace pinch::cli
